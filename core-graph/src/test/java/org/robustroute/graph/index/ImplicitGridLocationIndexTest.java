package org.robustroute.graph.index;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Random;
import java.util.function.IntPredicate;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.GeoMath;
import org.robustroute.graph.Graph;
import org.robustroute.graph.TestGraphs;
import org.robustroute.graph.routing.Snap;
import org.robustroute.graph.util.IntList;

/** The index over a graph with an implicit terrain grid lists only ids that are nodes and edges: brute force agrees. */
class ImplicitGridLocationIndexTest {

    @Test
    void nearestNodeAndCircleQueriesEqualBruteForceOverLiveIds() {
        Random rnd = new Random(12);
        for (int neighbours : new int[]{8, 16}) {
            Graph g = TestGraphs.randomGrid(13, 40, 14, 12, neighbours);
            assertThat(g.liveNodeCount()).isLessThan(g.nodeCount());
            assertThat(g.liveEdgeCount()).isLessThan(g.edgeCount());
            double kx0 = GeoMath.metresPerDegreeLon(TestGraphs.LAT0);
            double ky0 = GeoMath.metresPerDegreeLat();
            for (double cell : new double[]{Double.NaN, 25, 3000}) {
                LocationIndex index = new LocationIndex(g, cell);
                int nonEmpty = 0;
                for (int q = 0; q < 150; q++) {
                    // over the grid (14 x 12 cells of 60 m north-east of the origin) and a little beyond it
                    double lat = TestGraphs.LAT0 + (-60 + 840 * rnd.nextDouble()) / ky0;
                    double lon = TestGraphs.LON0 + (-60 + 960 * rnd.nextDouble()) / kx0;
                    double kx = GeoMath.metresPerDegreeLon(lat);
                    double ky = GeoMath.metresPerDegreeLat();
                    int best = -1;
                    double bestD = Double.POSITIVE_INFINITY;
                    for (int n = 0; n < g.nodeCount(); n++) {
                        double d = g.isNode(n) ? Math.hypot((g.lon(n) - lon) * kx, (g.lat(n) - lat) * ky)
                                : Double.POSITIVE_INFINITY;
                        if (d < bestD) {
                            bestD = d;
                            best = n;
                        }
                    }
                    assertThat(index.nearestNode(lat, lon)).as("near %s,%s", lat, lon).isEqualTo(best);
                    double radius = 5 + 100 * rnd.nextDouble();
                    IntList want = new IntList();
                    for (int e = 0; e < g.edgeCount(); e++) {
                        if (g.isEdge(e) && LocationIndexTest.bruteDistance(g, e, lat, lon) <= radius) {
                            want.add(e);
                        }
                    }
                    int[] got = index.edgesCrossingCircle(lat, lon, radius);
                    assertThat(got).as("circle %s m at %s,%s", radius, lat, lon).containsExactly(want.toArray());
                    nonEmpty += got.length > 0 ? 1 : 0;
                }
                assertThat(nonEmpty).isGreaterThan(100);
            }
        }
    }

    /**
     * An index for snaps at given points finds the grid edges near them from the cell arithmetic, not by walking
     * every edge id: its snaps are the full index's (which walks them all), for windows that overlap, that lie at
     * the grid's rim or beyond it, and with a filter that leaves few edges (wide rings).
     */
    @Test
    void snapsOfAnIndexForGivenPointsOnAGridAreThoseOfTheFullIndex() {
        Random rnd = new Random(13);
        double kx0 = GeoMath.metresPerDegreeLon(TestGraphs.LAT0);
        double ky0 = GeoMath.metresPerDegreeLat();
        int compared = 0;
        for (int neighbours : new int[]{8, 16}) {
            for (long seed = 1; seed <= 3; seed++) {
                Graph g = TestGraphs.randomGrid(seed + 20, 200, 50 + (int) seed, 55, neighbours);
                LocationIndex full = new LocationIndex(g);
                IntPredicate few = e -> e % 23 == 0;
                for (int trial = 0; trial < 6; trial++) {
                    double[] pts = new double[2 * 4];
                    for (int i = 0; i < pts.length; i += 2) {
                        // over the grid (about 3 x 3.3 km north-east of the origin) and a little beyond it
                        pts[i] = TestGraphs.LAT0 + (-200 + 3700 * rnd.nextDouble()) / ky0;
                        pts[i + 1] = TestGraphs.LON0 + (-200 + 3500 * rnd.nextDouble()) / kx0;
                    }
                    // one point next to another: their windows overlap
                    pts[6] = pts[0] + 40 / ky0;
                    pts[7] = pts[1] - 30 / kx0;
                    double radius = 20 + 400 * rnd.nextDouble();
                    LocationIndex part = LocationIndex.forSnaps(g, radius, pts);
                    for (int i = 0; i < pts.length; i += 2) {
                        for (double r : new double[]{radius, radius / 3}) {
                            Snap want = full.snap(pts[i], pts[i + 1], r);
                            assertThat(part.snap(pts[i], pts[i + 1], r)).isEqualTo(want);
                            assertThat(part.snap(pts[i], pts[i + 1], r, few))
                                    .isEqualTo(full.snap(pts[i], pts[i + 1], r, few));
                            compared += want != null && want.edge() >= g.explicitEdgeCount() ? 1 : 0;
                        }
                    }
                }
            }
        }
        assertThat(compared).as("snaps onto grid edges").isGreaterThan(100);
    }
}
