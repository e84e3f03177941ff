package org.robustroute.app.cli;

import picocli.CommandLine.Option;

/** The required {@code --from LAT,LON} and {@code --to LAT,LON} options of a point-to-point command. */
public final class EndpointOptions {
    @Option(names = "--from", required = true, paramLabel = "LAT,LON", description = "start as LAT,LON (degrees)")
    String from;

    @Option(names = "--to", required = true, paramLabel = "LAT,LON", description = "destination as LAT,LON (degrees)")
    String to;

    /** @return the start as given, {@code LAT,LON} in degrees */
    public String from() {
        return from;
    }

    /** @return the destination as given, {@code LAT,LON} in degrees */
    public String to() {
        return to;
    }
}
