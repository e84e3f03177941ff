package org.robustroute.graph.alt;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.FastestWeighting;
import org.robustroute.graph.Graph;
import org.robustroute.graph.RiskWeighting;
import org.robustroute.graph.TestGraphs;
import org.robustroute.graph.routing.Snap;

/** The supported time vs robustness front, on a fixture and against brute force on small random graphs. */
class ParetoRoutesTest {

    /** Time from the fastest weighting, risk -ln P from a per-edge table. */
    static final class TableRisk implements RiskWeighting {
        final FastestWeighting time;
        final double[] risk;

        TableRisk(FastestWeighting time, double[] risk) {
            this.time = time;
            this.risk = risk;
        }

        @Override
        public double risk(int edge) {
            return risk[edge];
        }

        @Override
        public Graph graph() {
            return time.graph();
        }

        @Override
        public double weight(int edge) {
            return time.weight(edge);
        }

        @Override
        public double minWeightPerMetre() {
            return time.minWeightPerMetre();
        }

        @Override
        public String name() {
            return "table-risk";
        }
    }

    /*
     *                d (10,-3)                  D: 30 km/h, P = 0.78 per edge: slower AND riskier than B
     *               /          \
     *              a (10,0)                     A: 50 km/h across a ford, P = 0.61 per edge (fastest, risky)
     *             /             \
     *   s (0,3) =+               += t (20,3)
     *             \             /
     *              m (10,6)                     B: 40 km/h, P = 0.86 per edge (a trade-off below the A-C line)
     *               \          /
     *                c (10,9)                   C: 40 km/h, P = 1 (slowest of the three, the most robust)
     */
    @Test
    void frontHasTheFastestTheMostRobustAndTheTradeOffButNoDominatedRoute() {
        TestGraphs.Grid grid = new TestGraphs.Grid();
        int s = grid.node(0, 3);
        int t = grid.node(20, 3);
        int a = grid.node(10, 0);
        int m = grid.node(10, 6);
        int c = grid.node(10, 9);
        int d = grid.node(10, -3);
        int[] via = {a, m, c, d};
        double[] speed = {50, 40, 40, 30};
        double[] riskPerEdge = {0.5, 0.15, 0, 0.25};
        for (int i = 0; i < via.length; i++) {
            grid.road(s, via[i], speed[i]).road(via[i], t, speed[i]);
        }
        Graph g = grid.build();
        double[] risk = new double[g.edgeCount()];
        for (int e = 0; e < g.edgeCount(); e++) {
            for (int i = 0; i < via.length; i++) {
                if (g.source(e) == via[i] || g.target(e) == via[i]) {
                    risk[e] = riskPerEdge[i];
                }
            }
        }
        TableRisk w = new TableRisk(TestGraphs.fastest(g), risk);
        List<ParetoRoute> front = new ParetoRoutes(w).front(Snap.atSource(g, g.findEdge(s, a)),
                Snap.atSource(g, g.findEdge(t, a)));
        assertThat(front).hasSize(3);
        assertThat(front.get(0).kind()).isEqualTo(ParetoRoute.Kind.FASTEST);
        assertThat(front.get(0).path().nodes()).containsExactly(s, a, t);
        assertThat(front.get(0).risk()).isCloseTo(1.0, org.assertj.core.api.Assertions.within(1e-12));
        assertThat(front.get(1).kind()).isEqualTo(ParetoRoute.Kind.TRADE_OFF);
        assertThat(front.get(1).path().nodes()).containsExactly(s, m, t);
        assertThat(front.get(1).lambda()).isPositive().isFinite();
        assertThat(front.get(2).kind()).isEqualTo(ParetoRoute.Kind.MOST_ROBUST);
        assertThat(front.get(2).path().nodes()).containsExactly(s, c, t);
        assertThat(front.get(2).probability()).isEqualTo(1.0);
        assertThat(front.get(2).timeS()).isGreaterThan(front.get(0).timeS());
        for (ParetoRoute x : front) {
            for (ParetoRoute y : front) {
                assertThat(x.dominates(y)).isFalse();
            }
        }
    }

    @Test
    void safeFastestRouteIsTheWholeFront() {
        Graph g = TestGraphs.random(3, 40, 3);
        TableRisk w = new TableRisk(TestGraphs.fastest(g), new double[g.edgeCount()]);
        List<ParetoRoute> front = new ParetoRoutes(w).front(Snap.atSource(g, 0), Snap.atSource(g, g.edgeCount() - 1));
        if (!front.isEmpty()) {
            assertThat(front).hasSize(1);
            assertThat(front.get(0).kind()).isEqualTo(ParetoRoute.Kind.FASTEST);
        }
    }

