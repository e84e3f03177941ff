package org.robustroute.terrain;

/**
 * Visits every pixel a straight segment touches (Amanatides-Woo traversal). Where the segment passes exactly
 * through a pixel corner, both side pixels are visited too, so it cannot slip between two diagonal pixels.
 * Coordinates are in pixel units where pixel (c, r) covers [c, c + 1) x [r, r + 1).
 */
final class Supercover {
    /** Receives the pixels in order from the start; returns false to stop the walk. */
    @FunctionalInterface
    interface PixelVisitor {
        boolean visit(int col, int row);
    }

    private Supercover() {
    }

    /**
     * Walks from (x, y) to (ex, ey).
     *
     * @return false when the visitor stopped the walk, true otherwise
     */
    static boolean walk(double x, double y, double ex, double ey, PixelVisitor visitor) {
        int cx = (int) Math.floor(x);
        int cy = (int) Math.floor(y);
        int endX = (int) Math.floor(ex);
        int endY = (int) Math.floor(ey);
        double dx = ex - x;
        double dy = ey - y;
        int stepX = dx > 0 ? 1 : -1;
        int stepY = dy > 0 ? 1 : -1;
        double tDeltaX = dx != 0 ? 1 / Math.abs(dx) : Double.POSITIVE_INFINITY;
        double tDeltaY = dy != 0 ? 1 / Math.abs(dy) : Double.POSITIVE_INFINITY;
        // segment parameter t in [0, 1] at which the next column and the next row boundary are crossed
        double tMaxX = dx > 0 ? (cx + 1 - x) / dx : dx < 0 ? (x - cx) / -dx : Double.POSITIVE_INFINITY;
        double tMaxY = dy > 0 ? (cy + 1 - y) / dy : dy < 0 ? (y - cy) / -dy : Double.POSITIVE_INFINITY;
        int guard = Math.abs(endX - cx) + Math.abs(endY - cy) + 4;
        while (true) {
            if (!visitor.visit(cx, cy)) {
                return false;
            }
            if ((cx == endX && cy == endY) || guard-- <= 0) {
                return true;
            }
            double diff = tMaxX - tMaxY;
            if (Math.abs(diff) < 1e-12) {
                if (tMaxX > 1) {
                    return true;
                }
                if (!visitor.visit(cx + stepX, cy) || !visitor.visit(cx, cy + stepY)) {
                    return false;
                }
                cx += stepX;
                cy += stepY;
                tMaxX += tDeltaX;
                tMaxY += tDeltaY;
            } else if (diff < 0) {
                if (tMaxX > 1) {
                    return true;
                }
                cx += stepX;
                tMaxX += tDeltaX;
            } else {
                if (tMaxY > 1) {
                    return true;
                }
                cy += stepY;
                tMaxY += tDeltaY;
            }
        }
    }
}
