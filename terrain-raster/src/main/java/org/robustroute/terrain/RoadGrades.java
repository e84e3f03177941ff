package org.robustroute.terrain;

import java.util.Arrays;
import org.robustroute.graph.EdgeFlags;
import org.robustroute.graph.GeoMath;
import org.robustroute.graph.Graph;

/**
 * Road heights and grades from the DEM (MODELS.md section 3), apart from the terrain-edge code.
 * <ul>
 *   <li><b>The window</b> is {@code road_grade_window_m}, but never shorter than
 *   {@code road_grade_window_min_dem_pixels} times the DEM's largest pixel side: a DEM cannot resolve a grade over
 *   less than its pixel. Measured on North Bayreuth (SRTM3, pixels 60 m x 93 m): with a 50 m window, 1.19 % of the
 *   road length read over 25 % (tracks at 30 %, a tertiary road at 26 %: a 50 m window catches the steepest corner
 *   of one bilinear cell); with the window at one pixel side (93 m), 0.1 %.</li>
 *   <li><b>An ordinary road edge</b> is sampled along its geometry every half of min(smallest pixel side, window),
 *   at least every metre, every shape point included. Its grade is the largest sustained grade: of all rises over
 *   the window along the edge (windows starting or ending at a sample), the one with the largest magnitude,
 *   divided by the window. Why not the net rise between the end nodes: a road over a hill and down again has a
 *   net rise of 0, and a grade read over a few metres of DEM is its noise, not a slope the vehicle must hold.</li>
 *   <li><b>An edge shorter than the window</b> takes the one window centred on it: its chord is extended straight
 *   on beyond both ends by half the missing length (all of it beyond one end when the other end touches a bridge
 *   or tunnel, whose DEM is the valley or the hill; no extension when both do: then the net rise). So a road cut
 *   into short pieces reads about the grades the same road reads as one edge.</li>
 *   <li><b>A bridge or a tunnel</b> takes the straight line between the ends of its structure: a node whose every
 *   edge is a bridge (or every edge a tunnel) and that has two neighbours is inside the structure; such nodes
 *   get the height of the straight line between the structure's end nodes (by distance along it) instead of the
 *   DEM, which under a bridge is the valley and above a tunnel the hill. Every structure edge then takes its net
 *   rise. A junction on a bridge ends the structure there and keeps its DEM height.</li>
 *   <li><b>OSM {@code incline}</b> wins where tagged: the import stores it as the road edge's grade, and an edge
 *   that has a grade already keeps it.</li>
 * </ul>
 * Not thread-safe (one edge-list buffer per instance): one instance per thread.
 */
final class RoadGrades {
    private final Graph roads;
    private final ElevationSource dem;
    private final double stepM;
    private final double windowM;
    /** a node's edge ids; each use finishes its loop before the next one fills it */
    private final int[] buf;

    /**
     * @param windowM        the sustained-grade window ({@code road_grade_window_m}), metres
     * @param minWindowPixels the shortest window in DEM pixels ({@code road_grade_window_min_dem_pixels})
     */
    RoadGrades(Graph roads, ElevationSource dem, double windowM, double minWindowPixels) {
        this.roads = roads;
        this.dem = dem;
        this.windowM = Math.max(windowM, minWindowPixels * SegmentValidator.maxPixelM(dem));
        this.stepM = Math.max(1, Math.min(SegmentValidator.minPixelM(dem), this.windowM) / 2);
        this.buf = new int[roads.maxDegree()];
    }

    /** @return the window the grades are read over, metres: the configured one, widened to the DEM's pixel */
    double windowM() {
        return windowM;
    }

    /**
     * @return the height of every road node, metres: the DEM's, except inside a bridge or tunnel, where it is the
     * straight line between the structure's ends; NaN where the DEM has no data
     */
    float[] nodeHeights() {
        int n = roads.nodeCount();
        float[] z = new float[n];
        for (int i = 0; i < n; i++) {
            z[i] = roads.isNode(i) ? (float) dem.elevation(roads.lon(i), roads.lat(i)) : Float.NaN;
        }
        boolean[] done = new boolean[n];
        for (int i = 0; i < n; i++) {
            if (!roads.isNode(i)) {
                continue;
            }
            int mask = innerMask(i);
            if (mask != 0 && !done[i]) {
                levelStructure(i, mask, z, done);
            }
        }
        return z;
    }

    /**
     * @param z the node heights of {@link #nodeHeights()}
     * @return the signed grade of the road edge (rise over run, positive uphill along the edge): its tagged
     * {@code incline} where it has one, else from the DEM; NaN where the DEM has no data
     */
    float grade(int e, float[] z) {
        float tagged = roads.grade(e);
        if (!Float.isNaN(tagged)) {
            return tagged;
        }
        if ((roads.flags(e) & (EdgeFlags.BRIDGE | EdgeFlags.TUNNEL)) != 0) {
            float zs = z[roads.source(e)];
            float zt = z[roads.target(e)];
            double len = roads.length(e);
            return Float.isFinite(zs) && Float.isFinite(zt) && len > 0 ? (float) ((zt - zs) / len) : Float.NaN;
        }
        return sustainedGrade(e);
    }

