package org.robustroute.app.gui;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.FlowLayout;
import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.awt.Window;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JComboBox;
import javax.swing.JDialog;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JTextField;
import org.robustroute.robustness.sim.PenaltyModel;
import org.robustroute.robustness.sim.SimulationSettings;

/**
 * The roadblock simulation's settings for this session: equidistant points every so many metres, or a number of
 * random points from a seed; the block radius, the penalty model and the re-routability tolerance. Each field is
 * checked as it is typed and on OK, the problem written next to it (the ranges of {@link SimulationSettings}).
 */
final class SimulationDialog extends JDialog {
    private static final long serialVersionUID = 1L;

    /** How a typed value changes the settings; throws for a value out of range. */
    @FunctionalInterface
    private interface Setter {
        SimulationSettings apply(SimulationSettings s, String text);
    }

    private final Map<String, JTextField> fields = new LinkedHashMap<>();
    private final Map<String, JLabel> errors = new LinkedHashMap<>();
    private final transient Map<String, Setter> setters = new LinkedHashMap<>();
    private final JComboBox<String> model = new JComboBox<>();
    private final transient SimulationSettings base;
    private transient SimulationSettings result;

    SimulationDialog(Window owner, SimulationSettings current) {
        super(owner, "Simulation settings", ModalityType.APPLICATION_MODAL);
        this.base = current;
        setName("simulationDialog");
        JPanel form = new JPanel(new GridBagLayout());
        form.setBorder(BorderFactory.createEmptyBorder(10, 10, 10, 10));
        int row = 0;
        field(form, row++, "spacing_m", "Spacing of blocks (m)", fmt(current.spacingM()),
                (s, t) -> s.withSpacing(number(t)).withRandom(s.randomPoints(), s.seed()));
        field(form, row++, "random_points", "Random blocks per route (0: equidistant)",
                String.valueOf(current.randomPoints()), (s, t) -> s.withRandom(whole(t), s.seed()));
        field(form, row++, "random_seed", "Seed of the random blocks", String.valueOf(current.seed()),
                (s, t) -> s.withRandom(s.randomPoints(), wholeLong(t)));
        field(form, row++, "radius_m", "Block radius (m)", fmt(current.radiusM()),
                (s, t) -> s.withRadius(number(t)));
        field(form, row++, "tolerance_min", "Re-routable within (min)", fmt(current.toleranceS() / 60),
                (s, t) -> s.withTolerance(number(t) * 60));
        for (PenaltyModel m : PenaltyModel.values()) {
            model.addItem(m.cliName());
        }
        model.setName("simulation.model");
        model.setSelectedItem(current.model().cliName());
        model.setToolTipText("discovered: the block is found on arrival at it; known: it is known before departure");
        GridBagConstraints g = constraints(row);
        form.add(new JLabel("Penalty model"), g);
        g.fill = GridBagConstraints.HORIZONTAL;
        form.add(model, g);
        JButton ok = new JButton("OK");
        ok.setName("simulationOk");
        JButton cancel = new JButton("Cancel");
        cancel.setName("simulationCancel");
        ok.addActionListener(e -> {
            SimulationSettings s = validateAll();
            if (s != null) {
                result = s;
                dispose();
            }
        });
        cancel.addActionListener(e -> dispose());
        JPanel buttons = new JPanel(new FlowLayout(FlowLayout.RIGHT));
        buttons.add(ok);
        buttons.add(cancel);
        getContentPane().add(form, BorderLayout.CENTER);
        getContentPane().add(buttons, BorderLayout.SOUTH);
        getRootPane().setDefaultButton(ok);
        pack();
        setLocationRelativeTo(owner);
    }

    private static String fmt(double v) {
        return v == Math.rint(v) ? String.valueOf((long) v) : String.valueOf(v);
    }

    private static double number(String t) {
        try {
            return Double.parseDouble(t.trim().replace(',', '.'));
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(t.isBlank() ? "enter a number" : "'" + t.trim() + "' is not a number");
        }
    }

    private static int whole(String t) {
        try {
            return Integer.parseInt(t.trim());
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(t.isBlank() ? "enter a whole number"
                    : "'" + t.trim() + "' is not a whole number");
        }
    }

    private static long wholeLong(String t) {
        try {
            return Long.parseLong(t.trim());
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(t.isBlank() ? "enter a whole number"
                    : "'" + t.trim() + "' is not a whole number");
        }
    }

    private static GridBagConstraints constraints(int row) {
        GridBagConstraints g = new GridBagConstraints();
        g.gridy = row;
        g.insets = new Insets(3, 3, 3, 3);
        g.anchor = GridBagConstraints.WEST;
        return g;
    }

    private void field(JPanel form, int row, String key, String label, String value, Setter set) {
        JTextField f = new JTextField(value, 8);
        f.setName("simulation." + key);
        JLabel err = new JLabel(" ");
        err.setName("simulation." + key + ".error");
        err.setForeground(new Color(0xB00020));
        err.setPreferredSize(new Dimension(300, err.getPreferredSize().height));
        fields.put(key, f);
        errors.put(key, err);
        setters.put(key, set);
        f.addCaretListener(e -> check(key));
        GridBagConstraints g = constraints(row);
        form.add(new JLabel(label), g);
        g.fill = GridBagConstraints.HORIZONTAL;
        form.add(f, g);
        g.fill = GridBagConstraints.NONE;
        form.add(err, g);
    }

    /** Checks one field against the settings shown first; writes the problem next to it. @return true when valid */
    private boolean check(String key) {
        String msg = null;
        try {
            setters.get(key).apply(base, fields.get(key).getText());
        } catch (IllegalArgumentException e) {
            String m = e.getMessage();
            int at = m.indexOf("is not allowed; ");
            msg = at >= 0 ? m.substring(at + "is not allowed; ".length()) : m;  // "use a positive distance"
        }
        errors.get(key).setText(msg == null ? " " : msg);
        return msg == null;
    }

    /** @return the settings of all fields, or null when one is invalid (its message is shown) */
    private SimulationSettings validateAll() {
        boolean ok = true;
        for (String k : fields.keySet()) {
            ok &= check(k);
        }
        if (!ok) {
            return null;
        }
        SimulationSettings s = base;
        for (String k : fields.keySet()) {
            s = setters.get(k).apply(s, fields.get(k).getText());
        }
        return s.withModel(PenaltyModel.parse((String) model.getSelectedItem()));
    }

    /** @return the settings chosen with OK, or null after Cancel */
    SimulationSettings result() {
        return result;
    }

    /** @return the names of fields with a problem shown (tests read it) */
    List<String> fieldsWithErrors() {
        List<String> out = new ArrayList<>();
        errors.forEach((k, l) -> {
            if (!l.getText().isBlank()) {
                out.add(k);
            }
        });
        return out;
    }
}
