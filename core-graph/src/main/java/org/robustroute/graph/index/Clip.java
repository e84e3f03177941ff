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

    /** Receives a grid cell by column and row. */
    interface CellVisitor {
        void accept(int ix, int iy);
    }

    /**
     * Calls back, row by row from {@code cy0} and column by column from {@code cx0}, the cells of the range whose
     * box {@code [ix - 1e-9, ix + 1 + 1e-9] x [iy - 1e-9, iy + 1 + 1e-9]} the segment (x0,y0)-(x1,y1) hits: the
     * cells {@link #segmentHitsBox} accepts on each box, as the same comparisons of the same quotients decide,
     * but each column's and row's boundary quotients are computed once rather than once per cell.
     */
    static void forEachHitCell(double x0, double y0, double x1, double y1, int cx0, int cx1, int cy0, int cy1,
                               CellVisitor cell) {
        double dx = x1 - x0;
        double dy = y1 - y0;
        int cols = cx1 - cx0 + 1;
        boolean[] colOk = new boolean[cols];
        double[] colT0 = new double[cols];
        double[] colT1 = new double[cols];
        double[] t = new double[2];
        for (int k = 0; k < cols; k++) {
            int ix = cx0 + k;
            t[0] = 0;
            t[1] = 1;
            colOk[k] = clip(-dx, x0 - (ix - 1e-9), t) && clip(dx, ix + 1 + 1e-9 - x0, t);
            colT0[k] = t[0];
            colT1[k] = t[1];
        }
        for (int iy = cy0; iy <= cy1; iy++) {
            double qLow = y0 - (iy - 1e-9);
            double qHigh = iy + 1 + 1e-9 - y0;
            double rLow = qLow / -dy;
            double rHigh = qHigh / dy;
            for (int k = 0; k < cols; k++) {
                if (!colOk[k]) {
                    continue;
                }
                t[0] = colT0[k];
                t[1] = colT1[k];
                if (clip(-dy, qLow, rLow, t) && clip(dy, qHigh, rHigh, t)) {
                    cell.accept(cx0 + k, iy);
                }
            }
        }
    }

    /** {@link #clip(double, double, double[])} with the quotient {@code r = q / p} given. */
    private static boolean clip(double p, double q, double r, double[] t) {
        if (p == 0) {
            return q >= 0;
        }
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

    /** One Liang-Barsky boundary: keeps the part of the parameter range where p * t <= q. */
    private static boolean clip(double p, double q, double[] t) {
        return p == 0 ? q >= 0 : clip(p, q, q / p, t);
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
