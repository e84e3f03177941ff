package org.robustroute.graph.routing;

import org.robustroute.graph.GeoMath;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.util.IntList;

/**
 * Unidirectional label-setting search with a consistent heuristic (A*); with the zero heuristic it is plain
 * Dijkstra (see {@link Dijkstra}). The default heuristic is the spherical lower bound of the geodesic distance to
 * the nearest target times the weighting's minimum cost per metre, which is consistent, so settled labels are
 * final and the result is optimal.
 */
public class AStar implements RoutingAlgorithm {
    private final Graph graph;
    private final Weighting weighting;
    private final SearchSpace space;
    private final Heuristic fixedHeuristic;
    /** Receives the out-edges of the node being settled. */
    private final int[] edgeBuf;
    // the heuristic of each node once per query: a grid node is relabelled from several neighbours, and a landmark
    // bound costs two reads per landmark
    private double[] estimateCache;
    private int[] estimateStamp;
    private int stamp;

    /** A* with the geodesic heuristic. */
    public AStar(Weighting weighting) {
        this(weighting, null);
    }

    /**
     * @param heuristic a consistent lower bound of the cost to the targets, or null for the geodesic bound
     */
    public AStar(Weighting weighting, Heuristic heuristic) {
        this.weighting = weighting;
        this.graph = weighting.graph();
        this.space = new SearchSpace(graph.nodeCount());
        this.fixedHeuristic = heuristic;
        this.edgeBuf = new int[graph.maxDegree()];
    }

    /** @return true when the heuristic costs more than a cache lookup, so each node's estimate is kept per query */
    protected boolean cachesEstimates() {
        return false;
    }

    private double estimate(Heuristic h, int node) {
        if (estimateStamp == null) {
            return h.estimate(node);
        }
        if (estimateStamp[node] != stamp) {
            estimateStamp[node] = stamp;
            estimateCache[node] = h.estimate(node);
        }
        return estimateCache[node];
    }

    @Override
    public SearchResult search(SearchEnds ends) {
        Heuristic h = heuristicFor(ends);
        SearchSpace s = space;
        s.reset();
        if (estimateStamp == null && cachesEstimates()) {
            estimateCache = new double[graph.nodeCount()];
            estimateStamp = new int[graph.nodeCount()];
        }
        if (estimateStamp != null && ++stamp == Integer.MAX_VALUE) {
            java.util.Arrays.fill(estimateStamp, 0);
            stamp = 1;
        }
        int[] targetIndexOf = null;
        double best = Double.POSITIVE_INFINITY;
        int bestTarget = -1;
        for (int i = 0; i < ends.sourceNodes().length; i++) {
            int n = ends.sourceNodes()[i];
            double w = ends.sourceWeights()[i];
            if (w < s.weightOf(n)) {
                s.label(n, w, -1 - i);
                s.heap.push(w + estimate(h, n), n);
            }
        }
        int[] targets = ends.targetNodes();
        int[] buf = edgeBuf;
        while (!s.heap.isEmpty()) {
            if (s.heap.peekKey() >= best) {
                break;
            }
            int u = s.heap.pop();
            if (s.isSettled(u)) {
                continue;
            }
            s.settle(u);
            double du = s.weight[u];
            for (int t = 0; t < targets.length; t++) {
                if (targets[t] == u) {
                    double total = du + ends.targetWeights()[t];
                    if (total < best) {
                        best = total;
                        bestTarget = t;
                    }
                }
            }
            for (int k = 0, deg = graph.outEdges(u, buf); k < deg; k++) {
                int e = buf[k];
                int v = graph.target(e);
                if (s.isSettled(v)) {
                    continue;
                }
                double w = weighting.weight(e);
                if (w == Double.POSITIVE_INFINITY) {
                    continue;
                }
                double dv = du + w;
                if (dv < s.weightOf(v)) {
                    double est = estimate(h, v);
                    if (est == Double.POSITIVE_INFINITY) {
                        continue;
                    }
                    s.label(v, dv, e);
                    s.heap.push(dv + est, v);
                }
            }
        }
        if (bestTarget < 0) {
            return SearchResult.notFound(s.settledCount);
        }
        IntList edges = new IntList();
        int node = targets[bestTarget];
        int p = s.parentEdge[node];
        while (p >= 0) {
            edges.add(p);
            node = graph.source(p);
            p = s.parentEdge[node];
        }
        int sourceIndex = -1 - p;
        return new SearchResult(true, reverse(edges), best, sourceIndex, bestTarget, s.settledCount);
    }

    /** @return the heuristic of one search: the fixed one, else the geodesic bound to the targets */
    protected Heuristic heuristicFor(SearchEnds ends) {
        return fixedHeuristic != null ? fixedHeuristic : geodesicHeuristic(ends.targetNodes());
    }

    /** @return the geodesic lower bound to the nearest of the targets, in weighting units */
    public Heuristic geodesicHeuristic(int[] targets) {
        return geodesicBound(weighting, targets);
    }

    /**
     * @return a consistent lower bound of the cost between a node and the nearest of the given nodes, in either
     * direction: the spherical lower bound of the geodesic distance times the weighting's minimum cost per metre
     */
    static Heuristic geodesicBound(Weighting weighting, int[] targets) {
        Graph graph = weighting.graph();
        double k = weighting.minWeightPerMetre();
        if (k <= 0) {
            return n -> 0;
        }
        double[] tLat = new double[targets.length];
        double[] tLon = new double[targets.length];
        for (int i = 0; i < targets.length; i++) {
            tLat[i] = graph.lat(targets[i]);
            tLon[i] = graph.lon(targets[i]);
        }
        return n -> {
            double la = graph.lat(n);
            double lo = graph.lon(n);
            double min = Double.POSITIVE_INFINITY;
            for (int i = 0; i < tLat.length; i++) {
                min = Math.min(min, GeoMath.distanceLowerBound(la, lo, tLat[i], tLon[i]));
            }
            return min * k;
        };
    }

    static int[] reverse(IntList list) {
        int[] out = new int[list.size()];
        for (int i = 0; i < out.length; i++) {
            out[i] = list.get(out.length - 1 - i);
        }
        return out;
    }

    @Override
    public String name() {
        return "astar";
    }
}
