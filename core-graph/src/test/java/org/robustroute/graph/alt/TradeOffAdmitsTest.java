package org.robustroute.graph.alt;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Map;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.FastestWeighting;
import org.robustroute.graph.Graph;
import org.robustroute.graph.TestGraphs;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.routing.AdmissibilityReference;
import org.robustroute.graph.routing.Landmarks;
import org.robustroute.graph.routing.LowerBoundSpeeds;

/**
 * The landmarks admit a time-and-risk trade-off that counts the time at least fully wherever they admit its time
 * weighting (the Pareto front's searches then share one check of the time weighting), and otherwise decide by
 * testing every edge: either way as testing every edge of the trade-off says.
 */
class TradeOffAdmitsTest {
    /** Class 3 of the random grids has a bound of its own, 24 km/h; the rest the general 36 km/h. */
    private static final LowerBoundSpeeds BOUND = LowerBoundSpeeds.of(90, 36, TestGraphs.speeds(),
            Map.of(3, 24.0, 5, 30.0));

    /** The reference: every edge id against its bound, with the check's millisecond of slack. */
    private static boolean everyEdge(Weighting w) {
        return AdmissibilityReference.everyEdge(w, BOUND);
    }

    @Test
    void aTradeOffIsAdmittedExactlyWhereEveryEdgeOfItPassesWithItsTimeCountedFullyOrNot() {
        Graph g = TestGraphs.randomGrid(63, 60, 21, 19, 8);
        Random r = new Random(5);
        double[] risk = new double[g.edgeCount()];
        for (int e = 0; e < risk.length; e++) {
            risk[e] = r.nextInt(4) == 0 ? 0 : r.nextDouble() * 0.01;
        }
        double[][] factors = {{1, 0}, {1, 50}, {2, 0}, {0.5, 0}, {0.5, 2000}, {0, 1e6}};
        int admitted = 0;
        int refused = 0;
        for (double kmh : new double[]{23.999, 24.001}) {
            FastestWeighting time = new FastestWeighting(g, TestGraphs.speeds(), 90, kmh);
            ParetoRoutesTest.TableRisk base = new ParetoRoutesTest.TableRisk(time, risk);
            Landmarks l = new Landmarks(new int[]{0}, new int[2 * g.nodeCount()], BOUND);
            for (double[] f : factors) {
                TradeOffWeighting w = new TradeOffWeighting(base, f[0], f[1]);
                boolean want = everyEdge(w);
                assertThat(l.admits(w)).as("%s km/h, time x %s, risk x %s", kmh, f[0], f[1]).isEqualTo(want);
                admitted += want ? 1 : 0;
                refused += want ? 0 : 1;
            }
            assertThat(l.admits(base)).isEqualTo(kmh < 24);
        }
        assertThat(admitted).isPositive();
        assertThat(refused).isPositive();
    }

    @Test
    void onlyATradeOffCountingTheTimeFullyNamesItsBaseAsNeverMoreExpensive() {
        Graph g = TestGraphs.randomGrid(64, 20, 8, 8, 8);
        ParetoRoutesTest.TableRisk base = new ParetoRoutesTest.TableRisk(
                new FastestWeighting(g, TestGraphs.speeds(), 90, 20), new double[g.edgeCount()]);
        assertThat(new TradeOffWeighting(base, 1, 30).atLeast()).isSameAs(base);
        assertThat(new TradeOffWeighting(base, 3, 0).atLeast()).isSameAs(base);
        assertThat(new TradeOffWeighting(base, 0.999, 30).atLeast()).isNull();
        assertThat(new TradeOffWeighting(base, 0, 1).atLeast()).isNull();
    }
}
