package org.robustroute.graph.routing;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.Random;
import org.robustroute.graph.FastestWeighting;
import org.robustroute.graph.Graph;
import org.robustroute.graph.ShortestWeighting;
import org.robustroute.graph.TestGraphs;
import org.robustroute.graph.Weighting;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

/** Every algorithm over the same fixtures, and against a plain reference Dijkstra on random graphs. */
class RoutingAlgorithmTest {

    /*
     * Two ways from 0 to 3: the short way over 1 is slow (10 km/h), the long way over 2 is fast (100 km/h).
     *
     *   0 --10-- 1 --10-- 3
     *    \               /
     *     100         100
     *       \         /
     *        ---- 2 --
     */
    private static Graph twoWays() {
        TestGraphs.Grid g = new TestGraphs.Grid();
        int n0 = g.node(0, 0);
        int n1 = g.node(2, 0);
        int n2 = g.node(2, 3);
        int n3 = g.node(4, 0);
        g.road(n0, n1, 10).road(n1, n3, 10).road(n0, n2, 100).road(n2, n3, 100);
        return g.build();
    }

    @ParameterizedTest
    @EnumSource(AlgorithmKind.class)
    void fastestTakesTheLongFastRoad(AlgorithmKind kind) {
        Graph g = twoWays();
        Weighting w = TestGraphs.fastest(g);
        SearchResult r = kind.create(w).search(0, 3);
        assertThat(r.found()).isTrue();
        EdgePath p = EdgePath.ofEdges(w, r.edges(), r.visited());
        assertThat(p.nodes()).containsExactly(0, 2, 3);
        assertThat(p.weight()).isCloseTo(r.weight(), within(1e-9));
    }

    @ParameterizedTest
    @EnumSource(AlgorithmKind.class)
    void shortestTakesTheShortSlowRoad(AlgorithmKind kind) {
        Graph g = twoWays();
        Weighting w = new ShortestWeighting(TestGraphs.fastest(g));
        SearchResult r = kind.create(w).search(0, 3);
        assertThat(EdgePath.ofEdges(w, r.edges(), 0).nodes()).containsExactly(0, 1, 3);
    }

    /*
     * A one-way road: 0 -> 1 -> 2 can be driven, the way back from 2 to 0 cannot.
     */
    @ParameterizedTest
    @EnumSource(AlgorithmKind.class)
    void onewayBlocksTheWayBack(AlgorithmKind kind) {
        TestGraphs.Grid g = new TestGraphs.Grid();
        int a = g.node(0, 0);
        int b = g.node(1, 0);
        int c = g.node(2, 0);
        g.oneway(a, b, 50).oneway(b, c, 50);
        Graph graph = g.build();
        RoutingAlgorithm alg = kind.create(TestGraphs.fastest(graph));
        assertThat(alg.search(a, c).found()).isTrue();
        assertThat(alg.search(c, a).found()).isFalse();
        assertThat(alg.search(a, a).weight()).isZero();
    }

    @ParameterizedTest
    @EnumSource(AlgorithmKind.class)
    void everyAlgorithmMatchesTheReferenceDijkstraOnRandomGraphs(AlgorithmKind kind) {
        for (long seed = 1; seed <= 25; seed++) {
            Graph g = TestGraphs.random(seed, 60 + (int) seed * 7, 3);
            FastestWeighting w = TestGraphs.fastest(g);
            RoutingAlgorithm alg = kind.create(w);
            Random r = new Random(seed * 31);
            for (int q = 0; q < 40; q++) {
                int s = r.nextInt(g.nodeCount());
                int t = r.nextInt(g.nodeCount());
                double expected = ReferenceDijkstra.cost(w, s, t);
                SearchResult res = alg.search(s, t);
                if (Double.isInfinite(expected)) {
                    assertThat(res.found()).as("seed %d %d->%d", seed, s, t).isFalse();
                } else {
                    assertThat(res.weight()).as("seed %d %d->%d", seed, s, t).isCloseTo(expected, within(1e-6));
                    assertThat(EdgePath.ofEdges(w, res.edges(), 0).weight()).isCloseTo(expected, within(1e-6));
                    assertConnected(g, res.edges(), s, t);
                }
            }
        }
    }

    private static void assertConnected(Graph g, int[] edges, int s, int t) {
        int at = s;
        for (int e : edges) {
            assertThat(g.source(e)).isEqualTo(at);
            at = g.target(e);
        }
        assertThat(at).isEqualTo(t);
    }

    @ParameterizedTest
    @EnumSource(AlgorithmKind.class)
    void multipleSourcesAndTargetsWithInitialCostsPickTheCheapestPair(AlgorithmKind kind) {
        for (long seed = 100; seed < 110; seed++) {
            Graph g = TestGraphs.random(seed, 80, 3);
            FastestWeighting w = TestGraphs.fastest(g);
            Random r = new Random(seed);
            int[] src = {r.nextInt(80), r.nextInt(80)};
            double[] srcW = {r.nextInt(100), r.nextInt(100)};
            int[] dst = {r.nextInt(80), r.nextInt(80)};
            double[] dstW = {r.nextInt(100), r.nextInt(100)};
            double expected = Double.POSITIVE_INFINITY;
            for (int i = 0; i < 2; i++) {
                for (int j = 0; j < 2; j++) {
                    expected = Math.min(expected, srcW[i] + ReferenceDijkstra.cost(w, src[i], dst[j]) + dstW[j]);
                }
            }
            SearchResult res = kind.create(w).search(new SearchEnds(src, srcW, dst, dstW));
            if (Double.isInfinite(expected)) {
                assertThat(res.found()).isFalse();
            } else {
                assertThat(res.weight()).as("seed %d", seed).isCloseTo(expected, within(1e-6));
            }
        }
    }
}
