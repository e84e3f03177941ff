package org.robustroute.app.gui;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.FlowLayout;
import java.awt.GridLayout;
import java.awt.Window;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JComboBox;
import javax.swing.JDialog;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JTextField;
import org.robustroute.app.gui.map.LatLon;
import org.robustroute.robustness.exposure.PointThreat;
import org.robustroute.robustness.exposure.ThreatKind;

/** Places a point threat where the map was clicked: its kind, range and detection rate, each field checked. */
public final class ThreatDialog extends JDialog {
    private static final long serialVersionUID = 1L;
    private final JTextField name = new JTextField("threat", 12);
    private final JComboBox<ThreatKind> kind = new JComboBox<>(ThreatKind.values());
    private final JTextField range = new JTextField("1000", 8);
    private final JTextField rate = new JTextField("1.0", 8);
    private final JLabel error = new JLabel(" ");
    private transient PointThreat result;

    /** @param heightM observer height above the ground from config/robustness.yaml, metres */
    public ThreatDialog(Window owner, LatLon at, double heightM) {
        super(owner, "Point threat at " + at.format(), ModalityType.APPLICATION_MODAL);
        setName("threatDialog");
        name.setName("threatName");
        kind.setName("threatKind");
        kind.setRenderer(new javax.swing.DefaultListCellRenderer() {
            private static final long serialVersionUID = 1L;

            @Override
            public java.awt.Component getListCellRendererComponent(javax.swing.JList<?> l, Object v, int i,
                                                                   boolean sel, boolean focus) {
                return super.getListCellRendererComponent(l, v instanceof ThreatKind k ? words(k) : v, i, sel, focus);
            }
        });
        range.setName("threatRange");
        rate.setName("threatRate");
        error.setName("threatError");
        error.setForeground(new Color(0xB00020));
        JPanel form = new JPanel(new GridLayout(0, 2, 6, 4));
        form.setBorder(BorderFactory.createEmptyBorder(10, 10, 4, 10));
        form.add(new JLabel("Name"));
        form.add(name);
        form.add(new JLabel("Kind"));
        form.add(kind);
        form.add(new JLabel("Range (m)"));
        form.add(range);
        form.add(new JLabel("Detection rate at the centre (per minute)"));
        form.add(rate);
        JButton ok = new JButton("Place");
        ok.setName("threatOk");
        JButton cancel = new JButton("Cancel");
        cancel.setName("threatCancel");
        ok.addActionListener(e -> {
            try {
                double r = number(range.getText(), "range", 1, 100_000, "m");
                double l = number(rate.getText(), "detection rate", 0, 1000, "per minute");
                String n = name.getText().isBlank() ? "threat" : name.getText().trim();
                result = new PointThreat(n, (ThreatKind) kind.getSelectedItem(), at.lat(), at.lon(), r, l, heightM);
                dispose();
            } catch (IllegalArgumentException ex) {
                error.setText(ex.getMessage());
            }
        });
        cancel.addActionListener(e -> dispose());
        JPanel south = new JPanel(new BorderLayout());
        south.setBorder(BorderFactory.createEmptyBorder(0, 10, 0, 10));
        south.add(error, BorderLayout.NORTH);
        JPanel b = new JPanel(new FlowLayout(FlowLayout.RIGHT));
        b.add(ok);
        b.add(cancel);
        south.add(b, BorderLayout.SOUTH);
        getContentPane().add(form, BorderLayout.CENTER);
        getContentPane().add(south, BorderLayout.SOUTH);
        getRootPane().setDefaultButton(ok);
        pack();
        setLocationRelativeTo(owner);
    }

    static double number(String text, String what, double min, double max, String unit) {
        double v;
        try {
            v = Double.parseDouble(text.trim());
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(what + " '" + text.trim() + "' is not a number");
        }
        if (!(v >= min && v <= max)) {
            throw new IllegalArgumentException(what + " " + text.trim() + " is outside " + min + " .. " + max + " "
                    + unit);
        }
        return v;
    }

    /** @return the threat placed, or null after Cancel */
    public PointThreat result() {
        return result;
    }

    /** @return the kind as the operator reads it */
    static String words(ThreatKind k) {
        return switch (k) {
            case EYE_LINEAR -> "observer, risk falls off linearly to the range";
            case EYE_EXPONENTIAL -> "observer, risk halves every half range";
            case EYE_INVERSE -> "observer, risk falls inversely with distance";
            case RADAR -> "radar, full risk inside the range";
        };
    }
}
