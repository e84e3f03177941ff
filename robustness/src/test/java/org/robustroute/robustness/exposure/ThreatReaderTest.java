package org.robustroute.robustness.exposure;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.ByteArrayInputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.DataException;
import org.robustroute.robustness.TestConfig;

class ThreatReaderTest {
    private final ThreatReader reader = new ThreatReader(2);

    private Threats parse(String json) {
        return reader.read(new ByteArrayInputStream(json.getBytes(StandardCharsets.UTF_8)), "t.geojson");
    }

    private static String point(String props) {
        return "{\"type\":\"FeatureCollection\",\"features\":[{\"type\":\"Feature\",\"geometry\":{\"type\":\"Point\","
                + "\"coordinates\":[11.6,50.0]},\"properties\":{" + props + "}}]}";
    }

    @Test
    void readsTheSampleThreatFile() {
        Threats t = reader.read(TestConfig.root().resolve("testdata/threats/bayreuth-study-area-threats.geojson"));
        assertThat(t.points()).hasSize(3);
        assertThat(t.points()).extracting(PointThreat::kind).contains(ThreatKind.RADAR, ThreatKind.EYE_LINEAR);
        assertThat(t.zones()).extracting(ThreatZone::mode).containsExactly(ThreatZone.Mode.NO_GO,
                ThreatZone.Mode.PENALTY);
        assertThat(t.zones().get(1).penaltySPerS()).isEqualTo(2);
    }

    @Test
    void pointGetsTheDefaultHeight() {
        PointThreat p = parse(point("\"kind\":\"eye-inverse\",\"range_m\":1500,\"rate_per_min\":0.5")).points().get(0);
        assertThat(p.heightM()).isEqualTo(2);
        assertThat(p.lat()).isEqualTo(50.0);
        assertThat(p.lon()).isEqualTo(11.6);
        assertThat(p.rangeM()).isEqualTo(1500);
    }

    @Test
    void unknownKindIsRefused() {
        assertThatThrownBy(() -> parse(point("\"kind\":\"sonar\",\"range_m\":1500,\"rate_per_min\":0.5")))
                .isInstanceOf(DataException.class)
                .hasMessage("t.geojson: feature 0 (Point): property 'kind' is 'sonar'; allowed values: eye-linear,"
                        + " eye-exponential, eye-inverse, radar");
    }

    @Test
    void negativeRangeIsRefused() {
        assertThatThrownBy(() -> parse(point("\"kind\":\"radar\",\"range_m\":-5,\"rate_per_min\":0.5")))
                .hasMessage("t.geojson: feature 0 (Point): property 'range_m' is -5, outside the allowed range 1"
                        + " .. 100000 m");
    }

    @Test
    void missingRateIsRefused() {
        assertThatThrownBy(() -> parse(point("\"kind\":\"radar\",\"range_m\":500")))
                .hasMessage("t.geojson: feature 0 (Point): missing property 'rate_per_min' (0 .. 1000 per"
                        + " minute)");
    }

    @Test
    void polygonNeedsAMode() {
        String json = "{\"type\":\"FeatureCollection\",\"features\":[{\"type\":\"Feature\",\"geometry\":"
                + "{\"type\":\"Polygon\",\"coordinates\":[[[11.6,50],[11.7,50],[11.7,50.1],[11.6,50]]]},"
                + "\"properties\":{}}]}";
        assertThatThrownBy(() -> parse(json))
                .hasMessage("t.geojson: feature 0 (Polygon): missing property 'mode' (no-go or penalty)");
    }

    @Test
    void notAFeatureCollectionIsRefused() {
        assertThatThrownBy(() -> parse("{\"type\":\"Feature\"}"))
                .hasMessage("t.geojson: expected a GeoJSON FeatureCollection with a 'features' list");
        assertThatThrownBy(() -> parse("{\"type\": "))
                .hasMessageStartingWith("t.geojson: not valid JSON at line 1");
    }

    @Test
    void swappedCoordinatesOutsideTheGlobeAreRefused() {
        String json = point("\"kind\":\"radar\",\"range_m\":500,\"rate_per_min\":1").replace("[11.6,50.0]",
                "[11.6,150.0]");
        assertThatThrownBy(() -> parse(json))
                .hasMessage("t.geojson: feature 0 (Point): position [11.6, 150.0] is not a longitude -180 .. 180"
                        + " and latitude -90 .. 90");
    }

    @Test
    void missingFileIsNamed() {
        assertThatThrownBy(() -> reader.read(Path.of("/nonexistent/t.geojson")))
                .hasMessage("threat file /nonexistent/t.geojson not found");
    }

    @Test
    void threatFileLargerThanTheLimitIsRefusedBeforeItIsRead(@org.junit.jupiter.api.io.TempDir Path dir)
            throws java.io.IOException {
        Path big = java.nio.file.Files.write(dir.resolve("big.geojson"), new byte[3 << 20]);
        System.setProperty("robustroute.limit.geojsonMb", "2");
        try {
            assertThatThrownBy(() -> new ThreatReader(2).read(big)).isInstanceOf(DataException.class)
                    .hasMessage("threat file " + big + " has 3.0 MiB, more than the limit of 2 MiB; if the file is"
                            + " right, raise the limit with -Drobustroute.limit.geojsonMb=N (for the robustroute"
                            + " launcher in ROBUSTROUTE_JAVA_OPTS)");
        } finally {
            System.clearProperty("robustroute.limit.geojsonMb");
        }
    }
}
