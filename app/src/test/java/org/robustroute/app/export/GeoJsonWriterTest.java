package org.robustroute.app.export;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.attribute.PosixFilePermission;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.graph.BBox;
import org.robustroute.graph.DataException;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Progress;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.routing.EdgePath;

class GeoJsonWriterTest {
    private static final ObjectMapper JSON = new ObjectMapper();

    @TempDir
    java.nio.file.Path dir;

    private static List<JsonNode> features(JsonNode root, String kind) {
        List<JsonNode> out = new ArrayList<>();
        root.get("features").forEach(f -> {
            if (kind == null || kind.equals(f.get("properties").path("feature").asText())) {
                out.add(f);
            }
        });
        return out;
    }

    @Test
    void wholeGraphHasEveryNodeAndEdgeWithAllAttributes() throws IOException {
        Graph g = ExportFixtures.graph();
        java.nio.file.Path out = dir.resolve("graph.geojson");
        GeoJsonWriter.writeGraph(g, out);
        JsonNode root = JSON.readTree(out.toFile());
        assertThat(root.get("type").asText()).isEqualTo("FeatureCollection");
        List<JsonNode> nodes = features(root, "node");
        List<JsonNode> edges = features(root, "edge");
        assertThat(nodes).hasSize(g.nodeCount());
        assertThat(edges).hasSize(g.edgeCount());

        for (JsonNode n : nodes) {
            int id = n.get("properties").get("id").asInt();
            assertThat(n.get("geometry").get("type").asText()).isEqualTo("Point");
            assertThat(n.get("geometry").get("coordinates").get(0).asDouble()).isEqualTo(g.lon(id));
            assertThat(n.get("geometry").get("coordinates").get(1).asDouble()).isEqualTo(g.lat(id));
            JsonNode ele = n.get("properties").get("elevation_m");
            if (Float.isNaN(g.elevation(id))) {
                assertThat(ele.isNull()).isTrue();
            } else {
                assertThat(ele.floatValue()).isEqualTo(g.elevation(id));
            }
        }
        for (JsonNode f : edges) {
            JsonNode p = f.get("properties");
            int e = p.get("id").asInt();
            JsonNode coords = f.get("geometry").get("coordinates");
            assertThat(f.get("geometry").get("type").asText()).isEqualTo("LineString");
            assertThat(coords.size()).isEqualTo(g.pointCount(e));
            for (int i = 0; i < g.pointCount(e); i++) {
                assertThat(coords.get(i).get(0).asDouble()).isEqualTo(g.pointLon(e, i));
                assertThat(coords.get(i).get(1).asDouble()).isEqualTo(g.pointLat(e, i));
            }
            assertThat(p.get("source").asInt()).isEqualTo(g.source(e));
            assertThat(p.get("target").asInt()).isEqualTo(g.target(e));
            assertThat(p.get("length_m").asDouble()).isEqualTo(g.length(e));
            assertThat(p.has("time_s")).as("no weighting, no time").isFalse();
        }
        JsonNode bridge = edges.stream().filter(f -> f.get("properties").get("bridge").asBoolean()).findFirst()
                .orElseThrow().get("properties");
        assertThat(bridge.get("name").asText()).isEqualTo(ExportFixtures.TRICKY_NAME);
        assertThat(bridge.get("kind").asText()).isEqualTo("road");
        assertThat(bridge.get("road_class").asText()).isEqualTo("primary");
        assertThat(bridge.get("surface").asText()).isEqualTo("asphalt");
        assertThat(bridge.get("speed_kmh").asDouble()).isEqualTo(50);
        assertThat(Math.abs(bridge.get("grade").floatValue())).isEqualTo(0.0286f);
        assertThat(bridge.get("cross_slope").isNull()).isTrue();
        assertThat(bridge.get("land_class").isNull()).isTrue();
        assertThat(bridge.get("way_id").asLong()).isEqualTo(4242L);
        assertThat(bridge.get("tunnel").asBoolean()).isFalse();
        assertThat(bridge.get("flags").asInt()).isEqualTo(1);

        JsonNode oneway = edges.stream().filter(f -> f.get("properties").get("oneway").asBoolean()).findFirst()
                .orElseThrow().get("properties");
        assertThat(oneway.get("roundabout").asBoolean()).isTrue();
        assertThat(oneway.get("road_class").asText()).isEqualTo("residential");
        assertThat(oneway.get("speed_kmh").isNull()).as("no maxspeed").isTrue();
        assertThat(oneway.get("name").isNull()).isTrue();

        JsonNode terrain = edges.stream().filter(f -> f.get("properties").get("kind").asText().equals("terrain"))
                .findFirst().orElseThrow().get("properties");
        assertThat(terrain.get("road_class").isNull()).isTrue();
        assertThat(terrain.get("surface").asText()).isEqualTo("offroad");
        assertThat(terrain.get("land_class").asInt()).isEqualTo(3);
        assertThat(terrain.get("cross_slope").floatValue()).isEqualTo(0.12f);
        assertThat(terrain.get("way_id").isNull()).isTrue();
    }

