package org.robustroute.robustness.sim;

import org.robustroute.graph.GeoMath;

/**
 * A local equirectangular projection around one point, in metres east ({@code x}) and north ({@code y}). Over the
 * few hundred metres a roadblock spans its distances differ from the geodesic ones by far less than a centimetre,
 * which is what the point-to-polyline and segment tests need.
 */
final class LocalPlane {
    private final double lat0;
    private final double lon0;
    private final double mx;
    private final double my;

    LocalPlane(double lat0, double lon0) {
        this.lat0 = lat0;
        this.lon0 = lon0;
        this.mx = GeoMath.metresPerDegreeLon(lat0);
        this.my = GeoMath.metresPerDegreeLat();
    }

    /** @return metres east of the origin */
    double x(double lon) {
        return (lon - lon0) * mx;
    }

    /** @return metres north of the origin */
    double y(double lat) {
        return (lat - lat0) * my;
    }

    /** @return degrees of latitude spanned by the distance, for bounding boxes */
    double latDegrees(double metres) {
        return metres / my;
    }

    /** @return degrees of longitude spanned by the distance at the origin's latitude, for bounding boxes */
    double lonDegrees(double metres) {
        return metres / mx;
    }

    /** @return the squared distance from the origin to the segment (ax, ay)-(bx, by), square metres */
    static double distanceSqToOrigin(double ax, double ay, double bx, double by) {
        double dx = bx - ax;
        double dy = by - ay;
        double len2 = dx * dx + dy * dy;
        double t = len2 == 0 ? 0 : Math.max(0, Math.min(1, -(ax * dx + ay * dy) / len2));
        double px = ax + t * dx;
        double py = ay + t * dy;
        return px * px + py * py;
    }

    /**
     * @return true when the closed segments p1-p2 and p3-p4 share a point (the study's eq. 2.9-2.10 with
     * orientation tests, so parallel and touching segments are handled too)
     */
    static boolean segmentsIntersect(double x1, double y1, double x2, double y2, double x3, double y3, double x4,
                                     double y4) {
        double d1 = cross(x3, y3, x4, y4, x1, y1);
        double d2 = cross(x3, y3, x4, y4, x2, y2);
        double d3 = cross(x1, y1, x2, y2, x3, y3);
        double d4 = cross(x1, y1, x2, y2, x4, y4);
        if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
            return true;
        }
        return d1 == 0 && onSegment(x3, y3, x4, y4, x1, y1)
                || d2 == 0 && onSegment(x3, y3, x4, y4, x2, y2)
                || d3 == 0 && onSegment(x1, y1, x2, y2, x3, y3)
                || d4 == 0 && onSegment(x1, y1, x2, y2, x4, y4);
    }

    private static double cross(double ax, double ay, double bx, double by, double px, double py) {
        return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
    }

    private static boolean onSegment(double ax, double ay, double bx, double by, double px, double py) {
        return Math.min(ax, bx) <= px && px <= Math.max(ax, bx) && Math.min(ay, by) <= py && py <= Math.max(ay, by);
    }

    /** @return true when the point lies inside the polygon (even-odd rule; vertices as parallel arrays) */
    static boolean insidePolygon(double[] xs, double[] ys, double px, double py) {
        boolean inside = false;
        for (int i = 0, j = xs.length - 1; i < xs.length; j = i++) {
            if ((ys[i] > py) != (ys[j] > py)
                    && px < (xs[j] - xs[i]) * (py - ys[i]) / (ys[j] - ys[i]) + xs[i]) {
                inside = !inside;
            }
        }
        return inside;
    }
}
