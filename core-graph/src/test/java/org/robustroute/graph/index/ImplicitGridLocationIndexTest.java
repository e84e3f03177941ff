package org.robustroute.graph.index;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.GeoMath;
import org.robustroute.graph.Graph;
import org.robustroute.graph.TestGraphs;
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
}
