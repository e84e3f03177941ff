package org.robustroute.robustness.sim;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.Arrays;
import java.util.Random;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import net.jqwik.api.constraints.LongRange;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphBuilder;
import org.robustroute.graph.Progress;
import org.robustroute.graph.TestGraphs;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.index.LocationIndex;
import org.robustroute.graph.routing.AlgorithmKind;
import org.robustroute.graph.routing.EdgePath;
import org.robustroute.graph.routing.Router;

/**
 * The roadblock simulation on random graphs with an implicit terrain grid (empty cells whose ids are no node,
 * directions without an edge): the fast method equals one Dijkstra per block, and both equal the simulation on the
 * same graph turned into edge records, point by point.
 */
class ImplicitGridSimulationTest {

    @Property(tries = 30)
    void fastEqualsNaiveAndTheEdgeRecordsOnRandomImplicitGrids(@ForAll @LongRange(min = 1, max = 1_000_000) long seed,
                                                              @ForAll PenaltyModel model,
                                                              @ForAll @IntRange(min = 20, max = 90) int radiusM,
                                                              @ForAll boolean sixteen) {
        Graph grid = TestGraphs.randomGrid(seed, 40, 14, 12, sixteen ? 16 : 8);
        Graph records = GraphBuilder.from(grid).build();
        // record node k is the grid's k-th live node; edges match by their place in their source's out-edges
        int[] gridNode = new int[records.nodeCount()];
        for (int n = 0, k = 0; n < grid.nodeCount(); n++) {
            if (grid.isNode(n)) {
                gridNode[k++] = n;
            }
        }
        int[] gridEdge = new int[records.edgeCount()];
        int[] rb = new int[records.maxDegree()];
        int[] gb = new int[grid.maxDegree()];
        for (int n = 0; n < records.nodeCount(); n++) {
            int k = records.outEdges(n, rb);
            assertThat(grid.outEdges(gridNode[n], gb)).isEqualTo(k);
            for (int i = 0; i < k; i++) {
                gridEdge[rb[i]] = gb[i];
            }
        }
        Weighting wg = SimTestGraphs.weighting(grid);
        Weighting wr = SimTestGraphs.weighting(records);
        Random rnd = new Random(seed);
        EdgePath routeR = null;
        for (int attempt = 0; attempt < 20 && (routeR == null || routeR.lengthM() < 300); attempt++) {
            routeR = new Router(wr, AlgorithmKind.DIJKSTRA).route(rnd.nextInt(records.nodeCount()),
                    rnd.nextInt(records.nodeCount()));
        }
        if (routeR == null || routeR.lengthM() < 300) {
            return; // disconnected draw; the property is about routes that exist
        }
        int s = records.source(routeR.edges()[0]);
        int t = records.target(routeR.edges()[routeR.edges().length - 1]);
        EdgePath routeG = new Router(wg, AlgorithmKind.DIJKSTRA).route(gridNode[s], gridNode[t]);
        assertThat(routeG.weight()).isCloseTo(routeR.weight(), within(1e-9));

        SimulationSettings fast = SimTestGraphs.settings(23, radiusM, model, DetourMethod.FAST, 1)
                .withMergeRuns(false);
        EdgeLocator onGrid = new EdgeLocator(new LocationIndex(grid));
        RouteSimulation fg = new RoadblockSimulator(wg, onGrid, fast).simulate(routeG, Progress.NONE);
        RouteSimulation ng = new RoadblockSimulator(wg, onGrid, fast.withMethod(DetourMethod.NAIVE))
                .simulate(routeG, Progress.NONE);
        FastMatchesNaiveTest.assertSame(fg.samples(), ng.samples());
        RouteSimulation fr = new RoadblockSimulator(wr, new EdgeLocator(new LocationIndex(records)), fast)
                .simulate(routeR, Progress.NONE);
        assertThat(fg.samples()).hasSameSizeAs(fr.samples());
        for (int i = 0; i < fr.samples().size(); i++) {
            BlockVerdict a = fr.samples().get(i).verdict();
            BlockVerdict b = fg.samples().get(i).verdict();
            int[] closed = new int[a.closedEdges().length];
            for (int k = 0; k < closed.length; k++) {
                closed[k] = gridEdge[a.closedEdges()[k]];
            }
            Arrays.sort(closed);
            assertThat(b.closedEdges()).as("closed edges at point %d", i).isEqualTo(closed);
            assertThat(b.cut()).as("cut at point %d", i).isEqualTo(a.cut());
            if (!a.cut()) {
                assertThat(b.penalty()).as("penalty at point %d", i).isCloseTo(a.penalty(), within(1e-6));
            }
        }
    }
}
