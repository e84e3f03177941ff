package org.robustroute.graph.routing;

import org.robustroute.graph.Graph;
import org.robustroute.graph.Weighting;

/** The reference for {@link Landmarks#admits}: the check as it was first written, every edge id in order. */
public final class AdmissibilityReference {
    private AdmissibilityReference() {
    }

    /**
     * @return true when no edge of the weighting's graph is cheaper under it than its bound, with the check's
     * millisecond of slack
     */
    public static boolean everyEdge(Weighting w, LowerBoundSpeeds bound) {
        Graph g = w.graph();
        for (int e = 0; e < g.edgeCount(); e++) {
            if (g.isEdge(e)) {
                int b = bound.boundMs(g, e);
                if (b != 0 && !(w.weight(e) * 1000 >= b + 1)) {
                    return false;
                }
            }
        }
        return true;
    }
}
