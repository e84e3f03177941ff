package org.robustroute.terrain;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;

/** config/terrain.yaml: the packaged defaults and the refusals of bad values. */
class TerrainParamsTest {
    @TempDir
    Path dir;

    @Test
    void packagedDefaultsAreTheDocumentedOnes() {
        TerrainParams p = TerrainParams.load(ConfigSource.defaults());
        assertThat(p.spacingM()).isEqualTo(20);
        assertThat(p.neighbours()).isEqualTo(8);
        assertThat(p.isBuildable(5)).isTrue();
        assertThat(p.isBuildable(6)).isFalse();
        assertThat(p.isWater(9)).isTrue();
        assertThat(p.isKnown(17)).isTrue();
        assertThat(p.isKnown(7)).isFalse();
        assertThat(p.restrictiveness(9)).isGreaterThan(p.restrictiveness(5));
        assertThat(p.restrictiveness(5)).isGreaterThan(p.restrictiveness(2));
        assertThat(p.linkRadiusM()).isEqualTo(20 * Math.sqrt(2));
        assertThat(p.roadGradeWindowM()).isEqualTo(50);
        assertThat(p.withSpacing(10).roadGradeWindowM()).as("kept by a copy").isEqualTo(50);
    }

    private String defaults() throws Exception {
        try (var in = ConfigSource.defaults().open(TerrainParams.FILE)) {
            return new String(in.readAllBytes(), java.nio.charset.StandardCharsets.UTF_8);
        }
    }

    @Test
    void badValuesAreRefusedNamingFileAndKey() throws Exception {
        Files.writeString(dir.resolve("terrain.yaml"), defaults().replace("spacing_m: 20", "spacing_m: 0"));
        assertThatThrownBy(() -> TerrainParams.load(new ConfigSource(dir))).isInstanceOf(DataException.class)
                .hasMessageContaining(dir.resolve("terrain.yaml").toString())
                .hasMessageContaining("spacing_m must be between 1 and 10000 metres, not 0.0");
        Files.writeString(dir.resolve("terrain.yaml"), defaults().replace("restrictiveness_order: [11, 2, 3, 4, 5, 9]",
                "restrictiveness_order: [11, 2, 3, 4, 9]"));
        assertThatThrownBy(() -> TerrainParams.load(new ConfigSource(dir))).isInstanceOf(DataException.class)
                .hasMessageContaining("buildable class 5 is missing from restrictiveness_order");
        Files.writeString(dir.resolve("terrain.yaml"), defaults().replace("neighbours: 8", "neighbours: twelve"));
        assertThatThrownBy(() -> TerrainParams.load(new ConfigSource(dir))).isInstanceOf(DataException.class)
                .hasMessageContaining("'neighbours' must be a number");
        Files.writeString(dir.resolve("terrain.yaml"), defaults().replace("water_classes: [9]",
                "water_classes: [9, 300]"));
        assertThatThrownBy(() -> TerrainParams.load(new ConfigSource(dir))).isInstanceOf(DataException.class)
                .hasMessageContaining(": field 'water_classes[1]' is 300, outside the allowed range 0 .. 255 (LAS class"
                        + " code)");
        Files.writeString(dir.resolve("terrain.yaml"), defaults().replace("road_grade_window_m: 50",
                "road_grade_window_m: 0.5"));
        assertThatThrownBy(() -> TerrainParams.load(new ConfigSource(dir))).isInstanceOf(DataException.class)
                .hasMessageContaining(dir.resolve("terrain.yaml").toString())
                .hasMessageContaining("'road_grade_window_m' is 0.5, outside the allowed range 1 .. 10000 m");
    }

    @Test
    void overridesAreValidatedToo() {
        TerrainParams p = TerrainParams.load(ConfigSource.defaults());
        assertThat(p.withSpacing(10).spacingM()).isEqualTo(10);
        assertThatThrownBy(() -> p.withNeighbours(12)).isInstanceOf(DataException.class)
                .hasMessageContaining("neighbours must be 8 or 16, not 12");
        assertThat(p.withRoadGradeWindow(100).withBbox(null).roadGradeWindowM()).isEqualTo(100);
        assertThatThrownBy(() -> p.withRoadGradeWindow(20_000)).isInstanceOf(DataException.class)
                .hasMessageContaining("road_grade_window_m must be between 1 and 10000 metres, not 20000.0");
    }
}
