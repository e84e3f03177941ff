package org.robustroute.graph.routing;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.robustroute.graph.FastestWeighting;
import org.robustroute.graph.Graph;
import org.robustroute.graph.ShortestWeighting;
import org.robustroute.graph.TestGraphs;
import org.robustroute.graph.Weighting;

/** Landmark (ALT) search against the reference Dijkstra, and the admissibility check that guards it. */
class LandmarksTest {
    /** The fastest weighting of the fixtures drives exactly at these speeds: the tightest bound that holds. */
    private static final LowerBoundSpeeds AT_THE_WEIGHTING = LowerBoundSpeeds.of(90, 30, TestGraphs.speeds());

    @ParameterizedTest
    @ValueSource(strings = {"alt", "bialt"})
    void altMatchesTheReferenceDijkstraOnRandomGraphsAndSettlesFewerNodes(String name) {
        long altSettled = 0;
        long dijkstraSettled = 0;
        for (long seed = 1; seed <= 20; seed++) {
            Graph g = TestGraphs.random(seed, 150 + (int) seed * 10, 3);
            g.attachLandmarks(Landmarks.compute(g, AT_THE_WEIGHTING, 6, null));
            FastestWeighting w = TestGraphs.fastest(g);
            RoutingAlgorithm alt = AlgorithmKind.parse(name).create(w);
            assertThat(alt instanceof LandmarkAStar a ? a.usesLandmarks()
                    : ((BidirectionalLandmarkAStar) alt).usesLandmarks()).isTrue();
            Dijkstra dijkstra = new Dijkstra(w);
            Random r = new Random(seed * 17);
            for (int q = 0; q < 40; q++) {
                int s = r.nextInt(g.nodeCount());
                int t = r.nextInt(g.nodeCount());
                double expected = ReferenceDijkstra.cost(w, s, t);
                SearchResult res = alt.search(s, t);
                if (Double.isInfinite(expected)) {
                    assertThat(res.found()).as("seed %d %d->%d", seed, s, t).isFalse();
                    continue;
                }
                assertThat(res.weight()).as("seed %d %d->%d", seed, s, t).isCloseTo(expected, within(1e-9));
                assertThat(EdgePath.ofEdges(w, res.edges(), 0).weight()).isCloseTo(expected, within(1e-9));
                altSettled += res.visited();
                dijkstraSettled += dijkstra.search(s, t).visited();
            }
        }
        assertThat(altSettled).isLessThan(dijkstraSettled / 2);
    }

    @ParameterizedTest
    @ValueSource(strings = {"alt", "bialt"})
    void activeLandmarkSubsetsOfEverySizeMatchTheReferenceDijkstra(String name) {
        long[] settled = new long[9];
        for (long seed = 21; seed <= 32; seed++) {
            Graph g = TestGraphs.random(seed, 150 + (int) seed * 5, 3);
            g.attachLandmarks(Landmarks.compute(g, AT_THE_WEIGHTING, 8, null));
            FastestWeighting w = TestGraphs.fastest(g);
            Random r = new Random(seed * 31);
            for (int q = 0; q < 30; q++) {
                int s = r.nextInt(g.nodeCount());
                int t = r.nextInt(g.nodeCount());
                double expected = ReferenceDijkstra.cost(w, s, t);
                // 1 .. 8 of the 8 landmarks, and more than the graph has
                for (int active = 1; active <= 9; active++) {
                    SearchResult res = AlgorithmKind.parse(name).create(w, active).search(s, t);
                    String at = String.format("seed %d %d->%d, %d active", seed, s, t, active);
                    assertThat(res.found()).as(at).isEqualTo(!Double.isInfinite(expected));
                    if (res.found()) {
                        assertThat(res.weight()).as(at).isCloseTo(expected, within(1e-9));
                        assertThat(EdgePath.ofEdges(w, res.edges(), 0).weight()).as(at)
                                .isCloseTo(expected, within(1e-9));
                        settled[active - 1] += res.visited();
                    }
                }
            }
        }
        // the subsets are real: one landmark guides less than all eight, and asking for more than there are is all
        assertThat(settled[0]).isGreaterThan(settled[7]);
        assertThat(settled[8]).isEqualTo(settled[7]);
    }

