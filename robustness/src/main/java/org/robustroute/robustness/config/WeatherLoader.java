package org.robustroute.robustness.config;

import org.robustroute.graph.config.ConfigFiles;
import org.robustroute.graph.config.ConfigNode;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.robustness.Weather;
import org.robustroute.robustness.model.Wetness;

/** Reads weather settings from a preset of {@code config/weather/} or a YAML file, validating every field. */
public final class WeatherLoader {
    /** The preset used when none is named. */
    public static final String DEFAULT = "dry-summer";

    private WeatherLoader() {
    }

    /**
     * @param presetOrPath a preset name (dry-summer, after-rain, frozen) or a file path
     * @throws DataException naming the file, field and allowed range for missing or impossible values
     */
    public static Weather load(ConfigSource source, String presetOrPath) {
        ConfigNode n = ConfigFiles.open(source, "weather", presetOrPath, "weather preset");
        return read(n, ConfigFiles.baseName(presetOrPath));
    }

    static Weather read(ConfigNode n, String defaultName) {
        n.allowOnly("name", "season_moisture_pct", "rain_24h_mm", "temperature_c", "days_below_zero",
                "ice_thickness_cm", "wetness_model", "freezing_index_c_days");
        String wm = n.choiceOr("wetness_model", null, "threshold", "continuous");
        return new Weather(n.text("name", defaultName),
                n.number("season_moisture_pct", 0, 100, "%"),
                n.number("rain_24h_mm", 0, 500, "mm"),
                n.number("temperature_c", -70, 60, "C"),
                n.number("days_below_zero", 0, 366, "days", 0),
                n.number("ice_thickness_cm", 0, 1000, "cm", 0),
                wm == null ? null : Wetness.Model.parse(wm),
                n.number("freezing_index_c_days", 0, 10_000, "C days", Double.NaN));
    }

    /**
     * Checks settings made in a dialog the way a file is checked.
     *
     * @throws DataException naming the field and the allowed range
     */
    public static Weather validate(Weather w) {
        check("season_moisture_pct", w.seasonMoisturePct(), 0, 100, "%");
        check("rain_24h_mm", w.rain24hMm(), 0, 500, "mm");
        check("temperature_c", w.temperatureC(), -70, 60, "C");
        check("days_below_zero", w.daysBelowZero(), 0, 366, "days");
        check("ice_thickness_cm", w.iceThicknessCm(), 0, 1000, "cm");
        if (!Double.isNaN(w.freezingIndexCDays())) {
            check("freezing_index_c_days", w.freezingIndexCDays(), 0, 10_000, "C days");
        }
        return w;
    }

    private static void check(String field, double v, double min, double max, String unit) {
        if (!(v >= min && v <= max)) {
            throw new DataException("weather field '" + field + "' is " + ConfigNode.fmt(v)
                    + ", outside the allowed range " + ConfigNode.range(min, max, unit));
        }
    }
}
