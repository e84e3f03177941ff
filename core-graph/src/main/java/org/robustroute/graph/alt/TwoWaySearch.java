package org.robustroute.graph.alt;

import java.util.Arrays;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.routing.MinHeap;
import org.robustroute.graph.util.IntList;

/**
 * The study's two-way search, made exact and frugal: Dijkstra forward from the start and backward from the
 * destination, alternating by the smaller queue head. It runs as a bidirectional Dijkstra until d(s,t) is known,
 * then both searches go on up to the bound c * d(s,t), each pruning the nodes that cannot lie on a route within the
 * bound: a node u popped forward is dropped when d(s,u) + LB(u,t) &gt; bound, where LB is the backward label once
 * the backward search has settled u, else the backward queue head (every node the backward search has not settled
 * is at least that far from t). Every node on a route within the bound passes the test, and so do all nodes on
 * its shortest subpaths, so the labels of every candidate via node are exact, as in the unpruned
 * {@link org.robustroute.graph.routing.ShortestPathTree}s (the tests compare them); the searches cover the
 * ellipse of candidates plus a disc of radius bound/2 around each end instead of two discs of radius c * d.
 * <p>
 * Work arrays are kept between queries and reset by a version stamp; edge costs are read from the weighting once, at
 * construction (weightings are immutable). Not thread-safe.
 */
final class TwoWaySearch {
    private final Graph graph;
    /** Edge costs read once from the (immutable) weighting: one memory access per relaxed edge instead of several. */
    private final double[] edgeWeight;
    /** Receives the out- or in-edges of the node being settled. */
    private final int[] edgeBuf;
    final Side fwd;
    final Side bwd;
    private double best;
    private int meet;
    private double bound;

    /** Labels of one direction. Parent is an edge id, or -1 - rootIndex at a root. */
    static final class Side {
        final double[] weight;
        final int[] parent;
        /** 2 * version when reached in this query, 2 * version + 1 when settled; one array for fewer cache misses. */
        private final int[] state;
        private int version;
        final MinHeap heap = new MinHeap();
        /** Settled nodes in settle order (parents before children). */
        final IntList order = new IntList();
        private final boolean backward;
        /** Queue head when the side stopped; +Infinity when it ran dry. */
        double finalRadius;
        boolean finished;

        Side(int n, boolean backward) {
            weight = new double[n];
            parent = new int[n];
            state = new int[n];
            this.backward = backward;
        }

        void reset() {
            version++;
            if (version >= Integer.MAX_VALUE / 2 - 1) {
                Arrays.fill(state, 0);
                version = 1;
            }
            heap.clear();
            order.clear();
            finished = false;
            finalRadius = Double.POSITIVE_INFINITY;
        }

        double weightOf(int node) {
            return state[node] >= 2 * version ? weight[node] : Double.POSITIVE_INFINITY;
        }

        boolean isSettled(int node) {
            return state[node] == 2 * version + 1;
        }

        void settle(int node) {
            state[node] = 2 * version + 1;
        }

        void label(int node, double w, int p) {
            state[node] = 2 * version;
            weight[node] = w;
            parent[node] = p;
        }

        /** @return a lower bound of the distance of an unsettled node to this side's roots */
        double radius() {
            if (finished) {
                return finalRadius;
            }
            return heap.isEmpty() ? Double.POSITIVE_INFINITY : heap.peekKey();
        }

        boolean isBackward() {
            return backward;
        }
    }

    TwoWaySearch(Weighting weighting) {
        this.graph = weighting.graph();
        this.edgeWeight = new double[graph.edgeCount()];
        for (int e = 0; e < edgeWeight.length; e++) {
            if (graph.isEdge(e)) {
                edgeWeight[e] = weighting.weight(e);
            }
        }
        fwd = new Side(graph.nodeCount(), false);
        bwd = new Side(graph.nodeCount(), true);
        edgeBuf = new int[graph.maxDegree()];
    }

