package org.robustroute.robustness.index;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import java.util.Map;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.EdgeAttributes;
import org.robustroute.graph.EdgeKind;
import org.robustroute.graph.GeoMath;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphBuilder;
import org.robustroute.graph.NodeKind;
import org.robustroute.graph.RoadClass;
import org.robustroute.graph.RoadSpeeds;
import org.robustroute.graph.Surface;
import org.robustroute.graph.routing.Dijkstra;
import org.robustroute.graph.routing.EdgePath;
import org.robustroute.graph.routing.Router;
import org.robustroute.robustness.Conditions;
import org.robustroute.robustness.ConditionsWeighting;
import org.robustroute.robustness.TestConfig;
import org.robustroute.robustness.exposure.PointThreat;
import org.robustroute.robustness.exposure.ThreatKind;
import org.robustroute.robustness.exposure.Threats;

class RouteRobustnessTest {
    private static final double LAT0 = 50.0;
    private static final double LON0 = 11.6;
    private static final RoadSpeeds SPEEDS = new RoadSpeeds(Map.of(RoadClass.TERTIARY, 50.0), Map.of());

    /** A random mix of roads and terrain with grades near the limits, so that the factors are not all 1. */
    private static Graph randomGraph(long seed) {
        Random rnd = new Random(seed);
        GraphBuilder b = new GraphBuilder();
        int n = 80;
        for (int i = 0; i < n; i++) {
            b.addNode(LAT0 + rnd.nextDouble() * 3000 / GeoMath.metresPerDegreeLat(),
                    LON0 + rnd.nextDouble() * 3000 / GeoMath.metresPerDegreeLon(LAT0), 400, NodeKind.ROAD);
        }
        EdgeAttributes a = new EdgeAttributes();
        for (int i = 0; i < 500; i++) {
            int u = rnd.nextInt(n);
            int v = rnd.nextInt(n);
            a.reset();
            boolean road = rnd.nextBoolean();
            a.kind = road ? EdgeKind.ROAD : EdgeKind.TERRAIN;
            a.roadClass = road ? RoadClass.TERTIARY : RoadClass.NONE;
            a.surface = road ? Surface.ASPHALT : Surface.OFFROAD;
            a.landClass = road ? 0 : 2 + rnd.nextInt(3);
            // grades up to 0.7 (35 deg): some near the 33 deg limit of dry off-road, where P_slope < 1
            a.grade = (float) (rnd.nextDouble() * 0.7 * (rnd.nextBoolean() ? 1 : -1));
            a.crossSlope = (float) (rnd.nextDouble() * 0.3);
            b.addEdge(u, v, a, null);
        }
        return b.build();
    }

    @Test
    void pathRiskIsALowerBoundOfMinusLogOfTheSuccessProbability() {
        // the search cost sum (l_e / L_c)(-ln P_e) leaves out the per-unit term that the exact figure adds
        Threats t = new Threats(List.of(new PointThreat("op", ThreatKind.EYE_LINEAR, LAT0 + 0.01, LON0 + 0.02,
                3000, 0.3, 2)), List.of(), "test");
        int uncertain = 0;
        for (long seed = 1; seed <= 20; seed++) {
            Graph g = randomGraph(seed);
            Conditions c = Conditions.load(TestConfig.source(), null, "dry-summer", null).withThreats(t);
            ConditionsWeighting w = new ConditionsWeighting(g, SPEEDS, c);
            Router router = new Router(w, new Dijkstra(w));
            Random rnd = new Random(seed);
            for (int k = 0; k < 10; k++) {
                EdgePath p = router.route(rnd.nextInt(g.nodeCount()), rnd.nextInt(g.nodeCount()));
                if (p == null || p.isEmpty()) {
                    continue;
                }
                double risk = 0;
                for (int e : p.edges()) {
                    risk += w.risk(e);
                }
                RobustnessIndex idx = RouteRobustness.evaluate(p, w);
                double success = idx.successProbability();
                if (success < 0.999) {
                    uncertain++;
                }
                assertThat(risk).as("seed %d", seed).isLessThanOrEqualTo(-Math.log(success) + 1e-9);
                // the success probability is the product of the three factors; each weakest edge is on the route
                assertThat(success).isCloseTo(idx.factor("slope").value() * idx.factor("bearing").value()
                        * idx.factor("exposure").value(), within(1e-15));
                for (Factor f : idx.factors()) {
                    assertThat(p.edges()).contains(f.edge());
                    double min = 1;
                    for (int e : p.edges()) {
                        min = Math.min(min, w.factorProbability(f.name(), e));
                    }
                    // a factor is never better than its weakest edge alone
                    assertThat(f.value()).isLessThanOrEqualTo(min + 1e-12);
                }
            }
        }
        // the check means something only if some routes are not certain
        assertThat(uncertain).isGreaterThan(10);
    }

