package org.robustroute.graph.index;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.BBox;
import org.robustroute.graph.Graph;
import org.robustroute.graph.routing.Snap;
import org.robustroute.graph.util.IntList;

/** The location index on the real North Bayreuth road graph, against brute force over all edges. */
class NorthBayreuthLocationIndexTest {

    @Test
    void snapAndCircleQueriesEqualBruteForceOnTheRealGraph() {
        Graph g = NorthBayreuth.graph();
        LocationIndex index = new LocationIndex(g);
        BBox b = g.bounds();
        Random rnd = new Random(2024);
        int circlesWithEdges = 0;
        for (int q = 0; q < 1000; q++) {
            double lat = b.minLat() + rnd.nextDouble() * (b.maxLat() - b.minLat());
            double lon = b.minLon() + rnd.nextDouble() * (b.maxLon() - b.minLon());
            double best = Double.POSITIVE_INFINITY;
            IntList within30 = new IntList();
            for (int e = 0; e < g.edgeCount(); e++) {
                double d = LocationIndexTest.bruteDistance(g, e, lat, lon);
                best = Math.min(best, d);
                if (d <= 30) {
                    within30.add(e);
                }
            }
            Snap s = index.snap(lat, lon);
            assertThat(s.distanceM()).isCloseTo(best, within(1e-6));
            assertThat(LocationIndexTest.bruteDistance(g, s.edge(), lat, lon)).isCloseTo(best, within(1e-6));
            int[] got = index.edgesCrossingCircle(lat, lon, 30);
            assertThat(got).containsExactly(within30.toArray());
            circlesWithEdges += got.length > 0 ? 1 : 0;
        }
        assertThat(circlesWithEdges).as("some random circles hit roads").isGreaterThan(20);
    }

    @Test
    void roadblockOnABridgeClosesBothDirectionsOfTheBridge() {
        Graph g = NorthBayreuth.graph();
        LocationIndex index = new LocationIndex(g);
        long bridgeWay = 14178466L;   // one of the four car bridges over the Roter Main (PROVENANCE.md)
        int bridge = -1;
        for (int e = 0; e < g.edgeCount() && bridge < 0; e++) {
            if (g.osmWayId(e) == bridgeWay) {
                bridge = e;
            }
        }
        assertThat(bridge).as("an edge of way %d", bridgeWay).isNotNegative();
        double[] mid = org.robustroute.graph.EdgeGeometry.pointAt(g, bridge, 0.5);
        int[] closed = index.edgesCrossingCircle(mid[0], mid[1], 30);
        assertThat(closed).contains(bridge);
        // the bridge is a two-way road: the block closes the way back too
        int reverse = g.reverseEdge(bridge);
        assertThat(reverse).as("reverse edge of the bridge edge %d", bridge).isNotNegative();
        assertThat(closed).contains(reverse);
        Snap s = index.snap(mid[0], mid[1], 5);
        assertThat(g.osmWayId(s.edge())).isEqualTo(bridgeWay);
        assertThat(s.distanceM()).isLessThan(1e-6);
    }
}
