package org.robustroute.graph;

import java.util.function.IntPredicate;
import org.robustroute.graph.util.IntList;

/**
 * A graph with an implicit terrain grid with each region of cells joined by grid edges usable in both directions
 * merged into one node: such a region is strongly connected, so merging it keeps who reaches whom (used by
 * {@link StronglyConnectedComponents#largestMask}). Nodes are the explicit nodes (same ids), then the regions;
 * arcs are the usable explicit edges and the grid edges usable one way only, as compressed rows.
 */
final class GridRegions {
    /** Arcs of node v at {@code head[first[v]] .. head[first[v + 1] - 1]}. */
    final int[] first;
    final int[] head;
    private final int explicitNodes;
    /** Per cell its region, -1 for a cell that is no node. */
    private final int[] region;
    /** Cells per region. */
    private final int[] cells;

    GridRegions(Graph g, IntPredicate edgeUsable) {
        TerrainCells tc = g.terrainCells();
        explicitNodes = g.explicitNodeCount();
        int explicitEdges = g.explicitEdgeCount();
        int n = tc.cellCount();
        int slots = tc.slots;
        int forward = tc.forward;
        // union-find over the cells: parent links point to lower cells, halved on each find
        int[] parent = new int[n];
        IntList oneWay = new IntList();
        for (int c = 0; c < n; c++) {
            parent[c] = tc.isPresent(c) ? c : -1;
        }
        for (int c = 0; c < n; c++) {
            int bits = tc.accepted[c] & 0xFF;
            for (int f = 0; bits != 0 && f < forward; f++) {
                if ((bits & 1 << f) == 0) {
                    continue;
                }
                int t = c + tc.delta[f];
                boolean there = edgeUsable.test(explicitEdges + c * slots + f);
                boolean back = edgeUsable.test(explicitEdges + t * slots + f + forward);
                if (there && back) {
                    int a = find(parent, c);
                    int b = find(parent, t);
                    if (a != b) {
                        parent[Math.max(a, b)] = Math.min(a, b);
                    }
                } else if (there || back) {
                    oneWay.add(there ? c : t);
                    oneWay.add(there ? t : c);
                }
            }
        }
        // parents are lower cells, so one pass upwards numbers the regions: a root takes the next id, any other
        // cell its parent's, already overwritten by then (the array turns from parents into regions)
        region = parent;
        IntList size = new IntList();
        for (int c = 0; c < n; c++) {
            int p = parent[c];
            if (p < 0) {
                continue;
            }
            int r = p == c ? size.size() : region[p];
            if (p == c) {
                size.add(0);
            }
            region[c] = r;
            size.set(r, size.get(r) + 1);
        }
        cells = size.toArray();
        int nodes = explicitNodes + cells.length;
        first = new int[nodes + 1];
        IntList from = new IntList();
        IntList to = new IntList();
        for (int e = 0; e < explicitEdges; e++) {
            if (edgeUsable.test(e)) {
                from.add(nodeOf(g.source(e)));
                to.add(nodeOf(g.target(e)));
            }
        }
        for (int i = 0; i < oneWay.size(); i += 2) {
            from.add(explicitNodes + region[oneWay.get(i)]);
            to.add(explicitNodes + region[oneWay.get(i + 1)]);
        }
        head = new int[from.size()];
        for (int i = 0; i < from.size(); i++) {
            first[from.get(i) + 1]++;
        }
        for (int v = 0; v < nodes; v++) {
            first[v + 1] += first[v];
        }
        int[] fill = java.util.Arrays.copyOf(first, nodes);
        for (int i = 0; i < from.size(); i++) {
            head[fill[from.get(i)]++] = to.get(i);
        }
    }

    private static int find(int[] parent, int c) {
        while (parent[c] != c) {
            parent[c] = parent[parent[c]];
            c = parent[c];
        }
        return c;
    }

    /** @return number of nodes: explicit nodes and regions */
    int nodes() {
        return first.length - 1;
    }

    /** @return the node of a graph node id: itself when explicit, else its cell's region */
    int nodeOf(int graphNode) {
        return graphNode < explicitNodes ? graphNode : explicitNodes + region[graphNode - explicitNodes];
    }

    /** @return how many graph nodes the node stands for */
    int weight(int v) {
        return v < explicitNodes ? 1 : cells[v - explicitNodes];
    }
}
