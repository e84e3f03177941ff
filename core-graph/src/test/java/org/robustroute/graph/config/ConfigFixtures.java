package org.robustroute.graph.config;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.robustroute.graph.ConfigSource;

/** Config files for tests of every module (shared through core-graph's test jar). */
public final class ConfigFixtures {
    private ConfigFixtures() {
    }

    /**
     * Writes the packaged config file into an override directory with the first {@code find} replaced, for
     * example a key misspelled.
     *
     * @param file path inside the config directory, for example {@code vehicles/radar-truck.yaml}
     * @return the line of the replaced text (1 = first), counted in the packaged file
     */
    public static int writeChanged(Path dir, String file, String find, String replace) throws IOException {
        String text;
        try (InputStream in = ConfigSource.defaults().open(file)) {
            text = new String(in.readAllBytes(), StandardCharsets.UTF_8);
        }
        int at = text.indexOf(find);
        if (at < 0) {
            throw new IllegalArgumentException("'" + find + "' is not in the packaged " + file);
        }
        Path f = dir.resolve(file);
        Files.createDirectories(f.getParent());
        Files.writeString(f, text.substring(0, at) + replace + text.substring(at + find.length()));
        return 1 + (int) text.substring(0, at).chars().filter(c -> c == '\n').count();
    }
}
