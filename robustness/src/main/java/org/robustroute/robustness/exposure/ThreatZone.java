package org.robustroute.robustness.exposure;

import java.util.List;

/**
 * A threat area: a polygon (outer ring and holes, each closed or not) that is either no-go (infinite cost) or a
 * penalty zone (extra seconds for every second inside).
 *
 * @param rings        rings as {lats, lons} arrays, degrees; the first is the outer ring
 * @param penaltySPerS penalty zones: extra seconds per second spent inside
 */
public record ThreatZone(String name, Mode mode, double penaltySPerS, List<double[][]> rings) {

    /** What the zone does to edges. */
    public enum Mode { NO_GO, PENALTY }

    public ThreatZone {
        rings = List.copyOf(rings);
    }

    /** @return {minLat, minLon, maxLat, maxLon} of the outer ring */
    public double[] bounds() {
        double[][] r = rings.get(0);
        double[] b = {Double.MAX_VALUE, Double.MAX_VALUE, -Double.MAX_VALUE, -Double.MAX_VALUE};
        for (int i = 0; i < r[0].length; i++) {
            b[0] = Math.min(b[0], r[0][i]);
            b[1] = Math.min(b[1], r[1][i]);
            b[2] = Math.max(b[2], r[0][i]);
            b[3] = Math.max(b[3], r[1][i]);
        }
        return b;
    }

    /** @return true when the point lies inside the outer ring and outside every hole (even-odd rule) */
    public boolean contains(double lat, double lon) {
        boolean inside = false;
        for (double[][] ring : rings) {
            double[] la = ring[0];
            double[] lo = ring[1];
            int n = la.length;
            for (int i = 0, j = n - 1; i < n; j = i++) {
                if ((la[i] > lat) != (la[j] > lat)
                        && lon < (lo[j] - lo[i]) * (lat - la[i]) / (la[j] - la[i]) + lo[i]) {
                    inside = !inside;
                }
            }
        }
        return inside;
    }

    /** @return true when the segment crosses a ring or an end lies inside */
    public boolean touches(double lat1, double lon1, double lat2, double lon2) {
        if (contains(lat1, lon1) || contains(lat2, lon2)) {
            return true;
        }
        for (double[][] ring : rings) {
            double[] la = ring[0];
            double[] lo = ring[1];
            int n = la.length;
            for (int i = 0, j = n - 1; i < n; j = i++) {
                if (intersects(lat1, lon1, lat2, lon2, la[j], lo[j], la[i], lo[i])) {
                    return true;
                }
            }
        }
        return false;
    }

    private static boolean intersects(double ay, double ax, double by, double bx, double cy, double cx, double dy,
                                      double dx) {
        double d1 = cross(cx, cy, dx, dy, ax, ay);
        double d2 = cross(cx, cy, dx, dy, bx, by);
        double d3 = cross(ax, ay, bx, by, cx, cy);
        double d4 = cross(ax, ay, bx, by, dx, dy);
        return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0;
    }

    private static double cross(double ax, double ay, double bx, double by, double px, double py) {
        return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
    }
}
