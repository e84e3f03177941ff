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
    void pathRiskIsMinusLogOfTheIndexOverThePhysicalFactors() {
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
                if (idx.value() < 0.999) {
                    uncertain++;
                }
                // geometric mean of three factors, weights 1: -ln I = sum over edges of the mean of -ln P_i
                assertThat(-Math.log(idx.value())).as("seed %d", seed).isCloseTo(risk, within(1e-9 + 1e-9 * risk));
                // each factor's value is the product of its edge probabilities and its weakest edge is the minimum
                for (Factor f : idx.factors()) {
                    double prod = 1;
                    double min = 1;
                    for (int e : p.edges()) {
                        prod *= w.factorProbability(f.name(), e);
                        min = Math.min(min, w.factorProbability(f.name(), e));
                    }
                    assertThat(f.value()).isCloseTo(prod, within(1e-12));
                    assertThat(w.factorProbability(f.name(), f.edge())).isEqualTo(min);
                }
            }
        }
        // the check means something only if some routes are not certain
        assertThat(uncertain).isGreaterThan(10);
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
