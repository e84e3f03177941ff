package org.robustroute.app.cli;

import java.nio.file.Path;
import org.robustroute.graph.ConfigSource;
import org.robustroute.robustness.Conditions;
import picocli.CommandLine.Option;

/**
 * The {@code --vehicle}, {@code --weather} and {@code --threats} options of the commands that route over a graph:
 * when any of them is given, the vehicle + weather model (and the threats) decide costs and closures instead of
 * plain road speeds.
 */
public final class ConditionsOptions extends VehicleWeatherOptions {
    @Option(names = "--threats", paramLabel = "FILE", description = "threats as GeoJSON: points (kind, range_m, "
            + "rate_per_min) and no-go or penalty polygons; with --vehicle, --weather or --threats the vehicle + "
            + "weather model decides costs and closures")
    Path threats;

    /** @return the threats file as given, or null */
    public Path threats() {
        return threats;
    }

    /** @return true when any of the three options was given */
    public boolean requested() {
        return vehicle != null || weather != null || threats != null;
    }

    /** @return the vehicle, weather and threats, defaults for the ones not given */
    public Conditions load(ConfigSource cs) {
        return Conditions.load(cs, vehicle, weather, threats);
    }
}