    @Test
    void edgeTimeUnderWeightingIsNullWhenInfeasible() throws IOException {
        Graph g = ExportFixtures.graph();
        Weighting w = ExportFixtures.tenMetresPerSecondNoTerrain(g);
        java.nio.file.Path out = dir.resolve("timed.geojson");
        GeoJsonWriter.writeGraph(g, out, null, w, Progress.NONE);
        JsonNode root = JSON.readTree(out.toFile());
        assertThat(root.get("time_weighting").asText()).isEqualTo("ten");
        int nulls = 0;
        for (JsonNode f : features(root, "edge")) {
            JsonNode p = f.get("properties");
            int e = p.get("id").asInt();
            if (Double.isInfinite(w.time(e))) {
                assertThat(p.get("time_s").isNull()).isTrue();
                nulls++;
            } else {
                assertThat(p.get("time_s").asDouble()).isCloseTo(g.length(e) / 10, within(1e-9));
            }
        }
        assertThat(nulls).isEqualTo(1);
    }

    @Test
    void boxExportHoldsNodesInsideAndEdgesTouchingTheBox() throws IOException {
        Graph g = ExportFixtures.graph();
        // around node 2 only: holds node 2, the edge 1->2 that ends there and the terrain edge 2->3
        BBox box = new BBox(11.5890, 49.9605, 11.5910, 49.9615);
        java.nio.file.Path out = dir.resolve("part.geojson");
        GeoJsonWriter.writeGraph(g, out, box, null, Progress.NONE);
        JsonNode root = JSON.readTree(out.toFile());
        assertThat(features(root, "node")).extracting(f -> f.get("properties").get("id").asInt()).containsExactly(2);
        assertThat(features(root, "edge")).extracting(f -> g.source(f.get("properties").get("id").asInt()) + "-"
                + g.target(f.get("properties").get("id").asInt())).containsExactlyInAnyOrder("1-2", "2-3");
    }

