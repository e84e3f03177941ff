package org.robustroute.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.robustroute.app.NeudrossenfeldGraph;
import org.robustroute.app.export.GeoJsonWriter;
import org.robustroute.graph.BBox;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Progress;
import org.robustroute.graph.routing.Snap;
import org.robustroute.robustness.Conditions;
import org.robustroute.robustness.ConditionsWeighting;

/**
 * The users of the graph in robustness and app give on the implicit terrain grid what they give on the edge records
 * of the same merge (GridExactnessNorthBayreuthTest pins routes, alternatives and roadblock penalties) (the real 2.9 km x 3.3 km part of North Bayreuth east of Neudrossenfeld): the grid leaves ids
 * that are no node or edge, and lists a cell's edges instead of one id range. The k-th live node of the grid is
 * node k of the records; edges are matched by their place in their source's list of out-edges (the grid numbers
 * the explicit road and link edges before the cells' edges, the records mix them).
 */
class ImplicitGridUsersNorthBayreuthTest {
    private static final Path THREATS = NeudrossenfeldGraph.ROOT.resolve(
            "testdata/threats/bayreuth-study-area-threats.geojson");
    private static final ObjectMapper JSON = new ObjectMapper();

    static NeudrossenfeldGraph fixture;
    static Graph records;
    static Graph grid;
    /** grid id of record node k and of record edge k */
    static int[] gridNode;
    static int[] gridEdge;

    @TempDir
    Path dir;

    @BeforeAll
    static void build() {
        fixture = NeudrossenfeldGraph.get();
        grid = fixture.graph;
        records = fixture.records();
        assertThat(records.terrainCells()).isNull();
        assertThat(grid.terrainCells()).isNotNull();
        assertThat(grid.nodeCount()).as("the grid leaves ids without a node").isGreaterThan(grid.liveNodeCount());
        assertThat(grid.edgeCount()).as("and ids without an edge").isGreaterThan(grid.liveEdgeCount());
        assertThat(grid.liveNodeCount()).isEqualTo(records.nodeCount());
        assertThat(grid.liveEdgeCount()).isEqualTo(records.edgeCount());
        gridNode = new int[records.nodeCount()];
        for (int n = 0, k = 0; n < grid.nodeCount(); n++) {
            if (grid.isNode(n)) {
                gridNode[k++] = n;
            }
        }
        gridEdge = new int[records.edgeCount()];
        int[] rb = new int[records.maxDegree()];
        int[] gb = new int[grid.maxDegree()];
        for (int n = 0; n < records.nodeCount(); n++) {
            int k = records.outEdges(n, rb);
            assertThat(grid.outEdges(gridNode[n], gb)).as("out-edges of node %d", n).isEqualTo(k);
            for (int i = 0; i < k; i++) {
                assertThat(grid.target(gb[i])).as("edge %d", rb[i]).isEqualTo(gridNode[records.target(rb[i])]);
                gridEdge[rb[i]] = gb[i];
            }
        }
    }

    private static Conditions conditions(String weather, boolean threats) {
        return Conditions.load(fixture.config, null, weather, threats ? THREATS : null);
    }

    @ParameterizedTest
    @CsvSource({"dry-summer, false", "after-rain, false", "dry-summer, true"})
    void conditionsWeightingGivesEveryLiveEdgeTheCostsOfItsRecordAndClosesTheIdsWithoutAnEdge(String weather,
                                                                                               boolean threats) {
        Conditions c = conditions(weather, threats);
        ConditionsWeighting r = new ConditionsWeighting(records, fixture.speeds, c);
        ConditionsWeighting g = new ConditionsWeighting(grid, fixture.speeds, c);
        assertThat(g.minWeightPerMetre()).isEqualTo(r.minWeightPerMetre());
        int exposed = 0;
        for (int k = 0; k < gridEdge.length; k++) {
            int e = gridEdge[k];
            String at = "edge " + k + " (grid id " + e + ")";
            assertThat(g.weight(e)).as(at).isEqualTo(r.weight(k));
            assertThat(g.time(e)).as(at).isEqualTo(r.time(k));
            assertThat(g.risk(e)).as(at).isEqualTo(r.risk(k));
            assertThat(g.groundUnit(e)).as(at).isEqualTo(r.groundUnit(k));
            assertThat(g.slopeProbability(e)).as(at).isEqualTo(r.slopeProbability(k));
            assertThat(g.bearingProbability(e)).as(at).isEqualTo(r.bearingProbability(k));
            assertThat(g.exposureProbability(e)).as(at).isEqualTo(r.exposureProbability(k));
            exposed += r.exposureProbability(k) < 1 ? 1 : 0;
        }
        assertThat(exposed > 0).as("the threats reach the area").isEqualTo(threats);
        for (int e = 0; e < grid.edgeCount(); e++) {
            if (!grid.isEdge(e)) {
                assertThat(g.weight(e)).as("id %d is no edge", e).isEqualTo(Double.POSITIVE_INFINITY);
            }
        }
    }


