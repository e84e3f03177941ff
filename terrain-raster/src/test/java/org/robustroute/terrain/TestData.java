package org.robustroute.terrain;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;

/** Locates the shared real data; fails clearly (never skips) when it is absent. */
final class TestData {
    private TestData() {
    }

    static Path root() {
        String root = System.getProperty("robustroute.root");
        assertThat(root).as("system property robustroute.root (set by surefire)").isNotNull();
        return Path.of(root);
    }

    static Path shared(String name) {
        Path p = root().resolve("../shared/data").resolve(name).normalize();
        assertThat(Files.isRegularFile(p)).as("shared data file " + p + " must exist").isTrue();
        return p;
    }
}