    @Test
    void activeLandmarksBoundNoHigherThanAllOfThemAndTheBestSingleOneAtTheQueryEnds() {
        Graph g = TestGraphs.random(8, 250, 3);
        Landmarks l = Landmarks.compute(g, AT_THE_WEIGHTING, 8, null);
        FastestWeighting w = TestGraphs.fastest(g);
        Random r = new Random(9);
        int tighterThanOne = 0;
        for (int q = 0; q < 200; q++) {
            int s = r.nextInt(g.nodeCount());
            int t = r.nextInt(g.nodeCount());
            double cost = ReferenceDijkstra.cost(w, s, t);
            long all = l.activeBounds(new int[]{s}, new int[]{t}, 8).toTargets(s);
            long three = l.activeBounds(new int[]{s}, new int[]{t}, 3).toTargets(s);
            long one = l.activeBounds(new int[]{s}, new int[]{t}, 1).toTargets(s);
            String at = s + "->" + t;
            assertThat(three).as(at).isLessThanOrEqualTo(all);
            assertThat(one).as(at).isLessThanOrEqualTo(three);
            if (all != LandmarkBounds.UNREACHABLE_MS) {
                assertThat(all * 0.001).as(at).isLessThanOrEqualTo(cost);
                // the active ones are chosen at the query's ends: there the best of them is the best of all
                assertThat(one).as(at).isEqualTo(all);
            } else {
                assertThat(cost).as(at).isInfinite();
            }
            // and the subset still bounds every other node of the query
            for (int v = 0; v < g.nodeCount(); v += 17) {
                long h = l.activeBounds(new int[]{s}, new int[]{t}, 3).toTargets(v);
                double toT = ReferenceDijkstra.cost(w, v, t);
                if (h == LandmarkBounds.UNREACHABLE_MS) {
                    assertThat(toT).as("%d->%d", v, t).isInfinite();
                } else {
                    assertThat(h * 0.001).as("%d->%d", v, t).isLessThanOrEqualTo(toT);
                    tighterThanOne += h > l.activeBounds(new int[]{s}, new int[]{t}, 1).toTargets(v) ? 1 : 0;
                }
            }
        }
        assertThat(tighterThanOne).as("nodes where three landmarks bound more than one").isPositive();
    }

    @Test
    void heuristicNeverExceedsTheTrueCostAndIsInfiniteOnlyWhereNoPathExists() {
        Graph g = TestGraphs.random(7, 200, 2);
        Landmarks l = Landmarks.compute(g, AT_THE_WEIGHTING, 8, null);
        FastestWeighting w = TestGraphs.fastest(g);
        Random r = new Random(3);
        int infinite = 0;
        for (int q = 0; q < 300; q++) {
            int s = r.nextInt(g.nodeCount());
            int t = r.nextInt(g.nodeCount());
            double cost = ReferenceDijkstra.cost(w, s, t);
            double h = l.toTargets(new int[]{t}).estimate(s);
            double hs = l.fromSources(new int[]{s}).estimate(t);
            assertThat(h).as("%d->%d", s, t).isLessThanOrEqualTo(cost);
            assertThat(hs).as("%d->%d", s, t).isLessThanOrEqualTo(cost);
            if (Double.isInfinite(h)) {
                infinite++;
            }
        }
        // a sparse one-way graph: some pairs are unreachable, and the landmarks prove it for some of them
        assertThat(infinite).isPositive();
    }

    @Test
    void aWeightingFasterThanTheBoundIsRefusedAndTheSearchStaysExact() {
        Graph g = TestGraphs.random(11, 200, 3);
        g.attachLandmarks(Landmarks.compute(g, AT_THE_WEIGHTING, 6, null));
        Weighting faster = new FastestWeighting(g, TestGraphs.speeds(), 130, 30);
        assertThat(g.landmarks().admits(faster)).isFalse();
        LandmarkAStar alt = new LandmarkAStar(faster);
        assertThat(alt.usesLandmarks()).isFalse();
        assertThat(new BidirectionalLandmarkAStar(faster).usesLandmarks()).isFalse();
        Random r = new Random(5);
        for (int q = 0; q < 50; q++) {
            int s = r.nextInt(g.nodeCount());
            int t = r.nextInt(g.nodeCount());
            double expected = ReferenceDijkstra.cost(faster, s, t);
            SearchResult res = alt.search(s, t);
            assertThat(res.found()).isEqualTo(!Double.isInfinite(expected));
            if (res.found()) {
                assertThat(res.weight()).isCloseTo(expected, within(1e-9));
            }
        }
    }

    @Test
    void slowerWeightingsAreAdmittedShortestToo() {
        Graph g = TestGraphs.random(12, 120, 3);
        Landmarks l = Landmarks.compute(g, AT_THE_WEIGHTING, 4, null);
        assertThat(l.admits(new FastestWeighting(g, TestGraphs.speeds(), 60, 20))).isTrue();
        // metres are never fewer than the seconds at 30 km/h or more
        assertThat(l.admits(new ShortestWeighting(TestGraphs.fastest(g)))).isTrue();
        assertThat(l.count()).isEqualTo(4);
    }

    @Test
    void landmarksForAnotherGraphAreRefused() {
        Graph g = TestGraphs.random(13, 100, 3);
        Landmarks l = Landmarks.compute(TestGraphs.random(14, 90, 3), AT_THE_WEIGHTING, 4, null);
        org.assertj.core.api.Assertions.assertThatThrownBy(() -> g.attachLandmarks(l))
                .isInstanceOf(IllegalArgumentException.class).hasMessage("landmarks cover 90 nodes, the graph has 100");
    }
}
