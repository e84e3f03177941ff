package org.robustroute.graph;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * Finds the project's configuration files (the YAML defaults of {@code config/}). A directory given by the user
 * ({@code --config DIR}, or the system property {@code robustroute.config}, or the environment variable
 * {@code ROBUSTROUTE_CONFIG}) wins; otherwise the copy packaged in the jar under {@code config/} is used.
 */
public final class ConfigSource {
    private final Path directory;

    /**
     * @param directory a config directory (given with {@code --config}), or null for the packaged defaults
     * @throws DataException when the directory does not exist or is a file: the defaults are not used silently
     */
    public ConfigSource(Path directory) {
        this(directory, "--config");
    }

    private ConfigSource(Path directory, String origin) {
        if (directory != null && !Files.isDirectory(directory)) {
            String what = Files.exists(directory) ? "is a file, not a directory" : "does not exist";
            throw new DataException("config directory " + directory + " (" + origin + ") " + what + "; give the"
                    + " directory that holds your overriding YAML files (such as roads.yaml or vehicles/NAME.yaml),"
                    + " or leave " + origin + " out to use the packaged defaults");
        }
        this.directory = directory;
    }

    /**
     * @return the source chosen by system property, then environment, then the packaged defaults
     * @throws DataException when the property or variable names a directory that does not exist or is a file
     */
    public static ConfigSource defaults() {
        String dir = System.getProperty("robustroute.config");
        String origin = "-Drobustroute.config";
        if (dir == null || dir.isBlank()) {
            dir = System.getenv("ROBUSTROUTE_CONFIG");
            origin = "ROBUSTROUTE_CONFIG";
        }
        return new ConfigSource(dir == null || dir.isBlank() ? null : Path.of(dir), origin);
    }

    /** @return the override directory, or null when the packaged defaults are used */
    public Path directory() {
        return directory;
    }

    /**
     * Opens a config file.
     *
     * @param relative path inside the config directory, for example {@code roads.yaml} or
     *                 {@code vehicles/radar-truck.yaml}
     * @throws DataException naming where it looked when the file is in neither place
     */
    public InputStream open(String relative) {
        if (directory != null) {
            Path p = directory.resolve(relative);
            if (Files.isRegularFile(p)) {
                try {
                    return Files.newInputStream(p);
                } catch (IOException e) {
                    throw new UncheckedIOException("cannot read config file " + p + ": " + e.getMessage(), e);
                }
            }
        }
        InputStream in = ConfigSource.class.getResourceAsStream("/config/" + relative);
        if (in == null) {
            throw new DataException("config file '" + relative + "' not found"
                    + (directory != null ? " in " + directory + " nor" : "") + " among the packaged defaults");
        }
        return in;
    }

    /** @return a name for messages: the file path, or {@code config/NAME (packaged)} */
    public String describe(String relative) {
        if (directory != null && Files.isRegularFile(directory.resolve(relative))) {
            return directory.resolve(relative).toString();
        }
        return "config/" + relative + " (packaged)";
    }
}