    // ---------------------------------------------------------------- structures

    /** @return BRIDGE or TUNNEL when every edge at the node has that flag and the node has two neighbours, else 0 */
    private int innerMask(int node) {
        int common = EdgeFlags.BRIDGE | EdgeFlags.TUNNEL;
        for (int i = 0, k = roads.outEdges(node, buf); i < k; i++) {
            common &= roads.flags(buf[i]);
        }
        for (int i = 0, k = roads.inEdges(node, buf); i < k; i++) {
            common &= roads.flags(buf[i]);
        }
        if (common == 0) {
            return 0;
        }
        int[] nb = neighbours(node);
        return nb.length == 2 ? (Integer.lowestOneBit(common)) : 0;
    }

    /** @return the distinct nodes joined to the node by an edge either way */
    private int[] neighbours(int node) {
        int[] out = new int[4];
        int k = 0;
        for (int i = 0, m = roads.outEdges(node, buf); i < m; i++) {
            k = addDistinct(out, k, roads.target(buf[i]));
            if (k > 3) {
                return Arrays.copyOf(out, k);
            }
        }
        for (int i = 0, m = roads.inEdges(node, buf); i < m; i++) {
            k = addDistinct(out, k, roads.source(buf[i]));
            if (k > 3) {
                return Arrays.copyOf(out, k);
            }
        }
        return Arrays.copyOf(out, k);
    }

    private static int addDistinct(int[] a, int k, int v) {
        for (int i = 0; i < k; i++) {
            if (a[i] == v) {
                return k;
            }
        }
        a[k] = v;
        return k + 1;
    }

    /** Finds the chain of inner nodes through {@code start} and puts them on the line between its two ends. */
    private void levelStructure(int start, int mask, float[] z, boolean[] done) {
        int[] nb = neighbours(start);
        int[] back = walk(start, nb[0], mask);
        int[] ahead = walk(start, nb[1], mask);
        if (back == null || ahead == null) {
            done[start] = true;   // a ring of structure edges has no ends: keep the DEM
            return;
        }
        // the chain from one end to the other: back reversed, start, ahead
        int len = back.length + 1 + ahead.length;
        int[] chain = new int[len];
        for (int i = 0; i < back.length; i++) {
            chain[i] = back[back.length - 1 - i];
        }
        chain[back.length] = start;
        System.arraycopy(ahead, 0, chain, back.length + 1, ahead.length);
        double[] at = new double[len];
        for (int i = 1; i < len; i++) {
            at[i] = at[i - 1] + lengthBetween(chain[i - 1], chain[i]);
        }
        float z0 = z[chain[0]];
        float z1 = z[chain[len - 1]];
        double total = at[len - 1];
        for (int i = 1; i < len - 1; i++) {
            done[chain[i]] = true;
            if (Float.isFinite(z0) && Float.isFinite(z1) && total > 0) {
                z[chain[i]] = (float) (z0 + (z1 - z0) * at[i] / total);
            }
        }
    }

    /**
     * @return the nodes from {@code next} on, away from {@code from}, up to and including the first node that is
     * not inside the structure; null when the walk comes back to {@code from} (a ring)
     */
    private int[] walk(int from, int next, int mask) {
        int[] out = new int[8];
        int k = 0;
        int prev = from;
        int at = next;
        while (true) {
            if (at == from) {
                return null;
            }
            if (k == out.length) {
                out = Arrays.copyOf(out, 2 * k);
            }
            out[k++] = at;
            if (innerMask(at) != mask) {
                return Arrays.copyOf(out, k);
            }
            int[] nb = neighbours(at);
            int step = nb[0] == prev ? nb[1] : nb[0];
            prev = at;
            at = step;
        }
    }

    private double lengthBetween(int a, int b) {
        int e = roads.findEdge(a, b);
        if (e < 0) {
            e = roads.findEdge(b, a);
        }
        return e < 0 ? GeoMath.haversine(roads.lat(a), roads.lon(a), roads.lat(b), roads.lon(b)) : roads.length(e);
    }

    /** @return true when a bridge or tunnel edge starts or ends at the node */
    private boolean touchesStructure(int node) {
        int mask = EdgeFlags.BRIDGE | EdgeFlags.TUNNEL;
        for (int i = 0, k = roads.outEdges(node, buf); i < k; i++) {
            if ((roads.flags(buf[i]) & mask) != 0) {
                return true;
            }
        }
        for (int i = 0, k = roads.inEdges(node, buf); i < k; i++) {
            if ((roads.flags(buf[i]) & mask) != 0) {
                return true;
            }
        }
        return false;
    }

