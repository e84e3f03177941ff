package org.robustroute.graph.routing;

import java.util.Arrays;

/**
 * Per-node labels of one search direction (cost, parent edge, settled), reset in O(1) between queries by a
 * version stamp instead of refilling the arrays.
 */
final class SearchSpace {
    final double[] weight;
    final int[] parentEdge;
    private final int[] reached;
    private final int[] settled;
    private int version;
    final MinHeap heap = new MinHeap();
    int settledCount;

    SearchSpace(int nodeCount) {
        weight = new double[nodeCount];
        parentEdge = new int[nodeCount];
        reached = new int[nodeCount];
        settled = new int[nodeCount];
    }

    void reset() {
        version++;
        if (version == Integer.MAX_VALUE) {
            Arrays.fill(reached, 0);
            Arrays.fill(settled, 0);
            version = 1;
        }
        heap.clear();
        settledCount = 0;
    }

    boolean isReached(int node) {
        return reached[node] == version;
    }

    boolean isSettled(int node) {
        return settled[node] == version;
    }

    void settle(int node) {
        settled[node] = version;
        settledCount++;
    }

    /** @return the node's cost, +Infinity when not reached in this query */
    double weightOf(int node) {
        return reached[node] == version ? weight[node] : Double.POSITIVE_INFINITY;
    }

    void label(int node, double w, int parent) {
        reached[node] = version;
        weight[node] = w;
        parentEdge[node] = parent;
    }
}
