package org.robustroute.robustness.index;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.util.Map;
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
import org.robustroute.graph.routing.Snap;
import org.robustroute.robustness.Conditions;
import org.robustroute.robustness.ConditionsWeighting;
import org.robustroute.robustness.TestConfig;
import org.robustroute.robustness.Weather;

class RobustEnoughRouteTest {
    private static final double LAT0 = 50.0;
    private static final double LON0 = 11.6;
    private static final RoadSpeeds SPEEDS = new RoadSpeeds(Map.of(RoadClass.TERTIARY, 50.0), Map.of());
    /** 26 % moisture without rain: black soil carries with P 0.9326 per edge (design q_f 1736 vs 1119 kPa). */
    private static final Conditions DAMP = Conditions.load(TestConfig.source(), null, "dry-summer", null)
            .withWeather(new Weather("damp", 26, 0, 12, 0, 0, null));

    private static int node(GraphBuilder b, double northM, double eastM) {
        return b.addNode(LAT0 + northM / GeoMath.metresPerDegreeLat(), LON0 + eastM / GeoMath.metresPerDegreeLon(LAT0),
                400, NodeKind.ROAD);
    }

    private static EdgeAttributes edge(double lengthM, boolean terrain) {
        EdgeAttributes a = new EdgeAttributes();
        a.lengthM = lengthM;
        a.kind = terrain ? EdgeKind.TERRAIN : EdgeKind.ROAD;
        a.roadClass = terrain ? RoadClass.NONE : RoadClass.TERTIARY;
        a.surface = terrain ? Surface.OFFROAD : Surface.ASPHALT;
        a.landClass = terrain ? 2 : 0;
        a.grade = 0;
        a.crossSlope = 0;
        return a;
    }

    /** S to T: 600 m across a field (72 s at 30 km/h) or 2600 m of road (187 s at 50 km/h). */
    private static Graph shortcut(boolean withRoad) {
        GraphBuilder b = new GraphBuilder();
        int s = node(b, 0, 0);
        int w = node(b, 0, 1000);
        int n = node(b, 600, 1000);
        int t = node(b, 600, 0);
        if (withRoad) {
            b.addEdge(s, w, edge(1000, false), null);
            b.addEdge(w, n, edge(600, false), null);
            b.addEdge(n, t, edge(1000, false), null);
        }
        b.addEdge(s, t, edge(600, true), null);
        return b.build();
    }

    private static RobustEnoughRoute.Choice choose(Graph g, double target) {
        ConditionsWeighting w = new ConditionsWeighting(g, SPEEDS, DAMP);
        // the field edge runs from S to T: start at its source, end at its target
        int field = -1;
        for (int e = 0; e < g.edgeCount(); e++) {
            if (g.edgeKind(e) == EdgeKind.TERRAIN) {
                field = e;
            }
        }
        int t = g.target(field);
        Snap to = new Snap(field, 1, g.lat(t), g.lon(t), g.lat(t), g.lon(t), 0);
        return RobustEnoughRoute.choose(w, Snap.atSource(g, field), to, target, 8);
    }

    @Test
    void takesTheFastestRouteThatReachesTheTarget() {
        Graph g = shortcut(true);
        // the field: one 600 m unit, -ln P = (1 + 600 / 250)(-ln 0.93262) = 0.2371 -> P 0.7888; the road is certain
        RobustEnoughRoute.Choice lax = choose(g, 0.7);
        assertThat(lax.reachesTarget()).isTrue();
        assertThat(lax.chosen().timeS()).isCloseTo(72, within(1e-6));
        assertThat(lax.chosen().successProbability()).isCloseTo(0.7888, within(1e-4));
        assertThat(lax.message()).startsWith("the fastest route: success probability 0.789 reaches the target 0.70");
        RobustEnoughRoute.Choice strict = choose(g, 0.9);
        assertThat(strict.reachesTarget()).isTrue();
        assertThat(strict.chosen().timeS()).isCloseTo(187.2, within(1e-6));
        assertThat(strict.chosen().successProbability()).isEqualTo(1.0);
        assertThat(strict.candidates()).hasSize(2);
        assertThat(strict.message()).startsWith("the fastest route robust enough: success probability 1.000");
        // brute force over the candidates: none faster reaches the target
        for (RobustEnoughRoute.Candidate c : strict.candidates()) {
            if (c.timeS() < strict.chosen().timeS()) {
                assertThat(c.successProbability()).isLessThan(0.9);
            }
        }
    }

    @Test
    void saysSoWhenNoRouteReachesTheTargetAndTakesTheMostRobust() {
        RobustEnoughRoute.Choice c = choose(shortcut(false), 0.9);
        assertThat(c.reachesTarget()).isFalse();
        assertThat(c.chosen().successProbability()).isCloseTo(0.7888, within(1e-4));
        assertThat(c.message()).isEqualTo("no route reaches the target success probability 0.90; the most robust of"
                + " 1 candidate(s) is taken: success probability 0.789");
    }

    @Test
    void targetOutsideZeroToOneIsRefused() {
        assertThatThrownBy(() -> choose(shortcut(true), 1.5)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("0 .. 1");
    }
}
