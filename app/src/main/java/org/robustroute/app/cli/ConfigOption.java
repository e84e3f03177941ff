package org.robustroute.app.cli;

import java.nio.file.Path;
import org.robustroute.graph.ConfigSource;
import picocli.CommandLine.Option;

/**
 * The {@code --config DIR} option every command shares, and where the configuration is read from: the directory
 * given here, else the system property {@code robustroute.config}, else the environment variable
 * {@code ROBUSTROUTE_CONFIG}, else the defaults packaged in the jar (see {@link ConfigSource#defaults()}).
 */
public final class ConfigOption {
    @Option(names = "--config", paramLabel = "DIR", description = "directory whose YAML files override the packaged "
            + "config/ defaults (else -Drobustroute.config, else $ROBUSTROUTE_CONFIG)")
    Path directory;

    /** @return the configuration source chosen by the order above */
    public ConfigSource source() {
        return directory != null ? new ConfigSource(directory) : ConfigSource.defaults();
    }
}
