package org.robustroute.graph.index;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Random;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.function.IntPredicate;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.BBox;
import org.robustroute.graph.EdgeAttributes;
import org.robustroute.graph.EdgeGeometry;
import org.robustroute.graph.EdgeKind;
import org.robustroute.graph.GeoMath;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphBuilder;
import org.robustroute.graph.NodeKind;
import org.robustroute.graph.routing.Snap;
import org.robustroute.graph.util.IntList;

class LocationIndexTest {
    private static final double EPS_M = 1e-6;
    /** Cell sizes to build with: automatic, small (many rings per query), larger than most queries. */
    private static final double[] CELLS = {Double.NaN, 25, 3000};

    /** Reference distance from a point to a polyline: every segment, local projection centred on the point. */
    static double bruteDistance(Graph g, int e, double lat, double lon) {
        double kx = GeoMath.metresPerDegreeLon(lat);
        double ky = GeoMath.metresPerDegreeLat();
        double best = Double.POSITIVE_INFINITY;
        for (int i = 0; i + 1 < g.pointCount(e); i++) {
            double ax = (g.pointLon(e, i) - lon) * kx;
            double ay = (g.pointLat(e, i) - lat) * ky;
            double bx = (g.pointLon(e, i + 1) - lon) * kx;
            double by = (g.pointLat(e, i + 1) - lat) * ky;
            double vx = bx - ax;
            double vy = by - ay;
            double len2 = vx * vx + vy * vy;
            double t = len2 == 0 ? 0 : -(ax * vx + ay * vy) / len2;
            t = t < 0 ? 0 : (t > 1 ? 1 : t);
            best = Math.min(best, Math.sqrt(Math.pow(ax + t * vx, 2) + Math.pow(ay + t * vy, 2)));
        }
        return best;
    }

    private static double bruteBest(Graph g, double lat, double lon, IntPredicate filter) {
        double best = Double.POSITIVE_INFINITY;
        for (int e = 0; e < g.edgeCount(); e++) {
            if (filter.test(e)) {
                best = Math.min(best, bruteDistance(g, e, lat, lon));
            }
        }
        return best;
    }

    private static double[] randomPoint(Random rnd) {
        // a little beyond the graph's box too, so queries from outside the grid are covered
        double h = RandomGraphs.MAX_LAT - RandomGraphs.MIN_LAT + 0.02;
        double w = RandomGraphs.MAX_LON - RandomGraphs.MIN_LON + 0.02;
        double lat = RandomGraphs.MIN_LAT - 0.01 + h * rnd.nextDouble();
        double lon = RandomGraphs.MIN_LON - 0.01 + w * rnd.nextDouble();
        return new double[]{lat, lon};
    }

    private static void assertSnapMatchesBruteForce(Graph g, LocationIndex index, double lat, double lon,
                                                    double radius, IntPredicate filter) {
        double best = bruteBest(g, lat, lon, filter);
        Snap s = index.snap(lat, lon, radius, filter);
        if (best > radius) {
            assertThat(s).as("nothing within %s m of %s,%s", radius, lat, lon).isNull();
            return;
        }
        assertThat(s).as("snap of %s,%s", lat, lon).isNotNull();
        assertThat(filter.test(s.edge())).isTrue();
        assertThat(s.distanceM()).isCloseTo(best, within(EPS_M));
        // the chosen edge really is that near (an edge and its reverse tie)
        assertThat(bruteDistance(g, s.edge(), lat, lon)).isCloseTo(best, within(EPS_M));
        assertThat(s.queryLat()).isEqualTo(lat);
        assertThat(s.queryLon()).isEqualTo(lon);
        // the snapped point is the point at the reported fraction, and at the reported distance
        double[] at = EdgeGeometry.pointAt(g, s.edge(), s.fraction());
        assertThat(at[0]).isCloseTo(s.lat(), within(1e-9));
        assertThat(at[1]).isCloseTo(s.lon(), within(1e-9));
        double dx = (s.lon() - lon) * GeoMath.metresPerDegreeLon(lat);
        double dy = (s.lat() - lat) * GeoMath.metresPerDegreeLat();
        assertThat(Math.hypot(dx, dy)).isCloseTo(best, within(1e-5));
    }

    @Test
    void snapEqualsBruteForceOnRandomGraphs() {
        Random rnd = new Random(42);
        for (long seed = 1; seed <= 4; seed++) {
            Graph g = RandomGraphs.random(seed, 150 + (int) seed * 60, 1.5);
            for (double cell : CELLS) {
                LocationIndex index = new LocationIndex(g, cell);
                for (int q = 0; q < 300; q++) {
                    double[] p = randomPoint(rnd);
                    assertSnapMatchesBruteForce(g, index, p[0], p[1], Double.POSITIVE_INFINITY, e -> true);
                }
            }
        }
    }

