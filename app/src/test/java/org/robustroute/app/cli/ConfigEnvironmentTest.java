package org.robustroute.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.robustroute.app.Main;

/** {@code ROBUSTROUTE_CONFIG} naming a missing directory, in a child JVM (a test cannot set its own environment). */
class ConfigEnvironmentTest {
    @Test
    void missingDirectoryOfTheEnvironmentVariableIsRefusedNamingIt() throws Exception {
        ProcessBuilder pb = new ProcessBuilder(List.of(Path.of(System.getProperty("java.home"), "bin", "java")
                .toString(), "-Xmx256m", "-cp", System.getProperty("java.class.path"), Main.class.getName(),
                "trafficability")).redirectErrorStream(true);
        pb.environment().put("ROBUSTROUTE_CONFIG", "/nonexistent");
        Process p = pb.start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertThat(p.waitFor(60, TimeUnit.SECONDS)).isTrue();
        assertThat(out.strip()).isEqualTo("error: config directory /nonexistent (ROBUSTROUTE_CONFIG) does not exist;"
                + " give the directory that holds your overriding YAML files (such as roads.yaml or"
                + " vehicles/NAME.yaml), or leave ROBUSTROUTE_CONFIG out to use the packaged defaults");
        assertThat(p.exitValue()).isEqualTo(2);
    }
}
