package org.robustroute.app.export;

import org.robustroute.graph.EdgeGeometry;
import org.robustroute.graph.GeoMath;
import org.robustroute.graph.Graph;
import org.robustroute.graph.routing.EdgePath;
import org.robustroute.graph.util.DoubleList;

/**
 * The points of a route's polyline (the same as {@link EdgePath#polyline()}) with an elevation for each, metres:
 * interpolated by length along the edge between its two end nodes' elevations, NaN where either is unknown.
 */
final class RoutePoints {
    final double[] lat;
    final double[] lon;
    final double[] ele;

    private RoutePoints(double[] lat, double[] lon, double[] ele) {
        this.lat = lat;
        this.lon = lon;
        this.ele = ele;
    }

    static RoutePoints of(EdgePath path) {
        Graph g = path.graph();
        DoubleList lats = new DoubleList();
        DoubleList lons = new DoubleList();
        DoubleList fractions = new DoubleList();
        DoubleList eles = new DoubleList();
        for (EdgePath.Segment s : path.segments()) {
            boolean skipFirst = lats.size() > 0;
            int before = lats.size();
            EdgeGeometry.appendPart(g, s.edge(), s.from(), s.to(), skipFirst, lats, lons);
            fractions.clear();
            fractionsOfPart(g, s.edge(), s.from(), s.to(), skipFirst, fractions);
            if (fractions.size() != lats.size() - before) {
                throw new IllegalStateException("edge " + s.edge() + ": " + fractions.size() + " fractions for "
                        + (lats.size() - before) + " points");
            }
            double e0 = g.elevation(g.source(s.edge()));
            double e1 = g.elevation(g.target(s.edge()));
            for (int i = 0; i < fractions.size(); i++) {
                eles.add(Double.isNaN(e0) || Double.isNaN(e1) ? Double.NaN : e0 + fractions.get(i) * (e1 - e0));
            }
        }
        return new RoutePoints(lats.toArray(), lons.toArray(), eles.toArray());
    }

    /** The length fractions of the points {@link EdgeGeometry#appendPart} appends, in the same order. */
    private static void fractionsOfPart(Graph g, int edge, double from, double to, boolean skipFirst,
                                        DoubleList out) {
        int n = g.pointCount(edge);
        double total = EdgeGeometry.sphericalLength(g, edge);
        double[] run = new double[n];
        for (int i = 1; i < n; i++) {
            run[i] = run[i - 1] + GeoMath.haversine(g.pointLat(edge, i - 1), g.pointLon(edge, i - 1),
                    g.pointLat(edge, i), g.pointLon(edge, i));
        }
        if (from <= 0 && to >= 1) {
            for (int i = skipFirst ? 1 : 0; i < n; i++) {
                out.add(total > 0 ? run[i] / total : (double) i / (n - 1));
            }
            return;
        }
        if (!skipFirst) {
            out.add(from);
        }
        double a = from * total;
        double b = to * total;
        for (int i = 1; i < n - 1; i++) {
            if (run[i] > a && run[i] < b) {
                out.add(run[i] / total);
            }
        }
        out.add(to);
    }
}