    @Test
    void routesCarryLabelColourTimeLengthAndExtraFigures() throws IOException {
        Graph g = ExportFixtures.graph();
        Weighting w = ExportFixtures.tenMetresPerSecondNoTerrain(g);
        int e01 = g.findEdge(0, 1);
        int e12 = g.findEdge(1, 2);
        // starts a quarter along 0->1, ends half way along 1->2
        EdgePath mid = EdgePath.of(w, List.of(new EdgePath.Segment(e01, 0.25, 1), new EdgePath.Segment(e12, 0, 0.5)), 7);
        Map<String, Object> figures = new LinkedHashMap<>();
        figures.put("robustness_index", 0.83);
        figures.put("penalties_s", new double[]{1.5, Double.POSITIVE_INFINITY});
        figures.put("cut", Boolean.FALSE);
        figures.put("nested", Map.of("p90_s", 12));
        EdgePath whole = EdgePath.ofEdges(w, new int[]{e01, e12}, 3);
        java.nio.file.Path out = dir.resolve("routes.geojson");
        GeoJsonWriter.writeRoutes(List.of(new ExportRoute(mid, "fastest", "#e41a1c", figures),
                ExportRoute.of(whole, "whole")), out);

        JsonNode root = JSON.readTree(out.toFile());
        List<JsonNode> routes = features(root, null);
        assertThat(routes).hasSize(2);
        JsonNode p = routes.get(0).get("properties");
        assertThat(p.get("label").asText()).isEqualTo("fastest");
        assertThat(p.get("colour").asText()).isEqualTo("#e41a1c");
        assertThat(p.get("time_s").asDouble()).isCloseTo(mid.timeS(), within(1e-9));
        assertThat(p.get("length_m").asDouble()).isCloseTo(mid.lengthM(), within(1e-9));
        assertThat(p.get("edges")).extracting(JsonNode::asInt).containsExactly(e01, e12);
        assertThat(p.get("robustness_index").asDouble()).isEqualTo(0.83);
        assertThat(p.get("penalties_s").get(0).asDouble()).isEqualTo(1.5);
        assertThat(p.get("penalties_s").get(1).isNull()).as("infinite penalty").isTrue();
        assertThat(p.get("cut").asBoolean()).isFalse();
        assertThat(p.get("nested").get("p90_s").asInt()).isEqualTo(12);

        double[][] line = mid.polyline();
        JsonNode coords = routes.get(0).get("geometry").get("coordinates");
        assertThat(coords.size()).isEqualTo(line[0].length);
        for (int i = 0; i < coords.size(); i++) {
            assertThat(coords.get(i).get(0).asDouble()).isEqualTo(line[1][i]);
            assertThat(coords.get(i).get(1).asDouble()).isEqualTo(line[0][i]);
        }
        // elevation interpolated along the edges: node 1 is at 352 m, node 2 at 360 m, half way 356 m
        assertThat(coords.get(coords.size() - 1).get(2).asDouble()).isCloseTo(356, within(1e-6));
        JsonNode q = routes.get(1).get("properties");
        assertThat(q.get("colour").isNull()).isTrue();
        JsonNode wholeCoords = routes.get(1).get("geometry").get("coordinates");
        assertThat(wholeCoords.get(0).get(2).asDouble()).isEqualTo(350);
        assertThat(wholeCoords.get(wholeCoords.size() - 1).get(2).asDouble()).isEqualTo(360);
    }

    @Test
    void emptyRouteHasNullGeometry() throws IOException {
        Graph g = ExportFixtures.graph();
        EdgePath empty = EdgePath.of(ExportFixtures.tenMetresPerSecondNoTerrain(g), List.of(), 0);
        java.nio.file.Path out = dir.resolve("empty.geojson");
        GeoJsonWriter.writeRoutes(List.of(ExportRoute.of(empty, "here")), out);
        JsonNode f = JSON.readTree(out.toFile()).get("features").get(0);
        assertThat(f.get("geometry").isNull()).isTrue();
        assertThat(f.get("properties").get("length_m").asDouble()).isZero();
    }

    @Test
    void writtenFileIsReadableByOthers() throws IOException {
        java.nio.file.Path out = dir.resolve("graph.geojson");
        GeoJsonWriter.writeGraph(ExportFixtures.graph(), out);
        assertThat(Files.getPosixFilePermissions(out)).contains(PosixFilePermission.OTHERS_READ);
    }

    @Test
    void writingIntoMissingDirectoryFailsClearlyAndLeavesNothing() {
        java.nio.file.Path out = dir.resolve("missing/graph.geojson");
        assertThatThrownBy(() -> GeoJsonWriter.writeGraph(ExportFixtures.graph(), out))
                .isInstanceOf(DataException.class)
                .hasMessage("GeoJSON file " + out + ": cannot write it, directory " + dir.resolve("missing")
                        + " does not exist; create it first or choose another output path");
        assertThat(dir.resolve("missing")).doesNotExist();
    }

    @Test
    void cancelledExportLeavesTheOldFileAndNoTemporaryFile() throws IOException {
        java.nio.file.Path out = dir.resolve("graph.geojson");
        Files.writeString(out, "old");
        Graph big = ExportFixtures.grid(100);
        Progress cancel = new Progress() {
            @Override
            public void update(String stage, long done, long total) {
            }

            @Override
            public boolean isCancelled() {
                return true;
            }
        };
        assertThatThrownBy(() -> GeoJsonWriter.writeGraph(big, out, null, null, cancel))
                .isInstanceOf(Progress.CancelledException.class);
        assertThat(out).hasContent("old");
        try (Stream<java.nio.file.Path> s = Files.list(dir)) {
            assertThat(s.map(p -> p.getFileName().toString())).containsExactly("graph.geojson");
        }
    }
}
