package org.robustroute.graph.routing;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.EnumSet;
import java.util.List;
import java.util.Map;
import java.util.Random;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.EdgeKind;
import org.robustroute.graph.FastestWeighting;
import org.robustroute.graph.Graph;
import org.robustroute.graph.ShortestWeighting;
import org.robustroute.graph.TestGraphs;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.rules.AccessConfig;
import org.robustroute.graph.rules.AccessValue;
import org.robustroute.graph.rules.RuleVerdicts;
import org.robustroute.graph.rules.RulesWeighting;

/**
 * The admissibility check on a graph with an implicit terrain grid tests one grid edge per kind (row, direction,
 * land class, water) for a weighting whose grid costs depend on nothing else: it must say what testing every
 * edge says, for weightings just above and below the bound of each land class.
 */
class LandmarksGridAdmitsTest {
    /**
     * Land classes 1..5 of the random grids: two of them with bounds of their own, km/h; class 2 (the links) and
     * water keep the general 36 km/h, so that only grid edges decide below it.
     */
    private static final LowerBoundSpeeds BOUND = LowerBoundSpeeds.of(90, 36, TestGraphs.speeds(),
            Map.of(3, 24.0, 5, 30.0));

    /** The check as it was: every edge id, in order. */
    private static boolean everyEdge(Weighting w) {
        return AdmissibilityReference.everyEdge(w, BOUND);
    }

    private static Landmarks landmarks(Graph g) {
        return new Landmarks(new int[]{0}, new int[2 * g.nodeCount()], BOUND);
    }

    @Test
    void oneGridEdgePerKindDecidesAsEveryEdgeDoes() {
        int refused = 0;
        int admitted = 0;
        for (int neighbours : new int[]{8, 16}) {
            for (long seed = 1; seed <= 3; seed++) {
                Graph g = TestGraphs.randomGrid(seed + 50, 60, 20 + (int) seed, 18, neighbours);
                double[] edge = edgeOfOneLength(g);
                // around the bounds of the grid's classes, and a hair above the speed at which the grid edges of
                // one length (one row and direction) become too cheap: then only they fail
                for (double kmh : new double[]{18, 24, 29.9999, 30, 30.0001, 36, 36.00001, edge[0], edge[1]}) {
                    Weighting fastest = new FastestWeighting(g, TestGraphs.speeds(), 90, kmh);
                    for (Weighting w : List.of(fastest, new ShortestWeighting(fastest))) {
                        boolean want = everyEdge(w);
                        assertThat(w.gridCostByClass()).isTrue();
                        assertThat(landmarks(g).admits(w)).as("%s at %s km/h, seed %d", w.name(), kmh, seed)
                                .isEqualTo(want);
                        refused += want ? 0 : 1;
                        admitted += want ? 1 : 0;
                    }
                }
                assertThat(everyEdge(new FastestWeighting(g, TestGraphs.speeds(), 90, edge[0]))).isTrue();
                assertThat(everyEdge(new FastestWeighting(g, TestGraphs.speeds(), 90, edge[1]))).isFalse();
            }
        }
        assertThat(refused).isPositive();
        assertThat(admitted).isPositive();
    }

    /**
     * @return off-road speeds, km/h, at which every grid edge of class 3 (dry) passes, and at which only those of
     * the length that fails first do: a hair below and halfway between the two lowest speeds at which a length
     * fails (the check fails once len / v in ms drops below the whole ms of the bound)
     */
    private static double[] edgeOfOneLength(Graph g) {
        java.util.TreeSet<Double> critical = new java.util.TreeSet<>();
        for (int e = g.explicitEdgeCount(); e < g.edgeCount(); e++) {
            if (g.isEdge(e) && g.landClass(e) == 3 && !g.hasFlag(e, org.robustroute.graph.EdgeFlags.WATER)) {
                critical.add(g.length(e) * 3600 / (BOUND.boundMs(g, e) + 1));
            }
        }
        double first = critical.first();
        double second = critical.higher(first);
        return new double[]{first * (1 - 1e-12), (first + second) / 2};
    }

    /** A weighting that says nothing about its grid costs has every grid edge tested: one too cheap is found. */
    @Test
    void aSingleTooCheapGridEdgeIsFoundWhereTheWeightingMayDependOnTheEdge() {
        Graph g = TestGraphs.randomGrid(61, 60, 21, 19, 8);
        FastestWeighting fastest = new FastestWeighting(g, TestGraphs.speeds(), 90, 24);
        Random r = new Random(3);
        for (int trial = 0; trial < 20; trial++) {
            int cheap;
            do {
                cheap = g.explicitEdgeCount() + r.nextInt(g.edgeCount() - g.explicitEdgeCount());
            } while (!g.isEdge(cheap) || g.edgeKind(cheap) != EdgeKind.TERRAIN);
            int at = cheap;
            Weighting oneCheap = new Weighting() {
                @Override
                public Graph graph() {
                    return g;
                }

                @Override
                public double weight(int edge) {
                    return edge == at ? fastest.weight(edge) / 2 : fastest.weight(edge);
                }

                @Override
                public double minWeightPerMetre() {
                    return 0;
                }

                @Override
                public String name() {
                    return "one cheap edge";
                }
            };
            assertThat(landmarks(g).admits(oneCheap)).as("edge %d", at).isFalse();
        }
        assertThat(landmarks(g).admits(fastest)).isTrue();
    }

    /** Road rules only close edges: over a weighting that passes they pass, over one that does not they do not. */
    @Test
    void roadRulesPassWhereTheWeightingTheyWrapPasses() {
        Graph g = TestGraphs.randomGrid(62, 60, 21, 19, 16);
        RuleVerdicts verdicts = new RuleVerdicts(g, AccessConfig.load().profile("truck", 15, 5, 2.9, 2.5, 8,
                Double.NaN, List.of("hgv", "goods"), EnumSet.noneOf(AccessValue.class), Set.of()));
        Landmarks l = landmarks(g);
        for (double kmh : new double[]{23.999, 24.001}) {
            RulesWeighting w = new RulesWeighting(new FastestWeighting(g, TestGraphs.speeds(), 90, kmh), verdicts);
            assertThat(l.admits(w.withAllDestinationsOpen())).as("%s km/h", kmh).isEqualTo(everyEdge(w))
                    .isEqualTo(kmh < 24);
        }
    }
}
