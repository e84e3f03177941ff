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
        // four parallel routes of different times, none with any risk: the fastest alone is the front
        Fan fan = new Fan(new double[]{130, 100, 160, 115}, new double[]{0, 0, 0, 0});
        List<ParetoRoute> front = new ParetoRoutes(fan.weighting).front(fan.from(), fan.to());
        assertThat(front).hasSize(1);
        assertThat(front.get(0).kind()).isEqualTo(ParetoRoute.Kind.FASTEST);
        assertThat(front.get(0).path().nodes()).containsExactly(fan.s, fan.via[1], fan.t);
        assertThat(front.get(0).timeS()).isCloseTo(100, org.assertj.core.api.Assertions.within(1e-9));
    }

    /**
     * Parallel routes s - v_i - t, each with a total time (seconds) and risk (-ln P) split evenly over its two edges:
     * a front whose points are placed exactly.
     */
    static final class Fan {
        final Graph g;
        final int s;
        final int t;
        final int[] via;
        final RiskWeighting weighting;

        Fan(double[] timesS, double[] risks) {
            TestGraphs.Grid grid = new TestGraphs.Grid();
            s = grid.node(0, 0);
            t = grid.node(2, 0);
            via = new int[timesS.length];
            for (int i = 0; i < via.length; i++) {
                via[i] = grid.node(1, i + 1);
                grid.road(s, via[i], 50).road(via[i], t, 50);
            }
            g = grid.build();
            double[] time = new double[g.edgeCount()];
            double[] risk = new double[g.edgeCount()];
            for (int e = 0; e < g.edgeCount(); e++) {
                for (int i = 0; i < via.length; i++) {
                    if (g.source(e) == via[i] || g.target(e) == via[i]) {
                        time[e] = timesS[i] / 2;
                        risk[e] = risks[i] / 2;
                    }
                }
            }
            weighting = new RiskWeighting() {
                @Override
                public double risk(int edge) {
                    return risk[edge];
                }

                @Override
                public double weight(int edge) {
                    return time[edge];
                }

                @Override
                public Graph graph() {
                    return g;
                }

                @Override
                public double minWeightPerMetre() {
                    return 0;
                }

                @Override
                public String name() {
                    return "fan";
                }
            };
        }

        Snap from() {
            return Snap.atSource(g, g.findEdge(s, via[0]));
        }

        Snap to() {
            return Snap.atSource(g, g.findEdge(t, via[0]));
        }
    }

    /*
     * time (s), risk, P:   F 100, 1.00, 0.368 (fastest)    X1 102, 0.50, 0.607    X2 103, 0.49, 0.613
     *                      M 190, 0, 1 (most robust)       slopes -0.25, -0.01, -0.0056: all four are supported.
     * X1 is 2 s from F but 0.24 more likely to succeed: offered. X2 is 1 s and 0.006 from X1: not offered.
     */
    @Test
    void routesCloserThanBothGapsAreNotOfferedTogether() {
        Fan fan = new Fan(new double[]{100, 102, 103, 190}, new double[]{1.0, 0.5, 0.49, 0});
        List<ParetoRoute> all = new ParetoRoutes(fan.weighting).front(fan.from(), fan.to());
        assertThat(all).extracting(ParetoRoute::timeS).containsExactly(100.0, 102.0, 103.0, 190.0);

        ParetoGaps gaps = new ParetoGaps(5, 0.01);
        List<ParetoRoute> front = new ParetoRoutes(fan.weighting, gaps).front(fan.from(), fan.to());
        assertThat(front).extracting(ParetoRoute::timeS).containsExactly(100.0, 102.0, 190.0);
        assertThat(front).extracting(ParetoRoute::kind).containsExactly(ParetoRoute.Kind.FASTEST,
                ParetoRoute.Kind.TRADE_OFF, ParetoRoute.Kind.MOST_ROBUST);
        for (int i = 0; i < front.size(); i++) {
            for (int j = i + 1; j < front.size(); j++) {
                ParetoRoute a = front.get(i);
                ParetoRoute b = front.get(j);
                assertThat(Math.abs(a.timeS() - b.timeS()) >= 5
                        || Math.abs(a.probability() - b.probability()) > 0.01).as("%s vs %s", i, j).isTrue();
            }
        }
    }

    /* F 100 s, P 0.368; X 150 s, P 0.995; M 152 s, P 1: X and M are too close, and the most robust is kept. */
    @Test
    void mostRobustRouteReplacesATradeOffTooCloseToIt() {
        Fan fan = new Fan(new double[]{100, 150, 152}, new double[]{1.0, 0.005, 0});
        assertThat(new ParetoRoutes(fan.weighting).front(fan.from(), fan.to())).hasSize(3);
        List<ParetoRoute> front = new ParetoRoutes(fan.weighting, new ParetoGaps(5, 0.01)).front(fan.from(),
                fan.to());
        assertThat(front).extracting(ParetoRoute::timeS).containsExactly(100.0, 152.0);
        assertThat(front.get(1).kind()).isEqualTo(ParetoRoute.Kind.MOST_ROBUST);
        assertThat(front.get(1).path().nodes()).containsExactly(fan.s, fan.via[2], fan.t);
        assertThat(front.get(1).probability()).isEqualTo(1.0);
    }

    /* The most robust route 3 s slower and 0.005 likelier than the fastest is no choice: the fastest alone. */
    @Test
    void mostRobustRouteTooCloseToTheFastestLeavesTheFastestAlone() {
        Fan fan = new Fan(new double[]{100, 103}, new double[]{0.005, 0});
        List<ParetoRoute> front = new ParetoRoutes(fan.weighting, new ParetoGaps(5, 0.01)).front(fan.from(),
                fan.to());
        assertThat(front).hasSize(1);
        assertThat(front.get(0).kind()).isEqualTo(ParetoRoute.Kind.FASTEST);
        assertThat(front.get(0).timeS()).isEqualTo(100.0);
    }

    @Test
    void gapsComeFromTheConfigAndAreRangeChecked() {
        ParetoGaps packaged = ParetoGaps.load(org.robustroute.graph.ConfigSource.defaults());
        assertThat(packaged).isEqualTo(new ParetoGaps(5, 0.01));
        assertThatThrownBy(() -> new ParetoGaps(-1, 0.01)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("time gap");
        assertThatThrownBy(() -> new ParetoGaps(5, 1.5)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("probability gap");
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
                if (s == t || TestGraphs.outEdges(g, s).length == 0 || TestGraphs.outEdges(g, t).length == 0) {
                    continue;
                }
                List<double[]> all = new ArrayList<>();
                paths(g, w, s, t, new boolean[g.nodeCount()], 0, 0, all);
                List<ParetoRoute> front = pareto.front(Snap.atSource(g, TestGraphs.outEdges(g, s)[0]),
                        Snap.atSource(g, TestGraphs.outEdges(g, t)[0]));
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
        for (int e : TestGraphs.outEdges(g, u)) {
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
