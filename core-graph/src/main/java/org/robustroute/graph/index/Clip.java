package org.robustroute.graph.index;

import org.robustroute.graph.BBox;
import org.robustroute.graph.Graph;

/** Exact tests of segments and polylines against axis-parallel boxes (Liang-Barsky clipping). */
final class Clip {
    private Clip() {
    }

    /** @return true when the segment (x0,y0)-(x1,y1) has at least one point in the closed box */
    static boolean segmentHitsBox(double x0, double y0, double x1, double y1, double minX, double minY,
                                  double maxX, double maxY) {
        double dx = x1 - x0;
        double dy = y1 - y0;
        double[] t = {0, 1};
        return clip(-dx, x0 - minX, t) && clip(dx, maxX - x0, t) && clip(-dy, y0 - minY, t)
                && clip(dy, maxY - y0, t);
    }

    /** One Liang-Barsky boundary: keeps the part of the parameter range where p * t <= q. */
    private static boolean clip(double p, double q, double[] t) {
        if (p == 0) {
            return q >= 0;
        }
        double r = q / p;
        if (p < 0) {
            if (r > t[1]) {
                return false;
            }
            t[0] = Math.max(t[0], r);
        } else {
            if (r < t[0]) {
                return false;
            }
            t[1] = Math.min(t[1], r);
        }
        return true;
    }

    /** @return true when a point or segment of the edge's polyline lies in the box (lon as x, lat as y) */
    static boolean polylineHitsBox(Graph g, int e, BBox box) {
        int pc = g.pointCount(e);
        double x0 = g.pointLon(e, 0);
        double y0 = g.pointLat(e, 0);
        if (pc == 1) {
            return box.contains(y0, x0);
        }
        for (int i = 1; i < pc; i++) {
            double x1 = g.pointLon(e, i);
            double y1 = g.pointLat(e, i);
            if (segmentHitsBox(x0, y0, x1, y1, box.minLon(), box.minLat(), box.maxLon(), box.maxLat())) {
                return true;
            }
            x0 = x1;
            y0 = y1;
        }
        return false;
    }
}
