package org.robustroute.graph.routing;

import org.robustroute.graph.Graph;
import org.robustroute.graph.Weighting;

/**
 * One-to-all Dijkstra, forward from a node or backward to it, optionally bounded by a maximum cost. Gives
 * d(s, x) for every settled x (forward) or d(x, t) (backward), the basis of alternative routes and of the exact
 * roadblock heuristic.
 */
public final class ShortestPathTree {
    private final Graph graph;
    private final Weighting weighting;
    private final boolean backward;
    private final double[] weight;
    private final int[] parentEdge;
    private final boolean[] settled;
    private int settledCount;

    /**
     * Runs the search.
     *
     * @param backward  true to search over incoming edges, giving costs to the roots
     * @param roots     start nodes (or, backward, end nodes)
     * @param rootCosts initial cost of each root
     * @param maxWeight settle nothing beyond this cost (+Infinity for the whole graph)
     */
    public ShortestPathTree(Weighting weighting, boolean backward, int[] roots, double[] rootCosts, double maxWeight) {
        this.weighting = weighting;
        this.graph = weighting.graph();
        this.backward = backward;
        int n = graph.nodeCount();
        weight = new double[n];
        java.util.Arrays.fill(weight, Double.POSITIVE_INFINITY);
        parentEdge = new int[n];
        java.util.Arrays.fill(parentEdge, -1);
        settled = new boolean[n];
        MinHeap heap = new MinHeap();
        int[] buf = new int[graph.maxDegree()];
        for (int i = 0; i < roots.length; i++) {
            if (rootCosts[i] < weight[roots[i]]) {
                weight[roots[i]] = rootCosts[i];
                heap.push(rootCosts[i], roots[i]);
            }
        }
        while (!heap.isEmpty()) {
            if (heap.peekKey() > maxWeight) {
                break;
            }
            int u = heap.pop();
            if (settled[u]) {
                continue;
            }
            settled[u] = true;
            settledCount++;
            double du = weight[u];
            int deg = backward ? graph.inEdges(u, buf) : graph.outEdges(u, buf);
            for (int i = 0; i < deg; i++) {
                int e = buf[i];
                int v = backward ? graph.source(e) : graph.target(e);
                if (settled[v]) {
                    continue;
                }
                double w = weighting.weight(e);
                if (w == Double.POSITIVE_INFINITY) {
                    continue;
                }
                double dv = du + w;
                if (dv < weight[v]) {
                    weight[v] = dv;
                    parentEdge[v] = e;
                    heap.push(dv, v);
                }
            }
        }
        // labels beyond the bound are tentative: hide them
        for (int v = 0; v < n; v++) {
            if (!settled[v]) {
                weight[v] = Double.POSITIVE_INFINITY;
                parentEdge[v] = -1;
            }
        }
    }

    /** Full forward tree from one node. */
    public static ShortestPathTree forward(Weighting w, int root) {
        return new ShortestPathTree(w, false, new int[]{root}, new double[]{0}, Double.POSITIVE_INFINITY);
    }

    /** Full backward tree to one node. */
    public static ShortestPathTree backward(Weighting w, int root) {
        return new ShortestPathTree(w, true, new int[]{root}, new double[]{0}, Double.POSITIVE_INFINITY);
    }

    /** @return cost from the roots (forward) or to the roots (backward); +Infinity when not settled */
    public double weight(int node) {
        return weight[node];
    }

    /** @return the tree edge into the node (forward) or out of it (backward), -1 at a root or when unsettled */
    public int parentEdge(int node) {
        return parentEdge[node];
    }

    /** @return true when the node's cost is final */
    public boolean isSettled(int node) {
        return settled[node];
    }

    /** @return number of settled nodes */
    public int settledCount() {
        return settledCount;
    }

    /** @return true for a backward tree */
    public boolean isBackward() {
        return backward;
    }

    /**
     * @return the tree path's edges in travel order: from the root to the node (forward) or from the node to the
     * root (backward); empty when the node is a root or unsettled
     */
    public int[] pathEdges(int node) {
        org.robustroute.graph.util.IntList list = new org.robustroute.graph.util.IntList();
        int x = node;
        while (parentEdge[x] >= 0) {
            int e = parentEdge[x];
            list.add(e);
            x = backward ? graph.target(e) : graph.source(e);
        }
        return backward ? list.toArray() : AStar.reverse(list);
    }
}
