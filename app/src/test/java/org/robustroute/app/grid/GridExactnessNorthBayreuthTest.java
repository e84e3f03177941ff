package org.robustroute.app.grid;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.robustroute.app.NeudrossenfeldGraph;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.Graph;
import org.robustroute.graph.NodeKind;
import org.robustroute.graph.Progress;
import org.robustroute.graph.RoadSpeeds;
import org.robustroute.graph.alt.AlternativeConfig;
import org.robustroute.graph.alt.AlternativeRoutes;
import org.robustroute.graph.alt.AlternativeSet;
import org.robustroute.graph.index.LocationIndex;
import org.robustroute.graph.osm.OsmImporter;
import org.robustroute.graph.osm.RoadConfig;
import org.robustroute.graph.routing.AlgorithmKind;
import org.robustroute.graph.routing.EdgePath;
import org.robustroute.graph.routing.Router;
import org.robustroute.robustness.Conditions;
import org.robustroute.robustness.ConditionsWeighting;
import org.robustroute.robustness.sim.EdgeLocator;
import org.robustroute.robustness.sim.RoadblockSimulator;
import org.robustroute.robustness.sim.RouteSimulation;
import org.robustroute.robustness.sim.SampleResult;
import org.robustroute.robustness.sim.SimulationConfig;
import org.robustroute.terrain.TerrainMerger.Representation;
import org.robustroute.terrain.TerrainParams;
import org.robustroute.terrain.TerrainPreprocessor;

/**
 * The implicit terrain grid is exact (issue 12): on the demo area of North Bayreuth, every routing algorithm on the
 * grid graph gives the cost and the route of plain Dijkstra on the same merge stored as edge records, and the
 * alternatives and the roadblock simulator's penalties are the same on both.
 */
class GridExactnessNorthBayreuthTest {
    static ConfigSource cs;
    static RoadSpeeds speeds;
    static Graph grid;
    static Graph records;
    /** Grid node id to the node id of the edge-record graph (cells are numbered densely there), -1 for no node. */
    static int[] toRecord;

    @BeforeAll
    static void buildBoth() {
        cs = new ConfigSource(NeudrossenfeldGraph.ROOT.resolve("config"));
        speeds = RoadConfig.load(cs);
        Path osm = NeudrossenfeldGraph.DATA.resolve("north-bayreuth.osm.pbf");
        Graph roads = OsmImporter.importFile(osm, speeds, Progress.NONE).graph();
        grid = merge(roads, osm, Representation.GRID);
        records = merge(roads, osm, Representation.EDGE_RECORDS);
        toRecord = new int[grid.nodeCount()];
        for (int n = 0, k = 0; n < grid.nodeCount(); n++) {
            toRecord[n] = grid.isNode(n) ? k++ : -1;
        }
    }

    private static Graph merge(Graph roads, Path osm, Representation r) {
        return TerrainPreprocessor.run(roads, osm, List.of(NeudrossenfeldGraph.DATA.resolve(
                        "north-bayreuth_srtm3_dem.tif")),
                List.of(NeudrossenfeldGraph.DATA.resolve("north-bayreuth_landclass_las.tif")),
                TerrainParams.load(cs), Double.NaN, null, TerrainPreprocessor.NO_DEFAULT_CLASS, cs, Progress.NONE, r)
                .merge().graph();
    }

    private static ConditionsWeighting weighting(Graph g, String weather) {
        return new ConditionsWeighting(g, speeds, Conditions.load(cs, "radar-truck", weather, null));
    }

    /** @return seeded random pairs of road nodes (the same ids in both graphs) */
    private static int[][] pairs(long seed, int count) {
        Random r = new Random(seed);
        int[][] out = new int[count][];
        for (int i = 0; i < count; ) {
            int s = r.nextInt(grid.explicitNodeCount());
            int t = r.nextInt(grid.explicitNodeCount());
            if (s != t && grid.nodeKind(s) == NodeKind.ROAD && grid.nodeKind(t) == NodeKind.ROAD) {
                out[i++] = new int[]{s, t};
            }
        }
        return out;
    }

    private static int[] mappedNodes(EdgePath p) {
        int[] n = p.nodes();
        for (int i = 0; i < n.length; i++) {
            n[i] = toRecord[n[i]];
        }
        return n;
    }

    @Test
    void theGridHoldsTheRecordsNodesAndEdgesInAFractionOfTheMemory() {
        assertThat(grid.terrainCells()).isNotNull();
        assertThat(grid.liveNodeCount()).isEqualTo(records.nodeCount());
        assertThat(grid.liveEdgeCount()).isEqualTo(records.edgeCount());
        assertThat(grid.explicitEdgeCount()).isLessThan(records.edgeCount() / 5);
        long perCell = grid.terrainCells().bytes() / grid.terrainCells().cellCount();
        assertThat(perCell).isLessThan(30);
    }

