package org.robustroute.graph.index;

import org.robustroute.graph.GeoMath;
import org.robustroute.graph.Graph;

/** Equirectangular projection centred on a query point: x east, y north, metres. */
final class Projection {
    final double lat0;
    final double lon0;
    final double kx;
    final double ky = GeoMath.metresPerDegreeLat();

    Projection(double lat, double lon) {
        this.lat0 = lat;
        this.lon0 = lon;
        this.kx = GeoMath.metresPerDegreeLon(lat);
    }

    double x(double lon) {
        return (lon - lon0) * kx;
    }

    double y(double lat) {
        return (lat - lat0) * ky;
    }

    /**
     * @param out receives the index of the nearest segment and the position on it (0..1)
     * @return the distance from the centre to the polyline, metres
     */
    double nearestOnEdge(Graph g, int e, double[] out) {
        int pc = g.pointCount(e);
        double ax = x(g.pointLon(e, 0));
        double ay = y(g.pointLat(e, 0));
        double best = Double.POSITIVE_INFINITY;
        for (int i = 1; i < pc; i++) {
            double bx = x(g.pointLon(e, i));
            double by = y(g.pointLat(e, i));
            double dx = bx - ax;
            double dy = by - ay;
            double len2 = dx * dx + dy * dy;
            double t = len2 > 0 ? Math.max(0, Math.min(1, -(ax * dx + ay * dy) / len2)) : 0;
            double d = Math.hypot(ax + t * dx, ay + t * dy);
            if (d < best) {
                best = d;
                out[0] = i - 1;
                out[1] = t;
            }
            ax = bx;
            ay = by;
        }
        return best;
    }
}
