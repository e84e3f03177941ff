package org.robustroute.graph;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ConfigSourceTest {
    @TempDir
    Path dir;

    @Test
    void missingConfigDirectoryIsRefusedInsteadOfFallingBackToTheDefaults() {
        assertThatThrownBy(() -> new ConfigSource(dir.resolve("nope")))
                .isInstanceOf(DataException.class)
                .hasMessage("config directory " + dir.resolve("nope") + " (--config) does not exist; give the"
                        + " directory that holds your overriding YAML files (such as roads.yaml or"
                        + " vehicles/NAME.yaml), or leave --config out to use the packaged defaults");
    }

    @Test
    void fileGivenAsConfigDirectoryIsRefused() throws IOException {
        Path f = Files.writeString(dir.resolve("roads.yaml"), "a: 1\n");
        assertThatThrownBy(() -> new ConfigSource(f))
                .isInstanceOf(DataException.class)
                .hasMessageStartingWith("config directory " + f + " (--config) is a file, not a directory;");
    }

    @Test
    void missingDirectoryOfThePropertyIsRefusedNamingTheProperty() {
        String old = System.getProperty("robustroute.config");
        System.setProperty("robustroute.config", dir.resolve("gone").toString());
        try {
            assertThatThrownBy(ConfigSource::defaults)
                    .isInstanceOf(DataException.class)
                    .hasMessageStartingWith("config directory " + dir.resolve("gone")
                            + " (-Drobustroute.config) does not exist;")
                    .hasMessageEndingWith("or leave -Drobustroute.config out to use the packaged defaults");
        } finally {
            if (old == null) {
                System.clearProperty("robustroute.config");
            } else {
                System.setProperty("robustroute.config", old);
            }
        }
    }

    @Test
    void fileOfTheDirectoryWinsOverThePackagedOne() throws IOException {
        Files.writeString(dir.resolve("routing.yaml"), "overridden: true\n");
        try (InputStream in = new ConfigSource(dir).open("routing.yaml")) {
            assertThat(new String(in.readAllBytes(), StandardCharsets.UTF_8)).isEqualTo("overridden: true\n");
        }
        assertThat(new ConfigSource(dir).describe("roads.yaml")).isEqualTo("config/roads.yaml (packaged)");
    }
}
