package org.robustroute.robustness.sim;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.index.LocationIndex;
import org.robustroute.graph.util.IntList;

/** Circle and polygon blocks: which polylines they touch, and the locator against a scan of every edge. */
class RoadblockGeometryTest {
    private static final double LAT = SimTestGraphs.LAT0;
    private static final double LON = SimTestGraphs.LON0;

    private static double[] lats(double... yM) {
        double[] out = new double[yM.length];
        for (int i = 0; i < yM.length; i++) {
            out[i] = LAT + yM[i] * SimTestGraphs.DLAT;
        }
        return out;
    }

    private static double[] lons(double... xM) {
        double[] out = new double[xM.length];
        for (int i = 0; i < xM.length; i++) {
            out[i] = LON + xM[i] * SimTestGraphs.DLON;
        }
        return out;
    }

    @Test
    void circleTouchesASegmentPassingWithinTheRadiusEvenWithBothEndsOutside() {
        CircleBlock c = new CircleBlock(LAT, LON, 30);
        // a segment from 100 m west to 100 m east, 29 m north: ends far outside, middle inside
        assertThat(c.crossesPolyline(lats(29, 29), lons(-100, 100))).isTrue();
        assertThat(c.crossesPolyline(lats(31, 31), lons(-100, 100))).isFalse();
        // the infinite line would cross, the segment stops short (the study's line test is for infinite lines)
        assertThat(c.crossesPolyline(lats(0, 0), lons(40, 100))).isFalse();
        assertThat(c.crossesPolyline(lats(0), lons(29))).isTrue();
        assertThat(c.contains(LAT + 29 * SimTestGraphs.DLAT, LON)).isTrue();
        assertThat(c.contains(LAT + 31 * SimTestGraphs.DLAT, LON)).isFalse();
    }

    @Test
    void polygonTouchesCrossingInsideAndNotOutsidePolylines() {
        PolygonBlock p = new PolygonBlock(lats(0, 0, 100, 100), lons(0, 100, 100, 0));
        assertThat(p.crossesPolyline(lats(50, 50), lons(-50, 150))).as("crossing through").isTrue();
        assertThat(p.crossesPolyline(lats(40, 60), lons(40, 60))).as("wholly inside").isTrue();
        assertThat(p.crossesPolyline(lats(150, 150), lons(-50, 150))).as("outside").isFalse();
        assertThat(p.crossesPolyline(lats(-50, 50), lons(50, -50))).as("clipping a corner").isTrue();
        assertThat(p.crossesPolyline(lats(-10, 50), lons(110, 210))).as("beside a corner").isFalse();
        assertThat(p.contains(LAT + 50 * SimTestGraphs.DLAT, LON + 50 * SimTestGraphs.DLON)).isTrue();
    }

    @Test
    void badBlocksAreRefusedWithTheReason() {
        assertThatThrownBy(() -> new CircleBlock(LAT, LON, -1)).hasMessage(
                "roadblock radius must be a finite number >= 0 m, got -1.0");
        assertThatThrownBy(() -> new PolygonBlock(lats(0, 1, 0), lons(0, 1, 0))).hasMessage(
                "polygon block needs at least 3 distinct vertices, got 2");
        assertThatThrownBy(() -> new PolygonBlock(lats(0, 1, 2), lons(0, 1))).hasMessage(
                "polygon block: 3 latitudes but 2 longitudes");
    }

    @Test
    void locatorFindsExactlyTheEdgesAScanOfEveryEdgeFinds() {
        Graph g = SimTestGraphs.randomGrid(9, 12, 90);
        EdgeLocator locator = new EdgeLocator(new LocationIndex(g));
        Random rnd = new Random(9);
        for (int k = 0; k < 300; k++) {
            double la = LAT + rnd.nextDouble() * 1000 * SimTestGraphs.DLAT;
            double lo = LON + rnd.nextDouble() * 1000 * SimTestGraphs.DLON;
            Roadblock block = k % 3 == 0
                    ? new PolygonBlock(new double[]{la, la + 40 * SimTestGraphs.DLAT, la},
                    new double[]{lo, lo, lo + 60 * SimTestGraphs.DLON})
                    : new CircleBlock(la, lo, 5 + rnd.nextInt(80));
            IntList scan = new IntList();
            for (int e = 0; e < g.edgeCount(); e++) {
                if (block.crossesEdge(g, e)) {
                    scan.add(e);
                }
            }
            assertThat(locator.closedEdges(block)).as("block %d", k).isEqualTo(scan.toArray());
        }
    }

    @Test
    void closedEdgesComeInBothDirections() {
        Graph g = SimTestGraphs.randomGrid(4, 8, 100);
        EdgeLocator locator = new EdgeLocator(g);
        int[] closed = locator.closedEdges(new CircleBlock(LAT + 300 * SimTestGraphs.DLAT,
                LON + 300 * SimTestGraphs.DLON, 40));
        assertThat(closed).isNotEmpty();
        for (int e : closed) {
            int rev = g.reverseEdge(e);
            if (rev >= 0) {
                assertThat(closed).contains(rev);
            }
        }
    }

    @Test
    void blockedWeightingClosesOnlyTheGivenEdges() {
        Graph g = SimTestGraphs.randomGrid(2, 5, 100);
        Weighting w = SimTestGraphs.weighting(g);
        BlockedWeighting b = new BlockedWeighting(w, new int[]{7, 3, 7});
        assertThat(b.closedEdges()).containsExactly(3, 7);
        for (int e = 0; e < g.edgeCount(); e++) {
            if (e == 3 || e == 7) {
                assertThat(b.weight(e)).isEqualTo(Double.POSITIVE_INFINITY);
                assertThat(b.time(e)).isEqualTo(Double.POSITIVE_INFINITY);
            } else {
                assertThat(b.weight(e)).isEqualTo(w.weight(e));
            }
        }
        assertThat(b.minWeightPerMetre()).isEqualTo(w.minWeightPerMetre());
    }
}