    @Test
    void snapWithinRadiusEqualsBruteForceOrIsNull() {
        Random rnd = new Random(43);
        Graph g = RandomGraphs.random(5, 60, 1);
        for (double cell : CELLS) {
            LocationIndex index = new LocationIndex(g, cell);
            int nulls = 0;
            for (int q = 0; q < 400; q++) {
                double[] p = randomPoint(rnd);
                double radius = 20 + 600 * rnd.nextDouble();
                assertSnapMatchesBruteForce(g, index, p[0], p[1], radius, e -> true);
                nulls += index.snap(p[0], p[1], radius) == null ? 1 : 0;
            }
            assertThat(nulls).as("some queries find nothing in the radius").isPositive();
        }
    }

    @Test
    void snapWithEdgeFilterEqualsBruteForceOverAcceptedEdges() {
        Random rnd = new Random(44);
        Graph g = RandomGraphs.random(6, 300, 2);
        IntPredicate roadsOnly = e -> g.edgeKind(e) == EdgeKind.ROAD;
        for (double cell : CELLS) {
            LocationIndex index = new LocationIndex(g, cell);
            for (int q = 0; q < 300; q++) {
                double[] p = randomPoint(rnd);
                assertSnapMatchesBruteForce(g, index, p[0], p[1], Double.POSITIVE_INFINITY, roadsOnly);
                assertSnapMatchesBruteForce(g, index, p[0], p[1], 300, roadsOnly);
            }
        }
        assertThat(new LocationIndex(g).snap(49.97, 11.6, 1e9, e -> false)).isNull();
    }

    @Test
    void snapsOfAnIndexForGivenPointsAreThoseOfTheFullIndex() {
        Random rnd = new Random(45);
        for (long seed = 1; seed <= 3; seed++) {
            Graph g = RandomGraphs.random(seed + 40, 2000, 1.5);
            LocationIndex full = new LocationIndex(g);
            // one edge in 25: the nearest accepted edge lies many cells away, so the snaps scan wide rings
            IntPredicate few = e -> e % 25 == 0;
            double[] pts = new double[2 * 4];
            for (int i = 0; i < pts.length; i += 2) {
                double[] p = randomPoint(rnd);
                pts[i] = p[0];
                pts[i + 1] = p[1];
            }
            double radius = 300 + 600 * rnd.nextDouble();
            LocationIndex part = LocationIndex.forSnaps(g, radius, pts);
            int found = 0;
            for (int i = 0; i < pts.length; i += 2) {
                for (double r : new double[]{radius, radius / 3}) {
                    Snap want = full.snap(pts[i], pts[i + 1], r);
                    assertThat(part.snap(pts[i], pts[i + 1], r)).isEqualTo(want);
                    Snap far = full.snap(pts[i], pts[i + 1], r, few);
                    assertThat(part.snap(pts[i], pts[i + 1], r, few)).isEqualTo(far);
                    found += far == null ? 0 : 1;
                }
            }
            assertThat(found).as("points with one of the few edges within the radius").isGreaterThan(1);
            double lat = pts[0];
            double lon = pts[1];
            org.assertj.core.api.Assertions.assertThatThrownBy(() -> part.snap(lat + 1e-3, lon, radius))
                    .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("other points");
            org.assertj.core.api.Assertions.assertThatThrownBy(() -> part.snap(lat, lon, 2 * radius))
                    .isInstanceOf(IllegalArgumentException.class);
            org.assertj.core.api.Assertions.assertThatThrownBy(() -> part.nearestNode(lat, lon))
                    .isInstanceOf(IllegalArgumentException.class);
        }
    }

    /*
     *   b ---- c
     *   |      |
     *   a      d ---- e        one edge a..e with inner points b, c, d (about 100 m per side)
     */
    private static Graph polylineEdge() {
        GraphBuilder b = new GraphBuilder();
        int a = b.addNode(50.0000, 11.6000, Float.NaN, NodeKind.ROAD);
        int e = b.addNode(50.0000, 11.6042, Float.NaN, NodeKind.ROAD);
        b.addEdge(a, e, new EdgeAttributes(), new double[]{50.0009, 11.6000, 50.0009, 11.6014, 50.0000, 11.6014});
        return b.build();
    }

