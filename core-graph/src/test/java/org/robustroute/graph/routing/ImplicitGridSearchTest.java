package org.robustroute.graph.routing;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import org.robustroute.graph.EdgeKind;
import org.robustroute.graph.FastestWeighting;
import org.robustroute.graph.Graph;
import org.robustroute.graph.TestGraphs;
import org.robustroute.graph.fuzz.FuzzChecks;

/**
 * The searches on graphs with an implicit terrain grid, where a node's edges are no id range and some node and edge
 * ids (empty cells, directions without an edge) are no node or edge: the same costs as the plain reference Dijkstra.
 */
class ImplicitGridSearchTest {

    private static Graph grid(long seed, int neighbours) {
        Graph g = TestGraphs.randomGrid(seed, 40, 14, 12, neighbours);
        // the case under test: ids that are no node and ids that are no edge
        assertThat(g.liveNodeCount()).isLessThan(g.nodeCount());
        assertThat(g.liveEdgeCount()).isLessThan(g.edgeCount());
        FuzzChecks.assertSaneGraph(g);
        return g;
    }

    @ParameterizedTest
    @EnumSource(AlgorithmKind.class)
    void everyAlgorithmMatchesTheReferenceDijkstraOnImplicitGrids(AlgorithmKind kind) {
        int overTerrain = 0;
        for (long seed = 1; seed <= 6; seed++) {
            for (int neighbours : new int[]{8, 16}) {
                Graph g = grid(seed, neighbours);
                FastestWeighting w = TestGraphs.fastest(g);
                RoutingAlgorithm alg = kind.create(w);
                Random r = new Random(seed * 31 + neighbours);
                for (int q = 0; q < 15; q++) {
                    int s = TestGraphs.randomNode(g, r);
                    int t = TestGraphs.randomNode(g, r);
                    String what = "seed " + seed + ", " + neighbours + " neighbours, " + s + "->" + t;
                    double expected = ReferenceDijkstra.cost(w, s, t);
                    SearchResult res = alg.search(s, t);
                    if (Double.isInfinite(expected)) {
                        assertThat(res.found()).as(what).isFalse();
                        continue;
                    }
                    assertThat(res.weight()).as(what).isCloseTo(expected, within(1e-6));
                    int at = s;
                    for (int e : res.edges()) {
                        assertThat(g.isEdge(e)).as(what).isTrue();
                        assertThat(g.source(e)).as(what).isEqualTo(at);
                        at = g.target(e);
                        overTerrain += g.edgeKind(e) == EdgeKind.TERRAIN ? 1 : 0;
                    }
                    assertThat(at).as(what).isEqualTo(t);
                }
            }
        }
        assertThat(overTerrain).as("grid edges on the routes").isGreaterThan(100);
    }

    @Test
    void shortestPathTreesGiveTheReferenceCostOfEveryNode() {
        for (int neighbours : new int[]{8, 16}) {
            Graph g = grid(9, neighbours);
            FastestWeighting w = TestGraphs.fastest(g);
            Random r = new Random(neighbours);
            int root = TestGraphs.randomNode(g, r);
            ShortestPathTree fwd = ShortestPathTree.forward(w, root);
            ShortestPathTree bwd = ShortestPathTree.backward(w, root);
            int settled = 0;
            for (int v = 0; v < g.nodeCount(); v++) {
                if (!g.isNode(v)) {
                    assertThat(fwd.isSettled(v) || bwd.isSettled(v)).as("id %d is no node", v).isFalse();
                    continue;
                }
                double to = ReferenceDijkstra.cost(w, root, v);
                double from = ReferenceDijkstra.cost(w, v, root);
                assertSameCost(fwd.weight(v), to, root + " -> " + v);
                assertSameCost(bwd.weight(v), from, v + " -> " + root);
                settled += fwd.isSettled(v) ? 1 : 0;
            }
            assertThat(settled).isEqualTo(fwd.settledCount()).isGreaterThan(g.liveNodeCount() / 2);
        }
    }

    private static void assertSameCost(double actual, double expected, String what) {
        if (Double.isInfinite(expected)) {
            assertThat(actual).as(what).isInfinite();
        } else {
            assertThat(actual).as(what).isCloseTo(expected, within(1e-6));
        }
    }
}