    // ---------------------------------------------------------------- sustained grade

    private float sustainedGrade(int e) {
        int n = roads.pointCount(e);
        double[] s = new double[16];
        double[] z = new double[16];
        int k = 0;
        double run = 0;
        for (int i = 0; i < n; i++) {
            double la = roads.pointLat(e, i);
            double lo = roads.pointLon(e, i);
            if (i == 0) {
                s[0] = 0;
                z[0] = dem.elevation(lo, la);
                k = 1;
                continue;
            }
            double la0 = roads.pointLat(e, i - 1);
            double lo0 = roads.pointLon(e, i - 1);
            double seg = GeoMath.haversine(la0, lo0, la, lo);
            int parts = Math.max(1, (int) Math.ceil(seg / stepM));
            for (int p = 1; p <= parts; p++) {
                double f = (double) p / parts;
                if (k == s.length) {
                    s = Arrays.copyOf(s, 2 * k);
                    z = Arrays.copyOf(z, 2 * k);
                }
                s[k] = run + f * seg;
                z[k] = dem.elevation(lo0 + f * (lo - lo0), la0 + f * (la - la0));
                k++;
            }
            run += seg;
        }
        // samples off the DEM are left out: the grade is read over the part of the road the DEM covers
        int m = 0;
        for (int i = 0; i < k; i++) {
            if (!Double.isNaN(z[i])) {
                s[m] = s[i];
                z[m] = z[i];
                m++;
            }
        }
        if (m < 2) {
            return Float.NaN;
        }
        if (m < k) {
            for (int i = m - 1; i >= 0; i--) {
                s[i] -= s[0];
            }
            run = s[m - 1];
            k = m;
            if (run < windowM) {
                return run > 0 ? (float) ((z[k - 1] - z[0]) / run) : Float.NaN;
            }
        }
        if (!(run > 0)) {
            return Float.NaN;
        }
        if (run < windowM) {
            return shortGrade(e, z[0], z[k - 1], run);
        }
        double best = 0;
        for (int i = 0; i < k; i++) {
            if (s[i] + windowM <= run) {
                best = steeper(best, (heightAt(s, z, k, s[i] + windowM) - z[i]) / windowM);
            }
            if (s[i] - windowM >= 0) {
                best = steeper(best, (z[i] - heightAt(s, z, k, s[i] - windowM)) / windowM);
            }
        }
        return (float) best;
    }

    private static double steeper(double a, double b) {
        return Math.abs(b) > Math.abs(a) ? b : a;
    }

    /** @return the height at distance {@code at} along the samples, linearly between them */
    private static double heightAt(double[] s, double[] z, int k, double at) {
        int i = Arrays.binarySearch(s, 0, k, at);
        if (i >= 0) {
            return z[i];
        }
        int hi = -i - 1;
        if (hi <= 0) {
            return z[0];
        }
        if (hi >= k) {
            return z[k - 1];
        }
        double f = (at - s[hi - 1]) / (s[hi] - s[hi - 1]);
        return z[hi - 1] + f * (z[hi] - z[hi - 1]);
    }

    /** The window centred on an edge shorter than it, laid along the edge's end segments extended straight on. */
    private float shortGrade(int e, double zStart, double zEnd, double run) {
        boolean freeStart = !touchesStructure(roads.source(e));
        boolean freeEnd = !touchesStructure(roads.target(e));
        double missing = windowM - run;
        double before = freeStart ? (freeEnd ? missing / 2 : missing) : 0;
        double after = freeEnd ? missing - before : 0;
        int last = roads.pointCount(e) - 1;
        double z0 = before > 0 ? extended(e, 0, 1, before) : zStart;
        double z1 = after > 0 ? extended(e, last, last - 1, after) : zEnd;
        if (Double.isNaN(z0) || Double.isNaN(z1)) {
            // the extension runs off the DEM: the edge's own net rise
            return (float) ((zEnd - zStart) / run);
        }
        return (float) ((z1 - z0) / (run + before + after));
    }

    /** @return the DEM height {@code metres} beyond shape point {@code end}, away from shape point {@code inner} */
    private double extended(int e, int end, int inner, double metres) {
        double la = roads.pointLat(e, end);
        double lo = roads.pointLon(e, end);
        double dLa = la - roads.pointLat(e, inner);
        double dLo = lo - roads.pointLon(e, inner);
        double seg = GeoMath.haversine(la - dLa, lo - dLo, la, lo);
        if (!(seg > 0)) {
            return Double.NaN;
        }
        double f = metres / seg;
        return dem.elevation(lo + f * dLo, la + f * dLa);
    }
}