    @Test
    void snapOntoMiddleOfPolylineEdgeGivesItsFraction() {
        Graph g = polylineEdge();
        LocationIndex index = new LocationIndex(g);
        for (double f : new double[]{0.05, 0.37, 0.5, 0.81}) {
            double[] p = EdgeGeometry.pointAt(g, 0, f);
            Snap s = index.snap(p[0], p[1], 10);
            assertThat(s.edge()).isZero();
            assertThat(s.fraction()).as("fraction %s", f).isCloseTo(f, within(1e-9));
            assertThat(s.distanceM()).isCloseTo(0, within(1e-6));
        }
        // 30 m north of the middle of the top side b-c: snaps onto b-c, half way along the edge
        double lat = 50.0009 + 30 / GeoMath.metresPerDegreeLat();
        Snap s = index.snap(lat, 11.6007, 100);
        double total = EdgeGeometry.sphericalLength(g, 0);
        double ab = GeoMath.haversine(50.0, 11.6, 50.0009, 11.6);
        double bc = GeoMath.haversine(50.0009, 11.6, 50.0009, 11.6014);
        assertThat(s.fraction()).isCloseTo((ab + bc / 2) / total, within(1e-6));
        assertThat(s.distanceM()).isCloseTo(30, within(1e-6));
        assertThat(s.lat()).isCloseTo(50.0009, within(1e-12));
        assertThat(s.lon()).isCloseTo(11.6007, within(1e-9));
    }

    @Test
    void snapBeyondTheEndClampsToTheEndNode() {
        Graph g = polylineEdge();
        Snap s = new LocationIndex(g).snap(50.0, 11.6100, 1000);
        assertThat(s.fraction()).isEqualTo(1.0);
        assertThat(s.lat()).isEqualTo(50.0);
        assertThat(s.lon()).isEqualTo(11.6042);
    }

    @Test
    void nearestNodeEqualsBruteForce() {
        Random rnd = new Random(45);
        Graph g = RandomGraphs.random(7, 400, 1);
        for (double cell : CELLS) {
            LocationIndex index = new LocationIndex(g, cell);
            for (int q = 0; q < 400; q++) {
                double[] p = randomPoint(rnd);
                double kx = GeoMath.metresPerDegreeLon(p[0]);
                double ky = GeoMath.metresPerDegreeLat();
                int best = -1;
                double bestD = Double.POSITIVE_INFINITY;
                for (int n = 0; n < g.nodeCount(); n++) {
                    double d = Math.hypot((g.lon(n) - p[1]) * kx, (g.lat(n) - p[0]) * ky);
                    if (d < bestD) {
                        bestD = d;
                        best = n;
                    }
                }
                assertThat(index.nearestNode(p[0], p[1])).isEqualTo(best);
                int within = index.nearestNode(p[0], p[1], 100);
                assertThat(within).isEqualTo(bestD <= 100 ? best : -1);
            }
        }
    }

    @Test
    void circleQueryEqualsBruteForce() {
        Random rnd = new Random(46);
        for (long seed = 1; seed <= 3; seed++) {
            Graph g = RandomGraphs.random(seed + 10, 250, 1.5);
            for (double cell : CELLS) {
                LocationIndex index = new LocationIndex(g, cell);
                int nonEmpty = 0;
                for (int q = 0; q < 300; q++) {
                    double[] p = randomPoint(rnd);
                    double radius = 5 + 400 * rnd.nextDouble();
                    IntList want = new IntList();
                    for (int e = 0; e < g.edgeCount(); e++) {
                        if (bruteDistance(g, e, p[0], p[1]) <= radius) {
                            want.add(e);
                        }
                    }
                    int[] got = index.edgesCrossingCircle(p[0], p[1], radius);
                    assertThat(got).as("circle %s m at %s,%s", radius, p[0], p[1]).containsExactly(want.toArray());
                    nonEmpty += got.length > 0 ? 1 : 0;
                }
                assertThat(nonEmpty).isGreaterThan(50);
            }
        }
    }

    @Test
    void circleThroughMiddleOfLongSegmentFindsIt() {
        // one straight 5 km edge; the circle touches only its middle, far from both nodes
        GraphBuilder b = new GraphBuilder();
        int a = b.addNode(49.95, 11.55, Float.NaN, NodeKind.ROAD);
        int c = b.addNode(49.99, 11.60, Float.NaN, NodeKind.ROAD);
        b.addNode(49.95, 11.60, Float.NaN, NodeKind.ROAD);
        b.addEdge(a, c, new EdgeAttributes(), null);
        Graph g = b.build();
        LocationIndex index = new LocationIndex(g, 50);
        double[] mid = EdgeGeometry.pointAt(g, 0, 0.5);
        assertThat(index.edgesCrossingCircle(mid[0] + 0.0002, mid[1], 30)).containsExactly(0);
        assertThat(index.edgesCrossingCircle(mid[0] + 0.002, mid[1], 30)).isEmpty();
        assertThat(index.snap(mid[0] + 0.0002, mid[1], 30).edge()).isZero();
    }

