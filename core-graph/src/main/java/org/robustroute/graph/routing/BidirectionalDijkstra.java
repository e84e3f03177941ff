package org.robustroute.graph.routing;

import org.robustroute.graph.Graph;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.util.IntList;

/**
 * Dijkstra from the sources forward and from the targets backward (over the reverse index), alternating by the
 * smaller queue head, stopping when the two heads together reach the best meeting cost found.
 */
public final class BidirectionalDijkstra implements RoutingAlgorithm {
    private final Graph graph;
    private final Weighting weighting;
    private final SearchSpace fwd;
    private final SearchSpace bwd;

    public BidirectionalDijkstra(Weighting weighting) {
        this.weighting = weighting;
        this.graph = weighting.graph();
        this.fwd = new SearchSpace(graph.nodeCount());
        this.bwd = new SearchSpace(graph.nodeCount());
    }

    @Override
    public SearchResult search(SearchEnds ends) {
        fwd.reset();
        bwd.reset();
        double best = Double.POSITIVE_INFINITY;
        int meet = -1;
        for (int i = 0; i < ends.sourceNodes().length; i++) {
            int n = ends.sourceNodes()[i];
            double w = ends.sourceWeights()[i];
            if (w < fwd.weightOf(n)) {
                fwd.label(n, w, -1 - i);
                fwd.heap.push(w, n);
            }
        }
        for (int i = 0; i < ends.targetNodes().length; i++) {
            int n = ends.targetNodes()[i];
            double w = ends.targetWeights()[i];
            if (w < bwd.weightOf(n)) {
                bwd.label(n, w, -1 - i);
                bwd.heap.push(w, n);
            }
        }
        for (int n : ends.sourceNodes()) {
            double total = fwd.weightOf(n) + bwd.weightOf(n);
            if (total < best) {
                best = total;
                meet = n;
            }
        }
        while (!fwd.heap.isEmpty() || !bwd.heap.isEmpty()) {
            double topF = fwd.heap.isEmpty() ? Double.POSITIVE_INFINITY : fwd.heap.peekKey();
            double topB = bwd.heap.isEmpty() ? Double.POSITIVE_INFINITY : bwd.heap.peekKey();
            if (topF + topB >= best) {
                break;
            }
            boolean forward = topF <= topB;
            SearchSpace s = forward ? fwd : bwd;
            SearchSpace other = forward ? bwd : fwd;
            int u = s.heap.pop();
            if (s.isSettled(u)) {
                continue;
            }
            s.settle(u);
            double du = s.weight[u];
            if (forward) {
                for (int e = graph.edgesFrom(u), end = graph.edgesFromEnd(u); e < end; e++) {
                    int v = graph.target(e);
                    double total = relax(s, other, u, du, v, e);
                    if (total < best) {
                        best = total;
                        meet = v;
                    }
                }
            } else {
                for (int i = graph.inEdgesFrom(u), end = graph.inEdgesFromEnd(u); i < end; i++) {
                    int e = graph.inEdge(i);
                    int v = graph.source(e);
                    double total = relax(s, other, u, du, v, e);
                    if (total < best) {
                        best = total;
                        meet = v;
                    }
                }
            }
        }
        int visited = fwd.settledCount + bwd.settledCount;
        if (meet < 0) {
            return SearchResult.notFound(visited);
        }
        IntList edges = new IntList();
        int node = meet;
        int p = fwd.parentEdge[node];
        while (p >= 0) {
            edges.add(p);
            node = graph.source(p);
            p = fwd.parentEdge[node];
        }
        int sourceIndex = -1 - p;
        int[] forwardPart = AStar.reverse(edges);
        edges.clear();
        for (int e : forwardPart) {
            edges.add(e);
        }
        node = meet;
        p = bwd.parentEdge[node];
        while (p >= 0) {
            edges.add(p);
            node = graph.target(p);
            p = bwd.parentEdge[node];
        }
        int targetIndex = -1 - p;
        return new SearchResult(true, edges.toArray(), best, sourceIndex, targetIndex, visited);
    }

    /** Relaxes edge e from u to v in search s; @return the meeting cost through v, +Infinity when none. */
    private double relax(SearchSpace s, SearchSpace other, int u, double du, int v, int e) {
        if (s.isSettled(v)) {
            return Double.POSITIVE_INFINITY;
        }
        double w = weighting.weight(e);
        if (w == Double.POSITIVE_INFINITY) {
            return Double.POSITIVE_INFINITY;
        }
        double dv = du + w;
        if (dv < s.weightOf(v)) {
            s.label(v, dv, e);
            s.heap.push(dv, v);
        }
        return s.weightOf(v) + other.weightOf(v);
    }

    @Override
    public String name() {
        return "bidijkstra";
    }
}
