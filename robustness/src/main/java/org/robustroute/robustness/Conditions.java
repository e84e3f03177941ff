package org.robustroute.robustness;

import java.nio.file.Path;
import org.robustroute.graph.ConfigSource;
import org.robustroute.robustness.config.ModelSettings;
import org.robustroute.robustness.config.VehicleLoader;
import org.robustroute.robustness.config.WeatherLoader;
import org.robustroute.robustness.exposure.ThreatReader;
import org.robustroute.robustness.exposure.Threats;

/**
 * Everything a {@link ConditionsWeighting} depends on besides the graph: vehicle, weather, threats and the model
 * settings of {@code config/}.
 */
public record Conditions(Vehicle vehicle, Weather weather, Threats threats, ModelSettings settings) {

    /**
     * Loads conditions by name or path.
     *
     * @param vehicle     a name of {@code config/vehicles/} or a YAML file; null for {@value VehicleLoader#DEFAULT}
     * @param weather     a preset of {@code config/weather/} or a YAML file; null for {@value WeatherLoader#DEFAULT}
     * @param threatsFile a GeoJSON file of threats, or null for none
     * @throws org.robustroute.graph.DataException for a bad or missing file
     */
    public static Conditions load(ConfigSource source, String vehicle, String weather, Path threatsFile) {
        ModelSettings s = ModelSettings.load(source);
        Vehicle v = VehicleLoader.load(source, vehicle == null ? VehicleLoader.DEFAULT : vehicle);
        Weather w = WeatherLoader.load(source, weather == null ? WeatherLoader.DEFAULT : weather);
        Threats t = threatsFile == null ? Threats.NONE : new ThreatReader(s.threatHeightM()).read(threatsFile);
        return new Conditions(v, w, t, s);
    }

    /** @return the same conditions under another weather (validated) */
    public Conditions withWeather(Weather w) {
        return new Conditions(vehicle, WeatherLoader.validate(w), threats, settings);
    }

    /** @return the same conditions with another vehicle */
    public Conditions withVehicle(Vehicle v) {
        return new Conditions(v, weather, threats, settings);
    }

    /** @return the same conditions with other threats */
    public Conditions withThreats(Threats t) {
        return new Conditions(vehicle, weather, t, settings);
    }
}
