package org.robustroute.app.gui;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.FlowLayout;
import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.awt.Window;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.function.BiFunction;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JComboBox;
import javax.swing.JDialog;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JTextField;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.robustness.Weather;
import org.robustroute.robustness.config.WeatherLoader;
import org.robustroute.robustness.model.Wetness;

/**
 * Weather settings: a preset fills every field; each field is checked as it is typed and on OK, with the problem
 * written next to the field (ranges from the robustness module's {@link WeatherLoader#validate}).
 */
public final class WeatherDialog extends JDialog {
    private static final long serialVersionUID = 1L;
    /** The presets of {@code config/weather/} the combo box offers. */
    public static final List<String> PRESETS = List.of("dry-summer", "after-rain", "frozen");

    private final transient ConfigSource config;
    private final JComboBox<String> preset = new JComboBox<>(PRESETS.toArray(new String[0]));
    private final JComboBox<String> wetness = new JComboBox<>(new String[]{"default", "threshold", "continuous"});
    private final Map<String, JTextField> fields = new LinkedHashMap<>();
    private final Map<String, JLabel> errors = new LinkedHashMap<>();
    private final transient Map<String, BiFunction<Weather, Double, Weather>> setters = new LinkedHashMap<>();
    private transient Weather base;
    private transient Weather result;

    /** @param current the weather in force, shown first */
    public WeatherDialog(Window owner, ConfigSource config, Weather current) {
        super(owner, "Weather", ModalityType.APPLICATION_MODAL);
        this.config = config;
        this.base = current;
        setName("weatherDialog");
        JPanel form = new JPanel(new GridBagLayout());
        form.setBorder(BorderFactory.createEmptyBorder(10, 10, 10, 10));
        preset.setName("weatherPreset");
        wetness.setName("wetnessModel");
        int row = 0;
        addRow(form, row++, "Preset", preset, null);
        field(form, row++, "season_moisture_pct", "Season soil moisture (%)",
                (w, v) -> w.withSeasonMoisture(v));
        field(form, row++, "rain_24h_mm", "Rain last 24 h (mm)", (w, v) -> w.withRain(v));
        field(form, row++, "temperature_c", "Temperature (C)", (w, v) -> w.withTemperature(v));
        field(form, row++, "days_below_zero", "Days below 0 C", (w, v) -> new Weather(w.name(),
                w.seasonMoisturePct(), w.rain24hMm(), w.temperatureC(), v, w.iceThicknessCm(), w.wetnessModel()));
        field(form, row++, "ice_thickness_cm", "Ice thickness (cm)", (w, v) -> w.withIce(v));
        addRow(form, row, "Wetness model", wetness, null);
        fill(current);
        preset.setSelectedItem(PRESETS.contains(current.name()) ? current.name() : null);
        preset.addActionListener(e -> {
            String name = (String) preset.getSelectedItem();
            if (name != null) {
                try {
                    base = WeatherLoader.load(config, name);
                    fill(base);
                } catch (DataException ex) {
                    ErrorDialogs.show(this, "Loading weather preset " + name, ex);
                }
            }
        });
        JButton ok = new JButton("OK");
        ok.setName("weatherOk");
        JButton cancel = new JButton("Cancel");
        cancel.setName("weatherCancel");
        ok.addActionListener(e -> {
            Weather w = validateAll();
            if (w != null) {
                result = w;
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

    private void field(JPanel form, int row, String key, String label, BiFunction<Weather, Double, Weather> set) {
        JTextField f = new JTextField(8);
        f.setName("weather." + key);
        JLabel err = new JLabel(" ");
        err.setName("weather." + key + ".error");
        err.setForeground(new Color(0xB00020));
        // room for the longest message, so that the dialog does not squeeze the labels when one appears
        err.setPreferredSize(new java.awt.Dimension(300, err.getPreferredSize().height));
        fields.put(key, f);
        errors.put(key, err);
        setters.put(key, set);
        f.addCaretListener(e -> check(key));
        addRow(form, row, label, f, err);
    }

    private static void addRow(JPanel form, int row, String label, java.awt.Component c, JLabel err) {
        GridBagConstraints g = new GridBagConstraints();
        g.gridy = row;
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

    private void fill(Weather w) {
        put("season_moisture_pct", w.seasonMoisturePct());
        put("rain_24h_mm", w.rain24hMm());
        put("temperature_c", w.temperatureC());
        put("days_below_zero", w.daysBelowZero());
        put("ice_thickness_cm", w.iceThicknessCm());
        wetness.setSelectedItem(w.wetnessModel() == null ? "default"
                : w.wetnessModel().name().toLowerCase(Locale.ROOT));
    }

    private void put(String key, double v) {
        fields.get(key).setText(v == Math.rint(v) ? String.valueOf((long) v) : String.valueOf(v));
    }

    /** Checks one field against the base weather; writes the problem next to it. @return true when valid */
    private boolean check(String key) {
        String text = fields.get(key).getText().trim();
        String msg = null;
        try {
            double v = Double.parseDouble(text.replace(',', '.'));
            WeatherLoader.validate(setters.get(key).apply(base, v));
        } catch (NumberFormatException e) {
            msg = text.isEmpty() ? "enter a number" : "'" + text + "' is not a number";
        } catch (DataException e) {
            String m = e.getMessage();
            int at = m.indexOf("outside");
            msg = at >= 0 ? m.substring(at) : m;
        }
        errors.get(key).setText(msg == null ? " " : msg);
        return msg == null;
    }

    /** @return the weather of all fields, or null when one is invalid (its message is shown) */
    private Weather validateAll() {
        boolean ok = true;
        for (String k : fields.keySet()) {
            ok &= check(k);
        }
        if (!ok) {
            return null;
        }
        Weather w = base;
        for (String k : fields.keySet()) {
            w = setters.get(k).apply(w, Double.parseDouble(fields.get(k).getText().trim().replace(',', '.')));
        }
        String wm = (String) wetness.getSelectedItem();
        String name = preset.getSelectedItem() != null && w.equals(presetOrNull()) ? w.name() : "custom";
        return WeatherLoader.validate(new Weather(name, w.seasonMoisturePct(), w.rain24hMm(), w.temperatureC(),
                w.daysBelowZero(), w.iceThicknessCm(), "default".equals(wm) ? null : Wetness.Model.parse(wm)));
    }

    private Weather presetOrNull() {
        try {
            return WeatherLoader.load(config, (String) preset.getSelectedItem());
        } catch (DataException e) {
            return null;
        }
    }

    /** @return the weather chosen with OK, or null after Cancel */
    public Weather result() {
        return result;
    }

    /** @return the names of fields with a problem shown (tests read it) */
    public List<String> fieldsWithErrors() {
        List<String> out = new ArrayList<>();
        errors.forEach((k, l) -> {
            if (!l.getText().isBlank()) {
                out.add(k);
            }
        });
        return out;
    }
}