    /** A straight chain of edges east of (LAT0, LON0): lengths in m, grades, kinds (true = terrain class 2). */
    static Graph chain(double[] lengths, float[] grades, boolean[] terrain) {
        GraphBuilder b = new GraphBuilder();
        double x = 0;
        int prev = b.addNode(LAT0, LON0, 400, NodeKind.ROAD);
        EdgeAttributes a = new EdgeAttributes();
        for (int i = 0; i < lengths.length; i++) {
            x += lengths[i];
            int next = b.addNode(LAT0, LON0 + x / GeoMath.metresPerDegreeLon(LAT0), 400, NodeKind.ROAD);
            a.reset();
            a.kind = terrain[i] ? EdgeKind.TERRAIN : EdgeKind.ROAD;
            a.roadClass = terrain[i] ? RoadClass.NONE : RoadClass.TERTIARY;
            a.surface = terrain[i] ? Surface.OFFROAD : Surface.ASPHALT;
            a.landClass = terrain[i] ? 2 : 0;
            a.grade = grades[i];
            a.crossSlope = 0;
            a.lengthM = lengths[i];
            b.addEdge(prev, next, a, null);
            prev = next;
        }
        return b.build();
    }

    /** The same chain with every edge split into two halves of the same ground. */
    static Graph split(double[] lengths, float[] grades, boolean[] terrain) {
        int n = lengths.length;
        double[] l = new double[2 * n];
        float[] g = new float[2 * n];
        boolean[] t = new boolean[2 * n];
        for (int i = 0; i < n; i++) {
            l[2 * i] = lengths[i] / 2;
            l[2 * i + 1] = lengths[i] / 2;
            g[2 * i] = grades[i];
            g[2 * i + 1] = grades[i];
            t[2 * i] = terrain[i];
            t[2 * i + 1] = terrain[i];
        }
        return chain(l, g, t);
    }

    private static RobustnessIndex scoreWholeChain(Graph g, String weather) {
        ConditionsWeighting w = new ConditionsWeighting(g, SPEEDS,
                Conditions.load(TestConfig.source(), null, weather, null));
        int[] edges = new int[g.edgeCount()];
        for (int e = 0; e < edges.length; e++) {
            edges[e] = e;
        }
        return RouteRobustness.evaluate(EdgePath.ofEdges(w, edges, 0), w);
    }

    @Test
    void splittingEveryEdgeGivesIdenticalFactors() {
        // terrain with grades near the 33.0 deg dry off-road limit (P_slope < 1), then road, then terrain again
        double[] len = {40, 120, 60, 300, 80, 200};
        float[] grade = {0.55f, 0.60f, 0.58f, 0.02f, 0.62f, 0.50f};
        boolean[] terrain = {true, true, true, false, true, true};
        for (String weather : List.of("dry-summer", "after-rain")) {
            RobustnessIndex whole = scoreWholeChain(chain(len, grade, terrain), weather);
            RobustnessIndex halves = scoreWholeChain(split(len, grade, terrain), weather);
            for (Factor f : whole.factors()) {
                double a = -Math.log(f.value());
                double b = -Math.log(halves.factor(f.name()).value());
                assertThat(b).as("%s %s", weather, f.name()).isCloseTo(a, within(1e-9 * Math.max(1, a)));
            }
        }
        // the slope factor is really uncertain here, so the identity means something
        assertThat(scoreWholeChain(chain(len, grade, terrain), "dry-summer").factor("slope").value())
                .isBetween(0.01, 0.99);
    }

