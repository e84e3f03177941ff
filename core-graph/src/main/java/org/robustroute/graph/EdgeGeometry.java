package org.robustroute.graph;

import org.robustroute.graph.util.DoubleList;

/**
 * Positions along an edge's polyline as fractions of its length (0 = source node, 1 = target node). Fractions are
 * measured with great-circle segment lengths, which within one edge are proportional to the geodesic ones to far
 * better than a millimetre.
 */
public final class EdgeGeometry {
    private EdgeGeometry() {
    }

    /** @return the polyline length of the edge on the sphere, metres */
    public static double sphericalLength(Graph g, int edge) {
        double total = 0;
        int n = g.pointCount(edge);
        for (int i = 1; i < n; i++) {
            total += GeoMath.haversine(g.pointLat(edge, i - 1), g.pointLon(edge, i - 1), g.pointLat(edge, i),
                    g.pointLon(edge, i));
        }
        return total;
    }

    /** @return {lat, lon} of the point at the fraction of the edge's length, degrees */
    public static double[] pointAt(Graph g, int edge, double fraction) {
        int n = g.pointCount(edge);
        double total = sphericalLength(g, edge);
        double want = Math.max(0, Math.min(1, fraction)) * total;
        double run = 0;
        for (int i = 1; i < n; i++) {
            double la0 = g.pointLat(edge, i - 1);
            double lo0 = g.pointLon(edge, i - 1);
            double la1 = g.pointLat(edge, i);
            double lo1 = g.pointLon(edge, i);
            double seg = GeoMath.haversine(la0, lo0, la1, lo1);
            if (run + seg >= want && seg > 0) {
                double t = (want - run) / seg;
                return new double[]{la0 + t * (la1 - la0), lo0 + t * (lo1 - lo0)};
            }
            run += seg;
        }
        return new double[]{g.pointLat(edge, n - 1), g.pointLon(edge, n - 1)};
    }

    /**
     * Appends the part of the edge's polyline between two fractions to the lists, in edge direction.
     *
     * @param skipFirst true to leave out the first point (when it repeats the previous edge's last point)
     */
    public static void appendPart(Graph g, int edge, double from, double to, boolean skipFirst, DoubleList lats,
                                  DoubleList lons) {
        if (from <= 0 && to >= 1) {
            for (int i = skipFirst ? 1 : 0; i < g.pointCount(edge); i++) {
                lats.add(g.pointLat(edge, i));
                lons.add(g.pointLon(edge, i));
            }
            return;
        }
        double total = sphericalLength(g, edge);
        double a = from * total;
        double b = to * total;
        double[] start = pointAt(g, edge, from);
        if (!skipFirst) {
            lats.add(start[0]);
            lons.add(start[1]);
        }
        double run = 0;
        int n = g.pointCount(edge);
        for (int i = 1; i < n - 1; i++) {
            run += GeoMath.haversine(g.pointLat(edge, i - 1), g.pointLon(edge, i - 1), g.pointLat(edge, i),
                    g.pointLon(edge, i));
            if (run > a && run < b) {
                lats.add(g.pointLat(edge, i));
                lons.add(g.pointLon(edge, i));
            }
        }
        double[] end = pointAt(g, edge, to);
        lats.add(end[0]);
        lons.add(end[1]);
    }
}