    @Test
    void everyAlgorithmOnTheGridGivesDijkstrasCostAndRouteOnTheRecords() {
        assertThat(((org.robustroute.graph.routing.LandmarkAStar) AlgorithmKind.ALT.create(weighting(grid,
                "dry-summer"), 3)).usesLandmarks()).as("the grid's landmarks admit the conditions").isTrue();
        for (String weather : List.of("dry-summer", "after-rain")) {
            ConditionsWeighting wg = weighting(grid, weather);
            ConditionsWeighting wr = weighting(records, weather);
            int found = 0;
            for (int[] p : pairs(weather.length(), 16)) {
                EdgePath ref = new Router(wr, AlgorithmKind.DIJKSTRA).route(p[0], p[1]);
                List<String> runs = new java.util.ArrayList<>();
                List<Router> routers = new java.util.ArrayList<>();
                for (AlgorithmKind k : AlgorithmKind.values()) {
                    runs.add(k.toString());
                    routers.add(new Router(wg, k));
                }
                // the landmark searches also on a few of the graph's landmarks, chosen per query
                for (int active : new int[]{1, 3, 6}) {
                    for (AlgorithmKind k : List.of(AlgorithmKind.ALT, AlgorithmKind.BIALT)) {
                        runs.add(k + " on " + active + " active landmarks");
                        routers.add(new Router(wg, k.create(wg, active)));
                    }
                }
                for (int i = 0; i < runs.size(); i++) {
                    EdgePath got = routers.get(i).route(p[0], p[1]);
                    String at = weather + " " + runs.get(i) + " " + p[0] + "->" + p[1];
                    if (ref == null) {
                        assertThat(got).as(at).isNull();
                        continue;
                    }
                    assertThat(got).as(at).isNotNull();
                    assertThat(got.weight()).as(at).isEqualTo(ref.weight());
                    assertThat(mappedNodes(got)).as(at).isEqualTo(ref.nodes());
                }
                found += ref == null ? 0 : 1;
            }
            assertThat(found).as("routes found in " + weather).isGreaterThan(5);
        }
    }

    @Test
    void alternativesAreTheSameOnBoth() {
        ConditionsWeighting wg = weighting(grid, "dry-summer");
        ConditionsWeighting wr = weighting(records, "dry-summer");
        int several = 0;
        for (int[] p : pairs(7, 4)) {
            AlternativeSet a = new AlternativeRoutes(wg, AlternativeConfig.load(cs)).find(p[0], p[1]);
            AlternativeSet b = new AlternativeRoutes(wr, AlternativeConfig.load(cs)).find(p[0], p[1]);
            assertThat(a.routes()).hasSameSizeAs(b.routes());
            for (int i = 0; i < a.routes().size(); i++) {
                assertThat(a.routes().get(i).weight()).isEqualTo(b.routes().get(i).weight());
                assertThat(mappedNodes(a.routes().get(i).path())).isEqualTo(b.routes().get(i).path().nodes());
            }
            several += a.routes().size() > 1 ? 1 : 0;
        }
        assertThat(several).as("pairs with alternatives").isPositive();
    }

    @Test
    void roadblockPenaltiesAreTheSameOnBoth() {
        ConditionsWeighting wg = weighting(grid, "after-rain");
        ConditionsWeighting wr = weighting(records, "after-rain");
        var settings = SimulationConfig.load(cs);
        RoadblockSimulator sg = new RoadblockSimulator(wg, new EdgeLocator(new LocationIndex(grid)), settings);
        RoadblockSimulator sr = new RoadblockSimulator(wr, new EdgeLocator(new LocationIndex(records)), settings);
        int samples = 0;
        for (int[] p : pairs(11, 3)) {
            EdgePath rg = new Router(wg, AlgorithmKind.BIALT).route(p[0], p[1]);
            EdgePath rr = new Router(wr, AlgorithmKind.DIJKSTRA).route(p[0], p[1]);
            if (rr == null) {
                continue;
            }
            RouteSimulation a = sg.simulate(rg, Progress.NONE);
            RouteSimulation b = sr.simulate(rr, Progress.NONE);
            assertThat(a.samples()).hasSameSizeAs(b.samples());
            for (int i = 0; i < a.samples().size(); i++) {
                SampleResult x = a.samples().get(i);
                SampleResult y = b.samples().get(i);
                assertThat(x.verdict().penalty()).as("sample %d", i).isEqualTo(y.verdict().penalty());
                assertThat(x.verdict().cut()).isEqualTo(y.verdict().cut());
            }
            samples += a.samples().size();
        }
        assertThat(samples).isGreaterThan(20);
    }
}