    @Test
    void unitCountsItsWeakestEdgeOncePlusItsLengthOverTheCorrelationLength() {
        // one terrain unit of 40 + 120 + 60 = 220 m whose steepest edge (grade 0.62 = 31.80 deg vs 33.02 deg dry
        // off-road) has P_min = Phi(1.22); the road after it is certain; L_slope = 100 m:
        // -ln P = (1 + 220 / 100)(-ln P_min)
        Graph g = chain(new double[]{40, 120, 60, 500}, new float[]{0.55f, 0.62f, 0.58f, 0}, new boolean[]{true,
            true, true, false});
        ConditionsWeighting w = new ConditionsWeighting(g, SPEEDS,
                Conditions.load(TestConfig.source(), null, "dry-summer", null));
        double pMin = w.slopeProbability(1);
        assertThat(pMin).isCloseTo(org.robustroute.robustness.model.SuccessProbability.phi(
                Math.toDegrees(Math.atan(0.65) - Math.atan(0.62))), within(1e-6));
        Factor slope = RouteRobustness.evaluate(EdgePath.ofEdges(w, new int[]{0, 1, 2, 3}, 0), w).factor("slope");
        assertThat(-Math.log(slope.value())).isCloseTo(3.2 * -Math.log(pMin), within(1e-9));
        assertThat(slope.edge()).isEqualTo(1);
        assertThat(slope.reason()).startsWith("weakest unit 220 m from 0 m along, P_min " + String.format(
                java.util.Locale.ROOT, "%.4f", pMin));
    }

    @Test
    void aSingleShortBadSpotCountsFully() {
        // a 20 m steep spot inside 2 km of flat road: the factor is at most the spot's own P
        Graph g = chain(new double[]{1000, 20, 1000}, new float[]{0, 0.63f, 0}, new boolean[]{false, true, false});
        ConditionsWeighting w = new ConditionsWeighting(g, SPEEDS,
                Conditions.load(TestConfig.source(), null, "dry-summer", null));
        Factor slope = RouteRobustness.evaluate(EdgePath.ofEdges(w, new int[]{0, 1, 2}, 0), w).factor("slope");
        assertThat(w.slopeProbability(1)).isLessThan(0.9);
        assertThat(slope.value()).isLessThanOrEqualTo(w.slopeProbability(1));
        assertThat(slope.value()).isCloseTo(Math.pow(w.slopeProbability(1), 1.2), within(1e-9));
    }

    @Test
    void partOfAnEdgeCountsItsShareOfTheExposure() {
        // one 1000 m terrain edge fully in view of an inverse-distance eye (f = 1): P_edge = exp(-0.001 * 120)
        GraphBuilder b = new GraphBuilder();
        int s = b.addNode(LAT0, LON0, 400, NodeKind.TERRAIN);
        int e = b.addNode(LAT0 + 1000 / GeoMath.metresPerDegreeLat(), LON0, 400, NodeKind.TERRAIN);
        EdgeAttributes a = new EdgeAttributes();
        a.kind = EdgeKind.TERRAIN;
        a.surface = Surface.OFFROAD;
        a.landClass = 2;
        a.grade = 0;
        a.lengthM = 1000;
        b.addEdge(s, e, a, null);
        Graph g = b.build();
        Threats t = new Threats(List.of(new PointThreat("op", ThreatKind.EYE_INVERSE, LAT0 - 0.01, LON0, 40_000,
                0.06, 2)), List.of(), "test");
        ConditionsWeighting w = new ConditionsWeighting(g, SPEEDS,
                Conditions.load(TestConfig.source(), null, "dry-summer", null).withThreats(t));
        EdgePath half = EdgePath.of(w, List.of(new EdgePath.Segment(0, 0.25, 0.75)), 0);
        // half the edge: P = exp(-0.001 * 60) = 0.941765; slope and bearing count the whole edge's verdict
        Factor exposure = RouteRobustness.evaluate(half, w).factor(ConditionsWeighting.EXPOSURE);
        assertThat(exposure.value()).isCloseTo(0.941765, within(1e-4));
        assertThat(exposure.lat()).isCloseTo(LAT0 + 500 / GeoMath.metresPerDegreeLat(), within(1e-7));
        assertThat(RouteRobustness.evaluate(half, w).factor(ConditionsWeighting.BEARING).value())
                .isEqualTo(w.bearingProbability(0));
    }
}
