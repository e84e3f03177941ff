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
}
