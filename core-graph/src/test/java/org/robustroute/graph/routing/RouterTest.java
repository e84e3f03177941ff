package org.robustroute.graph.routing;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import java.util.Random;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.EdgeAttributes;
import org.robustroute.graph.FastestWeighting;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphBuilder;
import org.robustroute.graph.NodeKind;
import org.robustroute.graph.TestGraphs;

/** Routing between points part-way along edges, checked against a graph where those points are real nodes. */
class RouterTest {

    @ParameterizedTest
    @EnumSource(AlgorithmKind.class)
    void midEdgeRoutesCostTheSameAsRoutesBetweenInsertedNodes(AlgorithmKind kind) {
        for (long seed = 1; seed <= 30; seed++) {
            Graph g = TestGraphs.random(seed, 50, 3);
            FastestWeighting w = TestGraphs.fastest(g);
            Router router = new Router(w, kind);
            Random r = new Random(seed);
            for (int q = 0; q < 20; q++) {
                Snap a = snap(g, r.nextInt(g.edgeCount()), r.nextDouble());
                Snap b = q % 5 == 0 ? snap(g, a.edge(), r.nextDouble()) : snap(g, r.nextInt(g.edgeCount()),
                        r.nextDouble());
                double expected = referenceCost(g, a, b);
                EdgePath p = router.route(a, b);
                if (Double.isInfinite(expected)) {
                    assertThat(p).as("seed %d q %d", seed, q).isNull();
                } else {
                    assertThat(p).as("seed %d q %d", seed, q).isNotNull();
                    assertThat(p.weight()).as("seed %d q %d", seed, q).isCloseTo(expected, within(1e-6));
                }
            }
        }
    }

    /*
     * 0 ---- 1 ---- 2, two-way, 50 km/h. Start at 3/4 of 0->1, destination at 1/4 of 0->1: the route drives back.
     */
    @Test
    void destinationBehindTheStartOnTheSameEdgeDrivesBack() {
        TestGraphs.Grid grid = new TestGraphs.Grid();
        int n0 = grid.node(0, 0);
        int n1 = grid.node(4, 0);
        int n2 = grid.node(8, 0);
        grid.road(n0, n1, 50).road(n1, n2, 50);
        Graph g = grid.build();
        FastestWeighting w = TestGraphs.fastest(g);
        int e01 = g.findEdge(n0, n1);
        EdgePath p = new Router(w, AlgorithmKind.BIDIJKSTRA).route(snap(g, e01, 0.75), snap(g, e01, 0.25));
        assertThat(p.lengthM()).isCloseTo(g.length(e01) / 2, within(1e-6));
        assertThat(p.segments()).hasSize(1);
        assertThat(p.segments().get(0).edge()).isEqualTo(g.reverseEdge(e01));
        double[][] line = p.polyline();
        assertThat(line[0]).hasSize(2);
        assertThat(line[1][0]).isGreaterThan(line[1][1]);   // westward
    }

    @Test
    void viaPointsConcatenateLegs() {
        Graph g = TestGraphs.random(7, 60, 4);
        FastestWeighting w = TestGraphs.fastest(g);
        Router router = new Router(w, AlgorithmKind.ASTAR);
        Random r = new Random(3);
        int found = 0;
        for (int q = 0; q < 30; q++) {
            List<Snap> pts = List.of(snap(g, r.nextInt(g.edgeCount()), r.nextDouble()),
                    snap(g, r.nextInt(g.edgeCount()), r.nextDouble()), snap(g, r.nextInt(g.edgeCount()), r.nextDouble()));
            EdgePath via = router.routeVia(pts);
            EdgePath leg1 = router.route(pts.get(0), pts.get(1));
            EdgePath leg2 = router.route(pts.get(1), pts.get(2));
            if (leg1 == null || leg2 == null) {
                assertThat(via).isNull();
                continue;
            }
            found++;
            assertThat(via.weight()).isCloseTo(leg1.weight() + leg2.weight(), within(1e-6));
            assertThat(via.lengthM()).isCloseTo(leg1.lengthM() + leg2.lengthM(), within(1e-6));
        }
        assertThat(found).isPositive();
    }

    private static Snap snap(Graph g, int edge, double f) {
        double[] p = org.robustroute.graph.EdgeGeometry.pointAt(g, edge, f);
        return new Snap(edge, f, p[0], p[1], p[0], p[1], 0);
    }

    /** Inserts the two snapped points as nodes splitting their edges, then runs the reference Dijkstra. */
    private static double referenceCost(Graph g, Snap a, Snap b) {
        GraphBuilder bld = GraphBuilder.from(g);
        int na = bld.addNode(a.lat(), a.lon(), Float.NaN, NodeKind.ROAD);
        int nb = bld.addNode(b.lat(), b.lon(), Float.NaN, NodeKind.ROAD);
        split(g, bld, a.edge(), a.fraction(), na);
        split(g, bld, b.edge(), b.fraction(), nb);
        int ra = g.reverseEdge(a.edge());
        if (b.edge() == a.edge() || b.edge() == ra) {
            // both on one edge: the stretch between them, in each direction the edge allows
            double fb = b.edge() == a.edge() ? b.fraction() : 1 - b.fraction();
            if (fb >= a.fraction()) {
                part(g, bld, a.edge(), na, nb, fb - a.fraction());
            } else if (ra >= 0) {
                part(g, bld, ra, na, nb, a.fraction() - fb);
            }
        }
        Graph h = bld.build();
        return ReferenceDijkstra.cost(TestGraphs.fastest(h), na, nb);
    }

    private static void split(Graph g, GraphBuilder bld, int edge, double f, int mid) {
        part(g, bld, edge, g.source(edge), mid, f);
        part(g, bld, edge, mid, g.target(edge), 1 - f);
        int rev = g.reverseEdge(edge);
        if (rev >= 0) {
            part(g, bld, rev, g.source(rev), mid, 1 - f);
            part(g, bld, rev, mid, g.target(rev), f);
        }
    }

    private static void part(Graph g, GraphBuilder bld, int edge, int from, int to, double share) {
        EdgeAttributes at = new EdgeAttributes();
        at.roadClass = g.roadClass(edge);
        at.speedKmh = g.speedKmh(edge);
        at.lengthM = share * g.length(edge);
        bld.addEdge(from, to, at, null);
    }
}
