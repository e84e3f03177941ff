package org.robustroute.robustness.sim;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;

class SimulationConfigTest {
    private static final String GOOD = """
            spacing_m: 50
            random_points: 0
            random_seed: 1
            radius_m: 30
            tolerance_min: 15
            model: discovered
            threads: 0
            merge_runs: true
            histogram_bins: 20
            confidence_z: 1.96
            """;

    @TempDir
    Path dir;

    private SimulationSettings load(String yaml) throws IOException {
        Files.writeString(dir.resolve(SimulationConfig.FILE), yaml);
        return SimulationConfig.load(new ConfigSource(dir));
    }

    @Test
    void packagedDefaultsAreTheDesignValues() {
        Path repoConfig = Path.of(System.getProperty("robustroute.root", "..")).resolve("config");
        SimulationSettings s = SimulationConfig.load(new ConfigSource(repoConfig));
        assertThat(s.spacingM()).isEqualTo(50);
        assertThat(s.radiusM()).isEqualTo(30);
        assertThat(s.toleranceS()).isEqualTo(15 * 60);
        assertThat(s.model()).isEqualTo(PenaltyModel.DISCOVERED);
        assertThat(s.threads()).isZero();
        assertThat(s.effectiveThreads()).isEqualTo(Runtime.getRuntime().availableProcessors());
        assertThat(s.method()).isEqualTo(DetourMethod.FAST);
        assertThat(s.isRandom()).isFalse();
    }

    @Test
    void goodFileLoads() throws IOException {
        assertThat(load(GOOD.replace("model: discovered", "model: known")).model()).isEqualTo(PenaltyModel.KNOWN);
    }

    @Test
    void unknownModelNamesTheFieldAndTheChoices() {
        String where = dir.resolve(SimulationConfig.FILE).toString();
        assertThatThrownBy(() -> load(GOOD.replace("model: discovered", "model: psychic")))
                .isInstanceOf(DataException.class)
                .hasMessage(where + ": field 'model' is 'psychic'; allowed values: known, discovered");
    }

    @Test
    void negativeRadiusIsRefused() {
        String where = dir.resolve(SimulationConfig.FILE).toString();
        assertThatThrownBy(() -> load(GOOD.replace("radius_m: 30", "radius_m: -5")))
                .isInstanceOf(DataException.class)
                .hasMessage(where + ": simulation radius -5.0 m is not allowed; use a distance >= 0");
    }

    @Test
    void missingAndMistypedFieldsAreNamed() {
        String where = dir.resolve(SimulationConfig.FILE).toString();
        assertThatThrownBy(() -> load(GOOD.replace("spacing_m: 50\n", "")))
                .hasMessage(where + ": missing field 'spacing_m' (a number)");
        assertThatThrownBy(() -> load(GOOD.replace("threads: 0", "threads: many")))
                .hasMessage(where + ": field 'threads' must be a number, got 'many'");
        assertThatThrownBy(() -> load(GOOD.replace("threads: 0", "threads: 1.5")))
                .hasMessage(where + ": field 'threads' must be a whole number, got 1.5");
        assertThatThrownBy(() -> load(GOOD + "spacing: 3\n"))
                .hasMessageStartingWith(where + ": unknown field 'spacing' at line 11; did you mean spacing_m? Allowed"
                        + " fields here: spacing_m, random_points, ");
        assertThatThrownBy(() -> load("- a\n- b\n")).hasMessage(where + ": expected a YAML mapping of settings at the"
                + " top level");
        assertThatThrownBy(() -> load("spacing_m: [1\n")).hasMessage(where + ": not valid YAML at line 2, column 1:"
                + " while parsing a flow sequence, expected ',' or ']', but got <stream end>");
    }
}