    /**
     * Runs both searches.
     *
     * @param maxStretch c, the bound is c times the best cost (including a direct cost the caller knows)
     * @param knownBest  the cost of a route found without the search (same-edge ends), +Infinity when none
     */
    void run(RouteEnds ends, double maxStretch, double knownBest) {
        fwd.reset();
        bwd.reset();
        best = Double.POSITIVE_INFINITY;
        meet = -1;
        bound = Double.POSITIVE_INFINITY;
        for (int i = 0; i < ends.sourceNodes.length; i++) {
            init(fwd, ends.sourceNodes[i], ends.sourceCosts[i], i);
        }
        for (int i = 0; i < ends.targetNodes.length; i++) {
            init(bwd, ends.targetNodes[i], ends.targetCosts[i], i);
        }
        for (int n : ends.sourceNodes) {
            double total = fwd.weightOf(n) + bwd.weightOf(n);
            if (total < best) {
                best = total;
                meet = n;
            }
        }
        boolean boundKnown = false;
        while (true) {
            double topF = fwd.finished || fwd.heap.isEmpty() ? Double.POSITIVE_INFINITY : fwd.heap.peekKey();
            double topB = bwd.finished || bwd.heap.isEmpty() ? Double.POSITIVE_INFINITY : bwd.heap.peekKey();
            if (!boundKnown && topF + topB >= best) {
                // d(s,t) is known: from here on both sides run to the bound
                boundKnown = true;
                bound = maxStretch * Math.min(best, knownBest);
                if (!(bound < Double.POSITIVE_INFINITY)) {
                    break;
                }
                continue;
            }
            if (boundKnown) {
                if (topF > bound && !fwd.finished) {
                    fwd.finished = true;
                    fwd.finalRadius = topF;
                }
                if (topB > bound && !bwd.finished) {
                    bwd.finished = true;
                    bwd.finalRadius = topB;
                }
                if (fwd.finished && bwd.finished) {
                    break;
                }
                topF = fwd.finished ? Double.POSITIVE_INFINITY : topF;
                topB = bwd.finished ? Double.POSITIVE_INFINITY : topB;
            } else if (topF == Double.POSITIVE_INFINITY && topB == Double.POSITIVE_INFINITY) {
                break;
            }
            boolean forward = topF <= topB;
            step(forward ? fwd : bwd, forward ? bwd : fwd, boundKnown);
        }
        if (!fwd.finished) {
            fwd.finished = true;
            fwd.finalRadius = Double.POSITIVE_INFINITY;
        }
        if (!bwd.finished) {
            bwd.finished = true;
            bwd.finalRadius = Double.POSITIVE_INFINITY;
        }
    }

    private void init(Side s, int node, double cost, int rootIndex) {
        if (cost < s.weightOf(node)) {
            s.label(node, cost, -1 - rootIndex);
            s.heap.push(cost, node);
        }
    }

    private void step(Side s, Side other, boolean prune) {
        int u = s.heap.pop();
        if (s.isSettled(u)) {
            return;
        }
        double du = s.weight[u];
        if (prune) {
            double lb = other.isSettled(u) ? other.weight[u] : other.radius();
            if (du + lb > bound) {
                return;
            }
        }
        s.settle(u);
        s.order.add(u);
        boolean backward = s.isBackward();
        int[] buf = edgeBuf;
        int deg = backward ? graph.inEdges(u, buf) : graph.outEdges(u, buf);
        for (int i = 0; i < deg; i++) {
            int e = buf[i];
            int v = backward ? graph.source(e) : graph.target(e);
            if (s.isSettled(v)) {
                continue;
            }
            double w = edgeWeight[e];
            if (w == Double.POSITIVE_INFINITY) {
                continue;
            }
            double dv = du + w;
            if (dv < s.weightOf(v)) {
                s.label(v, dv, e);
                s.heap.push(dv, v);
                if (!prune) {
                    // still looking for d(s,t); once it is known no meeting can be better
                    double total = dv + other.weightOf(v);
                    if (total < best) {
                        best = total;
                        meet = v;
                    }
                }
            }
        }
    }

    /** @return the best cost found by the search (without a known direct route), +Infinity when none */
    double best() {
        return best;
    }

    /** @return the node where the best forward and backward labels meet, -1 when none */
    int meet() {
        return meet;
    }

    /** @return the cost bound c * d(s,t) */
    double bound() {
        return bound;
    }

    /** @return nodes settled in both directions */
    int settledCount() {
        return fwd.order.size() + bwd.order.size();
    }

    /** @return true when v was settled by both sides and its route is within the bound */
    boolean isCandidate(int v) {
        return fwd.isSettled(v) && bwd.isSettled(v) && fwd.weight[v] + bwd.weight[v] <= bound * (1 + 1e-12);
    }

    /** @return the tree edge into v (forward), -1 at a root */
    int forwardParentEdge(int v) {
        return fwd.parent[v];
    }

    /** @return the tree edge out of v toward t (backward), negative at a root */
    int backwardParentEdge(int v) {
        return bwd.parent[v];
    }
}
