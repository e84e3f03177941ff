package org.robustroute.graph.routing;

import java.util.Arrays;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Weighting;

/**
 * The simplest correct shortest path: O(n^2) Dijkstra without a heap, the reference for the real algorithms. The one
 * copy for every test.
 */
public final class ReferenceDijkstra {
    private ReferenceDijkstra() {
    }

    /** @return the least total weight of a path from node s to node t, infinity when t cannot be reached */
    public static double cost(Weighting w, int s, int t) {
        Graph g = w.graph();
        double[] d = new double[g.nodeCount()];
        boolean[] done = new boolean[g.nodeCount()];
        Arrays.fill(d, Double.POSITIVE_INFINITY);
        d[s] = 0;
        int[] out = new int[g.maxDegree()];
        while (true) {
            int u = -1;
            for (int i = 0; i < d.length; i++) {
                if (!done[i] && d[i] < Double.POSITIVE_INFINITY && (u < 0 || d[i] < d[u])) {
                    u = i;
                }
            }
            if (u < 0) {
                return Double.POSITIVE_INFINITY;
            }
            if (u == t) {
                return d[u];
            }
            done[u] = true;
            for (int k = 0, deg = g.outEdges(u, out); k < deg; k++) {
                int e = out[k];
                d[g.target(e)] = Math.min(d[g.target(e)], d[u] + w.weight(e));
            }
        }
    }
}
