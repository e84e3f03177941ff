package org.robustroute.graph.routing;

import org.robustroute.graph.GeoMath;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.util.IntList;

/**
 * Bidirectional A*: {@link BidirectionalDijkstra} on costs reduced by the average potential
 * p(v) = (h_t(v) - h_s(v)) / 2 of lower bounds to the targets (h_t) and from the sources (h_s); the bounds are the
 * chord between unit vectors (a metric, never longer than the arc) times the cost per metre
 * (Ikeda et al. 1994; Goldberg and Harrelson 2005). Both searches then work on the same non-negative reduced
 * costs c(u,v) + p(v) - p(u), so the plain bidirectional stopping rule applies: stop when the forward key
 * d_f + p and the backward key d_b - p at the queue heads add up to the best meeting cost. With the zero
 * potential this is {@link BidirectionalDijkstra}.
 */
public class BidirectionalAStar implements RoutingAlgorithm {
    private final Graph graph;
    private final Weighting weighting;
    private final SearchSpace fwd;
    private final SearchSpace bwd;
    private final boolean withPotential;
    private Heuristic rawPotential;
    // unit vectors of the nodes: the chord between two of them is a cheap metric lower bound of the arc
    private final double[] ux;
    private final double[] uy;
    private final double[] uz;
    private final double chordToWeight;
    private double[] potentialCache;
    private int[] potentialStamp;
    private int stamp;
    /** Receives the out- or in-edges of the node being settled. */
    private final int[] edgeBuf;

    public BidirectionalAStar(Weighting weighting) {
        this(weighting, true);
    }

    /**
     * @param withPotential false for the zero potential (plain bidirectional Dijkstra) or where a subclass gives
     *                      its own potential (no chord bounds are prepared)
     */
    BidirectionalAStar(Weighting weighting, boolean withPotential) {
        this.weighting = weighting;
        this.withPotential = withPotential;
        this.graph = weighting.graph();
        this.fwd = new SearchSpace(graph.nodeCount());
        this.bwd = new SearchSpace(graph.nodeCount());
        int n = withPotential ? graph.nodeCount() : 0;
        ux = new double[n];
        uy = new double[n];
        uz = new double[n];
        for (int i = 0; i < n; i++) {
            if (!graph.isNode(i)) {
                continue;
            }
            double la = Math.toRadians(graph.lat(i));
            double lo = Math.toRadians(graph.lon(i));
            ux[i] = Math.cos(la) * Math.cos(lo);
            uy[i] = Math.cos(la) * Math.sin(lo);
            uz[i] = Math.sin(la);
        }
        // chord <= arc on the sphere, and the sphere's arc times 0.993 <= the ellipsoid's geodesic (GeoMath)
        chordToWeight = GeoMath.distanceLowerBound(0, 0, 0, 1) / GeoMath.haversine(0, 0, 0, 1)
                * GeoMath.MEAN_RADIUS_M * weighting.minWeightPerMetre();
        this.potentialCache = new double[n];
        this.potentialStamp = new int[n];
        this.edgeBuf = new int[graph.maxDegree()];
    }

    /** @return a consistent lower bound of the cost between the node and the nearest of the others */
    private double chordBound(int node, int[] others) {
        double min = Double.POSITIVE_INFINITY;
        for (int o : others) {
            double dx = ux[node] - ux[o];
            double dy = uy[node] - uy[o];
            double dz = uz[node] - uz[o];
            min = Math.min(min, dx * dx + dy * dy + dz * dz);
        }
        return Math.sqrt(min) * chordToWeight;
    }

    private double potential(int node) {
        if (rawPotential == null) {
            return 0;
        }
        if (potentialStamp[node] != stamp) {
            potentialStamp[node] = stamp;
            potentialCache[node] = rawPotential.estimate(node);
        }
        return potentialCache[node];
    }

    /**
     * @return the average potential of one search, (h_t - h_s) / 2 of consistent lower bounds to the targets and
     * from the sources, or null for the zero potential; here the chord bounds
     */
    protected Heuristic potentialFor(SearchEnds ends) {
        int[] targets = ends.targetNodes();
        int[] sources = ends.sourceNodes();
        return !withPotential ? null : n -> (chordBound(n, targets) - chordBound(n, sources)) / 2;
    }

    @Override
    public SearchResult search(SearchEnds ends) {
        fwd.reset();
        bwd.reset();
        rawPotential = potentialFor(ends);
        if (rawPotential != null && potentialCache.length < graph.nodeCount()) {
            potentialCache = new double[graph.nodeCount()];
            potentialStamp = new int[graph.nodeCount()];
        }
        if (++stamp == Integer.MAX_VALUE) {
            java.util.Arrays.fill(potentialStamp, 0);
            stamp = 1;
        }
        double best = Double.POSITIVE_INFINITY;
        int meet = -1;
        for (int i = 0; i < ends.sourceNodes().length; i++) {
            int n = ends.sourceNodes()[i];
            double w = ends.sourceWeights()[i];
            if (w < fwd.weightOf(n)) {
                fwd.label(n, w, -1 - i);
                fwd.heap.push(w + potential(n), n);
            }
        }
        for (int i = 0; i < ends.targetNodes().length; i++) {
            int n = ends.targetNodes()[i];
            double w = ends.targetWeights()[i];
            if (w < bwd.weightOf(n)) {
                bwd.label(n, w, -1 - i);
                bwd.heap.push(w - potential(n), n);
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
            int[] buf = edgeBuf;
            if (forward) {
                for (int k = 0, deg = graph.outEdges(u, buf); k < deg; k++) {
                    int e = buf[k];
                    int v = graph.target(e);
                    double total = relax(s, other, u, du, v, e, forward);
                    if (total < best) {
                        best = total;
                        meet = v;
                    }
                }
            } else {
                for (int k = 0, deg = graph.inEdges(u, buf); k < deg; k++) {
                    int e = buf[k];
                    int v = graph.source(e);
                    double total = relax(s, other, u, du, v, e, forward);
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
    private double relax(SearchSpace s, SearchSpace other, int u, double du, int v, int e, boolean forward) {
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
            double p = potential(v);
            s.heap.push(forward ? dv + p : dv - p, v);
        }
        return s.weightOf(v) + other.weightOf(v);
    }

    @Override
    public String name() {
        return "biastar";
    }
}