    @Test
    void infoCountsTheLiveNodesAndEdges() {
        List<String> r = List.of(GraphInfo.describe(records).split("\n"));
        List<String> g = List.of(GraphInfo.describe(grid).split("\n"));
        // nodes, edges (by kind), bounding box and road rules; the grid adds a line about its cells
        for (String line : List.of("nodes: ", "edges: ", "bounding box", "road rules: ")) {
            assertThat(g.stream().filter(l -> l.startsWith(line)).toList()).as(line)
                    .isEqualTo(r.stream().filter(l -> l.startsWith(line)).toList()).hasSize(1);
        }
        assertThat(g.get(0)).startsWith("nodes: " + records.nodeCount() + " (");
    }

    @Test
    void benchPairsStartAtNodesWithAnOpenEdge() {
        ConditionsWeighting g = new ConditionsWeighting(grid, fixture.speeds, conditions("dry-summer", false));
        List<Snap[]> pairs = BenchPairs.random(g, 200, 42, Path.of("grid.rrg"));
        assertThat(pairs).hasSize(200);
        for (Snap[] p : pairs) {
            for (Snap s : p) {
                assertThat(grid.isEdge(s.edge())).isTrue();
                assertThat(grid.isNode(grid.source(s.edge()))).isTrue();
                assertThat(g.weight(s.edge())).isFinite();
            }
        }
    }

    @Test
    void geoJsonOfABoxHoldsTheSameFeaturesOnTheGridAsOnTheRecords() throws IOException {
        // 600 m x 450 m of fields and roads in the middle of the area
        BBox box = new BBox(11.535, 50.000, 11.5435, 50.004);
        Path r = dir.resolve("records.geojson");
        Path g = dir.resolve("grid.geojson");
        GeoJsonWriter.writeGraph(records, r, box, null, Progress.NONE);
        GeoJsonWriter.writeGraph(grid, g, box, null, Progress.NONE);
        List<String> fr = features(r, false);
        List<String> fg = features(g, true);
        assertThat(fr.size()).isGreaterThan(1000);
        assertThat(fg).containsExactlyInAnyOrderElementsOf(fr);
    }

    /** @return the features as text, ids of the grid turned into those of the records */
    private static List<String> features(Path file, boolean onGrid) throws IOException {
        int[] nodeIndex = null;
        int[] edgeIndex = null;
        if (onGrid) {
            nodeIndex = index(gridNode, grid.nodeCount());
            edgeIndex = index(gridEdge, grid.edgeCount());
        }
        List<String> out = new ArrayList<>();
        for (JsonNode f : JSON.readTree(file.toFile()).get("features")) {
            ObjectNode p = (ObjectNode) f.get("properties");
            boolean node = p.get("feature").asText().equals("node");
            if (onGrid) {
                int id = p.get("id").asInt();
                assertThat(node ? grid.isNode(id) : grid.isEdge(id)).as("%s id %d", p.get("feature"), id).isTrue();
                p.put("id", node ? nodeIndex[id] : edgeIndex[id]);
                if (!node) {
                    p.put("source", nodeIndex[p.get("source").asInt()]);
                    p.put("target", nodeIndex[p.get("target").asInt()]);
                }
            }
            out.add(f.toString());
        }
        return out;
    }

    private static int[] index(int[] live, int ids) {
        int[] out = new int[ids];
        java.util.Arrays.fill(out, -1);
        for (int k = 0; k < live.length; k++) {
            out[live[k]] = k;
        }
        return out;
    }
}
