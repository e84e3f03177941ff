package org.robustroute.app.gui.layer;

import java.awt.geom.Path2D;
import org.robustroute.app.gui.map.MapViewState;
import org.robustroute.graph.Graph;

/** Appends edge polylines to a Java2D path in screen coordinates. */
final class EdgePainter {
    private EdgePainter() {
    }

    /** Appends the whole polyline of the edge. */
    static void append(Path2D.Float path, Graph g, int edge, MapViewState s) {
        int n = g.pointCount(edge);
        path.moveTo(s.screenX(g.pointLon(edge, 0)), s.screenY(g.pointLat(edge, 0)));
        for (int i = 1; i < n; i++) {
            path.lineTo(s.screenX(g.pointLon(edge, i)), s.screenY(g.pointLat(edge, i)));
        }
    }

    /** Appends a polyline given as {lats, lons}. */
    static void append(Path2D.Float path, double[] lats, double[] lons, MapViewState s) {
        if (lats.length == 0) {
            return;
        }
        path.moveTo(s.screenX(lons[0]), s.screenY(lats[0]));
        for (int i = 1; i < lats.length; i++) {
            path.lineTo(s.screenX(lons[i]), s.screenY(lats[i]));
        }
    }

    /** @return true when the edge is the one of its two directions that is drawn (the other would overpaint) */
    static boolean drawnDirection(Graph g, int edge) {
        int rev = g.reverseEdge(edge);
        return rev < 0 || edge < rev;
    }
}