    @Test
    void tooFewRoutesAreRefused() {
        Graph g = TestGraphs.random(3, 10, 2);
        TableRisk w = new TableRisk(TestGraphs.fastest(g), new double[g.edgeCount()]);
        assertThatThrownBy(() -> new ParetoRoutes(w, 1)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("at least 2");
    }

    /** Every extreme point of the lower-left hull of all simple paths is found; nothing returned is dominated. */
    @Test
    void dichotomicSearchFindsExactlyTheSupportedPointsOfBruteForce() {
        int checkedFronts = 0;
        int withTradeOffs = 0;
        for (long seed = 1; seed <= 60; seed++) {
            Graph g = TestGraphs.random(seed, 10, 2);
            Random r = new Random(seed);
            double[] risk = new double[g.edgeCount()];
            for (int e = 0; e < risk.length; e++) {
                risk[e] = r.nextInt(3) == 0 ? 0 : r.nextDouble();
            }
            TableRisk w = new TableRisk(TestGraphs.fastest(g), risk);
            ParetoRoutes pareto = new ParetoRoutes(w, 50);
            for (int q = 0; q < 5; q++) {
                int s = r.nextInt(g.nodeCount());
                int t = r.nextInt(g.nodeCount());
                if (s == t || g.edgesFrom(s) == g.edgesFromEnd(s) || g.edgesFrom(t) == g.edgesFromEnd(t)) {
                    continue;
                }
                List<double[]> all = new ArrayList<>();
                paths(g, w, s, t, new boolean[g.nodeCount()], 0, 0, all);
                List<ParetoRoute> front = pareto.front(Snap.atSource(g, g.edgesFrom(s)),
                        Snap.atSource(g, g.edgesFrom(t)));
                if (all.isEmpty()) {
                    assertThat(front).isEmpty();
                    continue;
                }
                String ctx = "seed " + seed + " q " + q;
                for (ParetoRoute p : front) {
                    for (double[] x : all) {
                        boolean dominates = x[0] <= p.timeS() - 1e-9 && x[1] <= p.risk() + 1e-12
                                || x[0] <= p.timeS() + 1e-9 && x[1] < p.risk() - 1e-9;
                        assertThat(dominates).as(ctx + " returned route dominated by a path").isFalse();
                    }
                }
                for (double[] v : hullVertices(all)) {
                    assertThat(front).as(ctx + " hull vertex t=%.3f r=%.4f", v[0], v[1]).anySatisfy(p -> {
                        assertThat(Math.abs(p.timeS() - v[0])).isLessThan(1e-6);
                        assertThat(Math.abs(p.risk() - v[1])).isLessThan(1e-9);
                    });
                }
                checkedFronts++;
                withTradeOffs += front.size() >= 3 ? 1 : 0;
            }
        }
        assertThat(checkedFronts).isGreaterThan(50);
        assertThat(withTradeOffs).as("fronts with a trade-off between the two ends").isGreaterThan(10);
    }

    private static void paths(Graph g, RiskWeighting w, int u, int t, boolean[] onPath, double time, double risk,
                              List<double[]> out) {
        if (u == t) {
            out.add(new double[]{time, risk});
            return;
        }
        onPath[u] = true;
        for (int e = g.edgesFrom(u); e < g.edgesFromEnd(u); e++) {
            int v = g.target(e);
            if (!onPath[v]) {
                paths(g, w, v, t, onPath, time + w.weight(e), risk + w.risk(e), out);
            }
        }
        onPath[u] = false;
    }

    /** Strict vertices of the lower-left convex hull, from the fastest (least risk among ties) to the safest. */
    private static List<double[]> hullVertices(List<double[]> pts) {
        List<double[]> sorted = new ArrayList<>(pts);
        sorted.sort((x, y) -> x[0] != y[0] ? Double.compare(x[0], y[0]) : Double.compare(x[1], y[1]));
        List<double[]> hull = new ArrayList<>();
        for (double[] p : sorted) {
            if (!hull.isEmpty() && p[1] >= hull.get(hull.size() - 1)[1] - 1e-12) {
                continue;  // not better in risk than a faster point: dominated or equal
            }
            while (hull.size() >= 2) {
                double[] a = hull.get(hull.size() - 2);
                double[] b = hull.get(hull.size() - 1);
                double cross = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
                if (cross <= 1e-9) {
                    hull.remove(hull.size() - 1);   // b is on or above the segment a-p
                } else {
                    break;
                }
            }
            hull.add(p);
        }
        return hull;
    }
}
