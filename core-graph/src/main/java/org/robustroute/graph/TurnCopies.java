package org.robustroute.graph;

import java.util.Arrays;

/**
 * The turn-state copies of junctions in a {@link Graph} (see TurnExpansion): which copies a junction has, and
 * which edges copy which. Copies are few, so plain scans serve. Only explicit nodes and edges take part.
 */
final class TurnCopies {
    private TurnCopies() {
    }

    /** @return the turn-state copies of a junction, empty for most nodes (a linear scan: few copies exist) */
    static int[] copiesOf(Graph g, int node) {
        int c = 0;
        for (int b : g.turnBase) {
            c += b == node ? 1 : 0;
        }
        int[] out = new int[c];
        c = 0;
        for (int i = 0; i < g.turnBase.length; i++) {
            if (g.turnBase[i] == node) {
                out[c++] = g.turnNodes[i];
            }
        }
        return out;
    }

    /** @return the edge of the base junction's own adjacency this explicit edge copies, or the edge itself */
    static int baseEdge(Graph g, int edge) {
        int s = g.edgeSource[edge];
        int b = g.baseNode(s);
        if (b == s) {
            return edge;
        }
        for (int e = g.firstEdge[b]; e < g.firstEdge[b + 1]; e++) {
            if (isTwin(g, e, edge)) {
                return e;
            }
        }
        return edge;
    }

    /** @return the explicit edge and every copy of it leaving a turn-state copy of its source */
    static int[] twins(Graph g, int edge) {
        int base = baseEdge(g, edge);
        int[] copies = copiesOf(g, g.baseNode(g.edgeSource[base]));
        if (copies.length == 0) {
            return new int[]{base};
        }
        int[] out = new int[copies.length + 1];
        int c = 0;
        out[c++] = base;
        for (int n : copies) {
            for (int e = g.firstEdge[n]; e < g.firstEdge[n + 1]; e++) {
                if (isTwin(g, e, base)) {
                    out[c++] = e;
                    break;
                }
            }
        }
        return Arrays.copyOf(out, c);
    }

    private static boolean isTwin(Graph g, int a, int b) {
        int[] gs = g.geomStart;
        return g.baseNode(g.edgeTarget[a]) == g.baseNode(g.edgeTarget[b]) && g.wayId[a] == g.wayId[b]
                && Math.abs(g.edgeLength[a] - g.edgeLength[b]) < 1e-6 && g.pointCount(a) == g.pointCount(b)
                && gs[a + 1] - gs[a] == gs[b + 1] - gs[b]
                && (g.pointCount(a) == 2 || g.geomLat[gs[a]] == g.geomLat[gs[b]]);
    }
}
