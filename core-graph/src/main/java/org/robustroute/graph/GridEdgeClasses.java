package org.robustroute.graph;

import org.robustroute.graph.util.IntList;

/**
 * The kinds of edge an implicit terrain grid holds: grid edges of one row and forward direction have one length,
 * and those among them with one land class and water flag agree in everything a weighting with
 * {@link Weighting#gridCostByClass()} and the landmarks' lower bound look at. A check over every grid edge may
 * therefore test one edge of each kind, and the few thousand kinds of a grid of millions of cells are found
 * with one pass over its per-cell arrays instead of the edges' attribute lookups.
 */
public final class GridEdgeClasses {
    private GridEdgeClasses() {
    }

    /**
     * @return one grid edge per kind (row, forward direction, land class, water flag) that the grid holds: the
     * edge id of its forward slot (its reverse, of the same kind, is the backward slot of the cell it leads to);
     * empty without a grid
     */
    public static int[] representatives(Graph g) {
        TerrainCells tc = g.terrainCells();
        if (tc == null) {
            return new int[0];
        }
        int forward = tc.forward;
        int firstEdge = g.explicitEdgeCount();
        // per direction, class and water flag: the last row that had such an edge (+1; 0 = none yet)
        int[] seenInRow = new int[forward * 256 * 2];
        IntList out = new IntList();
        for (int j = 0; j < tc.ny; j++) {
            for (int c = j * tc.nx, end = c + tc.nx; c < end; c++) {
                int bits = tc.accepted[c] & 0xFF;
                if (bits == 0) {
                    continue;
                }
                int water = tc.water[c] & 0xFF;
                for (int f = 0; f < forward; f++) {
                    if ((bits & 1 << f) == 0) {
                        continue;
                    }
                    int kind = ((f * 256 + (tc.edgeClass[c * forward + f] & 0xFF)) << 1) | (water >>> f & 1);
                    if (seenInRow[kind] != j + 1) {
                        seenInRow[kind] = j + 1;
                        out.add(firstEdge + c * tc.slots + f);
                    }
                }
            }
        }
        return out.toArray();
    }
}
