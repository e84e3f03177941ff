package org.robustroute.app.gui;

import java.awt.Window;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.function.BiFunction;
import javax.swing.JComboBox;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.robustness.Weather;
import org.robustroute.robustness.config.WeatherLoader;
import org.robustroute.robustness.model.Wetness;

/**
 * Weather settings: a preset fills every field; each field is checked as it is typed and on OK, with the problem
 * written next to the field (ranges from the robustness module's {@link WeatherLoader#validate}). The presets are
 * read before the dialog opens ({@link #loadPresets}, off the event thread).
 */
public final class WeatherDialog extends FieldDialog<Weather> {
    private static final long serialVersionUID = 1L;
    /** The presets of {@code config/weather/} the combo box offers. */
    public static final List<String> PRESETS = List.of("dry-summer", "after-rain", "frozen");

    /** Each preset's weather, or the DataException that reading it gave. */
    private final transient Map<String, Object> presets;
    private final JComboBox<String> preset = new JComboBox<>(PRESETS.toArray(new String[0]));
    private final JComboBox<String> wetness = new JComboBox<>(new String[]{"default", "threshold", "continuous"});
    private final transient Map<String, BiFunction<Weather, Double, Weather>> setters = new LinkedHashMap<>();
    private transient Weather base;

    /**
     * @param presets what {@link #loadPresets} read
     * @param current the weather in force, shown first
     */
    public WeatherDialog(Window owner, Map<String, Object> presets, Weather current) {
        super(owner, "Weather", "weather");
        this.presets = Map.copyOf(presets);
        this.base = current;
        preset.setName("weatherPreset");
        wetness.setName("wetnessModel");
        addRow("Preset", preset, null);
        field("season_moisture_pct", "Season soil moisture (%)", (w, v) -> w.withSeasonMoisture(v));
        field("rain_24h_mm", "Rain last 24 h (mm)", (w, v) -> w.withRain(v));
        field("temperature_c", "Temperature (C)", (w, v) -> w.withTemperature(v));
        field("days_below_zero", "Days below 0 C", (w, v) -> new Weather(w.name(), w.seasonMoisturePct(),
                w.rain24hMm(), w.temperatureC(), v, w.iceThicknessCm(), w.wetnessModel()));
        field("ice_thickness_cm", "Ice thickness (cm)", (w, v) -> w.withIce(v));
        addRow("Wetness model", wetness, null);
        fill(current);
        preset.setSelectedItem(PRESETS.contains(current.name()) ? current.name() : null);
        preset.addActionListener(e -> {
            String name = (String) preset.getSelectedItem();
            if (name != null) {
                if (this.presets.get(name) instanceof Weather w) {
                    base = w;
                    fill(base);
                } else {
                    ErrorDialogs.show(this, "Loading weather preset " + name, (Throwable) this.presets.get(name));
                }
            }
        });
        finish(owner);
    }

    private void field(String key, String label, BiFunction<Weather, Double, Weather> set) {
        setters.put(key, set);
        field(key, label, "");
    }

    private void fill(Weather w) {
        setText("season_moisture_pct", format(w.seasonMoisturePct()));
        setText("rain_24h_mm", format(w.rain24hMm()));
        setText("temperature_c", format(w.temperatureC()));
        setText("days_below_zero", format(w.daysBelowZero()));
        setText("ice_thickness_cm", format(w.iceThicknessCm()));
        wetness.setSelectedItem(w.wetnessModel() == null ? "default"
                : w.wetnessModel().name().toLowerCase(Locale.ROOT));
    }

    /** Checks the field against the base weather: "outside the allowed range ..." and the like. */
    @Override
    protected String problem(String key, String text) {
        try {
            double v = Double.parseDouble(text.replace(',', '.'));
            WeatherLoader.validate(setters.get(key).apply(base, v));
            return null;
        } catch (NumberFormatException e) {
            return text.isEmpty() ? "enter a number" : "'" + text + "' is not a number";
        } catch (DataException e) {
            String m = e.getMessage();
            int at = m.indexOf("outside");
            return at >= 0 ? m.substring(at) : m;
        }
    }

    @Override
    protected Weather build() {
        Weather w = base;
        for (String k : keys()) {
            w = setters.get(k).apply(w, Double.parseDouble(text(k).replace(',', '.')));
        }
        String wm = (String) wetness.getSelectedItem();
        String name = preset.getSelectedItem() != null && w.equals(presetOrNull()) ? w.name() : "custom";
        return WeatherLoader.validate(new Weather(name, w.seasonMoisturePct(), w.rain24hMm(), w.temperatureC(),
                w.daysBelowZero(), w.iceThicknessCm(), "default".equals(wm) ? null : Wetness.Model.parse(wm)));
    }

    private Weather presetOrNull() {
        return presets.get((String) preset.getSelectedItem()) instanceof Weather w ? w : null;
    }

    /**
     * Reads the presets of {@code config/weather/}; call off the event thread.
     *
     * @return each preset's weather, or the DataException that says why it could not be read
     */
    public static Map<String, Object> loadPresets(ConfigSource config) {
        Map<String, Object> out = new LinkedHashMap<>();
        for (String name : PRESETS) {
            try {
                out.put(name, WeatherLoader.load(config, name));
            } catch (DataException e) {
                out.put(name, e);
            }
        }
        return out;
    }

    /** @return the weather chosen with OK, or null after Cancel */
    @Override
    public Weather result() {
        return super.result();
    }

    /** @return the names of fields with a problem shown (tests read it) */
    @Override
    public List<String> fieldsWithErrors() {
        return super.fieldsWithErrors();
    }
}
