package org.robustroute.app.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.EdgeAttributes;
import org.robustroute.graph.FastestWeighting;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphBuilder;
import org.robustroute.graph.NodeKind;
import org.robustroute.graph.RoadClass;
import org.robustroute.graph.alt.AlternativeParams;
import org.robustroute.graph.osm.RoadConfig;
import org.robustroute.graph.routing.EdgePath;

/**
 * The bench's own admissibility check, from the edges of the routes. x east, y north in metres, all two-way
 * residential streets:
 * <pre>
 *              b(1000,500)
 *            /            \
 *   s(0,0) ---- a(1000,0) ---- t(2000,0)
 * </pre>
 */
class AdmissibilityCheckTest {
    static final double LAT0 = 50.0;
    static final double LON0 = 11.5;
    static final double DLAT = 1 / 111_195.0;
    static final double DLON = 1 / (111_195.0 * Math.cos(Math.toRadians(LAT0)));

    final Graph g;
    final FastestWeighting w;
    final int s;
    final int a;
    final int t;
    final int b;

    AdmissibilityCheckTest() {
        GraphBuilder gb = new GraphBuilder();
        s = node(gb, 0, 0);
        a = node(gb, 1000, 0);
        t = node(gb, 2000, 0);
        b = node(gb, 1000, 500);
        int[][] streets = {{s, a}, {a, t}, {s, b}, {b, t}, {a, b}};
        for (int[] st : streets) {
            EdgeAttributes at = new EdgeAttributes();
            at.roadClass = RoadClass.RESIDENTIAL;
            at.speedKmh = 50;
            gb.addEdge(st[0], st[1], at, null);
            gb.addEdge(st[1], st[0], at, null);
        }
        g = gb.build();
        w = new FastestWeighting(g, RoadConfig.load(ConfigSource.defaults()), 130, 30);
    }

    private static int node(GraphBuilder gb, double x, double y) {
        return gb.addNode(LAT0 + y * DLAT, LON0 + x * DLON, Float.NaN, NodeKind.ROAD);
    }

    private EdgePath path(int... nodes) {
        int[] edges = new int[nodes.length - 1];
        for (int i = 0; i < edges.length; i++) {
            edges[i] = g.findEdge(nodes[i], nodes[i + 1]);
        }
        return EdgePath.ofEdges(w, edges, 0);
    }

    @Test
    void sharingCountsEitherDirectionOfARoadByLength() {
        EdgePath best = path(s, a, t);
        double at = g.length(g.findEdge(a, t));
        double sa = g.length(g.findEdge(s, a));
        assertThat(at).isCloseTo(1000, within(10.0));
        assertThat(AdmissibilityCheck.sharedM(path(t, a), best)).isCloseTo(at, within(1e-9));
        assertThat(AdmissibilityCheck.sharedM(path(s, b, t), best)).isZero();
        assertThat(AdmissibilityCheck.sharedM(path(s, a, b, t), best)).isCloseTo(sa, within(1e-9));
        assertThat(AdmissibilityCheck.cost(w, path(s, a, t))).isCloseTo(best.weight(), within(1e-9));
    }

    @Test
    void detourWithinTheLimitsIsAdmissibleAndOverTheStretchIsNot() {
        List<EdgePath> routes = List.of(path(s, a, t), path(s, b, t));      // stretch sqrt(1.25) = 1.118
        AlternativeParams d = AlternativeParams.defaults();
        assertThat(AdmissibilityCheck.inadmissible(w, routes, d.withMaxStretch(1.4))).containsExactly(false, false);
        assertThat(AdmissibilityCheck.inadmissible(w, routes, d.withMaxStretch(1.1))).containsExactly(false, true);
    }

    @Test
    void repeatingTooMuchOfAnEarlierRouteIsInadmissible() {
        // s-a-b-t repeats s-a: half of the best route, and b-t: half of the first alternative
        List<EdgePath> routes = List.of(path(s, a, t), path(s, b, t), path(s, a, b, t));
        AlternativeParams d = AlternativeParams.defaults().withMaxStretch(2);
        assertThat(AdmissibilityCheck.inadmissible(w, routes, d.withMaxShare(0.6))).containsExactly(false, false,
                false);
        assertThat(AdmissibilityCheck.inadmissible(w, routes, d.withMaxShare(0.45))).containsExactly(false, false,
                true);
    }

    @Test
    void aLoopIsInadmissible() {
        List<EdgePath> routes = List.of(path(s, a, t), path(s, a, b, s, a, t));
        AlternativeParams d = AlternativeParams.defaults().withMaxStretch(10).withMaxShare(1);
        assertThat(AdmissibilityCheck.inadmissible(w, routes, d)).containsExactly(false, true);
    }
}
