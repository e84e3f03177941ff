package org.robustroute.robustness;

import java.nio.file.Files;
import java.nio.file.Path;
import org.robustroute.graph.ConfigSource;
import org.robustroute.robustness.config.ModelSettings;

/** The repository's config/ folder for tests. */
public final class TestConfig {
    private TestConfig() {
    }

    /** @return the repository root, failing clearly when surefire did not set it */
    public static Path root() {
        String r = System.getProperty("robustroute.root");
        if (r == null) {
            throw new IllegalStateException("system property robustroute.root is not set (run through Maven)");
        }
        return Path.of(r);
    }

    /** @return the config folder of the repository */
    public static ConfigSource source() {
        Path dir = root().resolve("config");
        if (!Files.isDirectory(dir)) {
            throw new IllegalStateException("config folder missing: " + dir);
        }
        return new ConfigSource(dir);
    }

    public static ModelSettings settings() {
        return ModelSettings.load(source());
    }

    /**
     * A copy of the repository's config/ with the study's forms selected, as a user would select them:
     * {@code probability_form: study} (robustness.yaml), {@code frost.form: study} (soils.yaml) and
     * {@code pressure_model: pca} for the radar truck.
     *
     * @param dir an empty directory to write the copy to
     */
    public static ConfigSource studyForms(Path dir) {
        try {
            copy(dir);
            replace(dir.resolve("robustness.yaml"), "probability_form: reliability", "probability_form: study");
            replace(dir.resolve("soils.yaml"), "  form: depth", "  form: study");
            replace(dir.resolve("vehicles/radar-truck.yaml"), "pressure_model: mmp ", "pressure_model: pca ");
            return new ConfigSource(dir);
        } catch (java.io.IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
    }

    /** @return a copy of the repository's config/ in the directory, to edit in a test */
    public static ConfigSource copyOfConfig(Path dir) {
        try {
            copy(dir);
            return new ConfigSource(dir);
        } catch (java.io.IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
    }

    private static void copy(Path dir) throws java.io.IOException {
        Path src = root().resolve("config");
        try (var files = Files.walk(src)) {
            for (Path f : (Iterable<Path>) files::iterator) {
                Path to = dir.resolve(src.relativize(f).toString());
                if (Files.isDirectory(f)) {
                    Files.createDirectories(to);
                } else {
                    Files.copy(f, to);
                }
            }
        }
    }

    private static void replace(Path file, String from, String to) throws java.io.IOException {
        String text = Files.readString(file);
        if (!text.contains(from)) {
            throw new IllegalStateException(file + " no longer contains '" + from + "'");
        }
        Files.writeString(file, text.replace(from, to));
    }
}
