package org.robustroute.graph.alt;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.EdgeAttributes;
import org.robustroute.graph.EdgeKind;
import org.robustroute.graph.FastestWeighting;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphBuilder;
import org.robustroute.graph.NodeKind;
import org.robustroute.graph.TestGraphs;
import org.robustroute.graph.routing.EdgePath;

/** Sharing is measured by length: road pieces by identity and fraction, off-road pieces by corridor. */
class RouteFootprintTest {

    /*  0 ---- 1 ---- 2 ---- 3   two-way road, 50 km/h, 4 grid steps per edge */
    @Test
    void sharingCountsMetresOfRoadInEitherDirectionAndPartialEdgesByFraction() {
        TestGraphs.Grid grid = new TestGraphs.Grid();
        int[] n = {grid.node(0, 0), grid.node(4, 0), grid.node(8, 0), grid.node(12, 0)};
        grid.road(n[0], n[1], 50).road(n[1], n[2], 50).road(n[2], n[3], 50);
        Graph g = grid.build();
        FastestWeighting w = TestGraphs.fastest(g);
        int e01 = g.findEdge(n[0], n[1]);
        int e12 = g.findEdge(n[1], n[2]);
        int e23 = g.findEdge(n[2], n[3]);
        EdgePath q = EdgePath.of(w, List.of(new EdgePath.Segment(e01, 0.5, 1), new EdgePath.Segment(e12, 0, 1)), 0);
        RouteFootprint fp = new RouteFootprint(q, 40);
        // p drives back over 2 -> 1 (all of it shared) and 1 -> 0 down to a quarter (half of e01's length shared)
        EdgePath p = EdgePath.of(w, List.of(new EdgePath.Segment(e23, 0, 1), new EdgePath.Segment(g.reverseEdge(e23), 0, 1),
                new EdgePath.Segment(g.reverseEdge(e12), 0, 1), new EdgePath.Segment(g.reverseEdge(e01), 0, 0.75)), 0);
        double expected = g.length(e12) + 0.5 * g.length(e01);
        assertThat(fp.sharedM(p)).isCloseTo(expected, within(1e-6));
        assertThat(fp.shareOf(p)).isCloseTo(Math.min(1, expected / q.lengthM()), within(1e-9));
        assertThat(fp.sharedM(EdgePath.of(w, List.of(new EdgePath.Segment(e23, 0, 1)), 0))).isZero();
    }

    /** Two straight terrain tracks: parallel 10 m apart they share by corridor, 300 m apart they do not. */
    @Test
    void offRoadPiecesShareByCorridorNotByEdge() {
        GraphBuilder b = new GraphBuilder();
        double m = 1 / 111_195.0;
        int a0 = b.addNode(50, 11.5, Float.NaN, NodeKind.TERRAIN);
        int a1 = b.addNode(50, 11.51, Float.NaN, NodeKind.TERRAIN);
        int b0 = b.addNode(50 + 10 * m, 11.5, Float.NaN, NodeKind.TERRAIN);
        int b1 = b.addNode(50 + 10 * m, 11.51, Float.NaN, NodeKind.TERRAIN);
        int c0 = b.addNode(50 + 300 * m, 11.5, Float.NaN, NodeKind.TERRAIN);
        int c1 = b.addNode(50 + 300 * m, 11.51, Float.NaN, NodeKind.TERRAIN);
        EdgeAttributes at = new EdgeAttributes();
        at.kind = EdgeKind.TERRAIN;
        b.addEdge(a0, a1, at, null);
        b.addEdge(b0, b1, at, null);
        b.addEdge(c0, c1, at, null);
        Graph g = b.build();
        FastestWeighting w = TestGraphs.fastest(g);
        EdgePath a = EdgePath.ofEdges(w, new int[]{g.findEdge(a0, a1)}, 0);
        EdgePath near = EdgePath.ofEdges(w, new int[]{g.findEdge(b0, b1)}, 0);
        EdgePath far = EdgePath.ofEdges(w, new int[]{g.findEdge(c0, c1)}, 0);
        RouteFootprint fp = new RouteFootprint(a, 40);
        assertThat(fp.shareOf(near)).isGreaterThan(0.99);
        assertThat(fp.shareOf(far)).isZero();
        assertThat(new RouteFootprint(a, 2).shareOf(near)).as("with 2 m cells 10 m is another corridor").isZero();
    }

    @Test
    void longSetHoldsWhatWasAddedAndNothingElse() {
        LongHashSet set = new LongHashSet();
        java.util.Set<Long> ref = new java.util.HashSet<>();
        Random r = new Random(1);
        for (int i = 0; i < 5000; i++) {
            long k = r.nextInt(20000) - 10000L + ((long) r.nextInt(50) << 32);
            set.add(k);
            ref.add(k);
        }
        assertThat(set.size()).isEqualTo(ref.size());
        for (int i = 0; i < 20000; i++) {
            long k = r.nextInt(20000) - 10000L + ((long) r.nextInt(50) << 32);
            assertThat(set.contains(k)).isEqualTo(ref.contains(k));
        }
    }
}