    /** Reference box test: an end point inside, or a crossing of one of the four sides. */
    private static boolean bruteHitsBox(Graph g, int e, BBox box) {
        for (int i = 0; i < g.pointCount(e); i++) {
            if (box.contains(g.pointLat(e, i), g.pointLon(e, i))) {
                return true;
            }
        }
        double[][] corners = {{box.minLon(), box.minLat()}, {box.maxLon(), box.minLat()},
            {box.maxLon(), box.maxLat()}, {box.minLon(), box.maxLat()}};
        for (int i = 0; i + 1 < g.pointCount(e); i++) {
            for (int k = 0; k < 4; k++) {
                double[] p = corners[k];
                double[] q = corners[(k + 1) % 4];
                if (segmentsCross(g.pointLon(e, i), g.pointLat(e, i), g.pointLon(e, i + 1), g.pointLat(e, i + 1),
                        p[0], p[1], q[0], q[1])) {
                    return true;
                }
            }
        }
        return false;
    }

    private static boolean segmentsCross(double ax, double ay, double bx, double by, double cx, double cy,
                                         double dx, double dy) {
        double d1 = cross(cx, cy, dx, dy, ax, ay);
        double d2 = cross(cx, cy, dx, dy, bx, by);
        double d3 = cross(ax, ay, bx, by, cx, cy);
        double d4 = cross(ax, ay, bx, by, dx, dy);
        return (d1 > 0) != (d2 > 0) && (d3 > 0) != (d4 > 0);
    }

    private static double cross(double ax, double ay, double bx, double by, double px, double py) {
        return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
    }

    @Test
    void boxQueryEqualsBruteForce() {
        Random rnd = new Random(47);
        Graph g = RandomGraphs.random(20, 400, 1.5);
        for (double cell : CELLS) {
            LocationIndex index = new LocationIndex(g, cell);
            for (int q = 0; q < 300; q++) {
                double[] p = randomPoint(rnd);
                double w = 0.03 * rnd.nextDouble();
                double h = 0.02 * rnd.nextDouble();
                BBox box = new BBox(p[1], p[0], p[1] + w, p[0] + h);
                IntList want = new IntList();
                for (int e = 0; e < g.edgeCount(); e++) {
                    if (bruteHitsBox(g, e, box)) {
                        want.add(e);
                    }
                }
                IntList got = new IntList();
                index.edgesInBox(box, got::add);
                assertThat(got.toArray()).as("box %s", box).containsExactly(want.toArray());
            }
            IntList all = new IntList();
            index.edgesInBox(new BBox(11, 49, 12, 51), all::add);
            assertThat(all.size()).isEqualTo(g.edgeCount());
        }
    }

    @Test
    void graphWithoutEdgesAnswersNothing() {
        GraphBuilder b = new GraphBuilder();
        b.addNode(50, 11.6, Float.NaN, NodeKind.ROAD);
        LocationIndex index = new LocationIndex(b.build());
        assertThat(index.snap(50, 11.6)).isNull();
        assertThat(index.nearestNode(50.1, 11.7)).isZero();
        assertThat(index.edgesCrossingCircle(50, 11.6, 1000)).isEmpty();
        LocationIndex empty = new LocationIndex(new GraphBuilder().build());
        assertThat(empty.snap(50, 11.6)).isNull();
        assertThat(empty.nearestNode(50, 11.6)).isEqualTo(-1);
    }

    @Test
    void queriesFromManyThreadsGiveTheSequentialAnswers() throws Exception {
        Graph g = RandomGraphs.random(30, 2000, 1.5);
        LocationIndex index = new LocationIndex(g);
        Random rnd = new Random(48);
        double[][] points = new double[2000][];
        for (int i = 0; i < points.length; i++) {
            points[i] = randomPoint(rnd);
        }
        String expected = answers(index, points, 0, points.length);
        ExecutorService pool = Executors.newFixedThreadPool(4);
        try {
            List<Future<String>> parts = new ArrayList<>();
            for (int t = 0; t < 4; t++) {
                parts.add(pool.submit(() -> answers(index, points, 0, points.length)));
            }
            for (Future<String> f : parts) {
                assertThat(f.get()).isEqualTo(expected);
            }
        } finally {
            pool.shutdown();
        }
    }

    private static String answers(LocationIndex index, double[][] points, int from, int to) {
        StringBuilder sb = new StringBuilder();
        for (int i = from; i < to; i++) {
            Snap s = index.snap(points[i][0], points[i][1]);
            sb.append(s.edge()).append(':').append(s.fraction()).append(':')
                    .append(Arrays.toString(index.edgesCrossingCircle(points[i][0], points[i][1], 80))).append(';');
        }
        return sb.toString();
    }
}
