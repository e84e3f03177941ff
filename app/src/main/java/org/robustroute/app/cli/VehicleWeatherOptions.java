package org.robustroute.app.cli;

import picocli.CommandLine.Option;

/** The {@code --vehicle} and {@code --weather} options: which vehicle model and which weather to assess. */
public class VehicleWeatherOptions {
    @Option(names = "--vehicle", paramLabel = "NAME|FILE", description = "vehicle: a name of config/vehicles/ "
            + "(radar-truck, tracked-carrier) or a YAML file (default radar-truck)")
    String vehicle;

    @Option(names = "--weather", paramLabel = "PRESET|FILE", description = "weather: a preset of config/weather/ "
            + "(dry-summer, after-rain, frozen) or a YAML file (default dry-summer)")
    String weather;

    /** @return the vehicle name or file as given, null for the default */
    public String vehicle() {
        return vehicle;
    }

    /** @return the weather preset or file as given, null for the default */
    public String weather() {
        return weather;
    }
}
