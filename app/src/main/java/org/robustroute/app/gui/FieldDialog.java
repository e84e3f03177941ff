package org.robustroute.app.gui;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Component;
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
import javax.swing.JDialog;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JTextField;

/**
 * A modal form whose text fields are checked as they are typed and on OK, the problem written next to each field;
 * OK refuses while one is wrong. Components are named after the dialog's prefix: {@code PREFIX.KEY} for a field,
 * {@code PREFIX.KEY.error} for its message, {@code PREFIXOk} and {@code PREFIXCancel} for the buttons.
 *
 * @param <T> what the dialog gives back on OK
 */
abstract class FieldDialog<T> extends JDialog {
    private static final long serialVersionUID = 1L;

    private final String prefix;
    private final JPanel form = new JPanel(new GridBagLayout());
    private final Map<String, JTextField> fields = new LinkedHashMap<>();
    private final Map<String, JLabel> errors = new LinkedHashMap<>();
    private int row;
    private transient T result;

    FieldDialog(Window owner, String title, String prefix) {
        super(owner, title, ModalityType.APPLICATION_MODAL);
        this.prefix = prefix;
        setName(prefix + "Dialog");
        form.setBorder(BorderFactory.createEmptyBorder(10, 10, 10, 10));
    }

    /**
     * @return what is wrong with the field's text in a few words (shown next to it), or null when it is valid
     */
    protected abstract String problem(String key, String text);

    /** @return the result of the fields, all valid, for OK */
    protected abstract T build();

    /** Adds a checked text field with its label. */
    protected final JTextField field(String key, String label, String value) {
        JTextField f = new JTextField(value, 8);
        f.setName(prefix + "." + key);
        JLabel err = new JLabel(" ");
        err.setName(prefix + "." + key + ".error");
        err.setForeground(new Color(0xB00020));
        // room for the longest message, so that the dialog does not squeeze the labels when one appears
        err.setPreferredSize(new Dimension(300, err.getPreferredSize().height));
        fields.put(key, f);
        errors.put(key, err);
        f.addCaretListener(e -> check(key));
        addRow(label, f, err);
        return f;
    }

    /** Adds a row of a label, a component and, when not null, an error label. */
    protected final void addRow(String label, Component c, JLabel err) {
        GridBagConstraints g = new GridBagConstraints();
        g.gridy = row++;
        g.insets = new Insets(3, 3, 3, 3);
        g.anchor = GridBagConstraints.WEST;
        form.add(new JLabel(label), g);
        g.fill = GridBagConstraints.HORIZONTAL;
        form.add(c, g);
        if (err != null) {
            g.fill = GridBagConstraints.NONE;
            form.add(err, g);
        }
    }

    /** @return the text typed into the field, trimmed */
    protected final String text(String key) {
        return fields.get(key).getText().trim();
    }

    /** Sets the field's text. */
    protected final void setText(String key, String value) {
        fields.get(key).setText(value);
    }

    /** @return the keys of the fields in order */
    protected final List<String> keys() {
        return List.copyOf(fields.keySet());
    }

    /** Adds OK and Cancel under the form and lays the dialog out; call last in the constructor. */
    protected final void finish(Component locationOf) {
        JButton ok = new JButton("OK");
        ok.setName(prefix + "Ok");
        JButton cancel = new JButton("Cancel");
        cancel.setName(prefix + "Cancel");
        ok.addActionListener(e -> {
            boolean valid = true;
            for (String k : fields.keySet()) {
                valid &= check(k);
            }
            if (valid) {
                result = build();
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
        setLocationRelativeTo(locationOf);
    }

    /** Checks one field and writes its problem next to it. @return true when it is valid */
    private boolean check(String key) {
        String msg = problem(key, text(key));
        errors.get(key).setText(msg == null ? " " : msg);
        return msg == null;
    }

    /** @return the result chosen with OK, or null after Cancel */
    T result() {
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

    /** @return the value as typed: without a fraction when it is whole */
    static String format(double v) {
        return v == Math.rint(v) ? String.valueOf((long) v) : String.valueOf(v);
    }
}
