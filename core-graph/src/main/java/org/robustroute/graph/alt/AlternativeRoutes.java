package org.robustroute.graph.alt;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.routing.BidirectionalLandmarkAStar;
import org.robustroute.graph.routing.MinHeap;
import org.robustroute.graph.routing.EdgePath;
import org.robustroute.graph.routing.Router;
import org.robustroute.graph.routing.Snap;
import org.robustroute.graph.util.DoubleList;
import org.robustroute.graph.util.IntList;

/**
 * Alternative routes by the via-node method of Abraham, Delling, Goldberg and Werneck, "Alternative routes in
 * road networks" (ACM JEA 18, 2013), which is the study's two-way search made admissible. A forward search from s
 * and a backward search to t run up to the bound c * d(s,t) ({@link TwoWaySearch}); every node v settled by both
 * gives the candidate P(s,v) + P(v,t) of cost d(s,v) + d(v,t). Candidates through one plateau (a stretch both
 * search trees agree on) are the same route, so each plateau is one candidate. Candidates are checked in the
 * order of {@link AlternativeParams#ranking()} and accepted when
 * <ul>
 *     <li>the route passes no node and no piece of road twice (no loop);</li>
 *     <li>its cost is at most c times the best (stretch, c = {@link AlternativeParams#maxStretch()});</li>
 *     <li>it repeats at most gamma of the length of every route accepted before it (limited sharing, measured by
 *     length, with off-road pieces compared by corridor, see {@link RouteFootprint});</li>
 *     <li>it is locally optimal: the piece of cost alpha * d(s,t) centred on v, from the point alpha * d / 2 before
 *     v to the point alpha * d / 2 after it, is a shortest path (the T-test; it passes without a search when the
 *     piece lies on v's plateau, else a point-to-point bidirectional Dijkstra decides).</li>
 * </ul>
 * The first route is the shortest path. GraphHopper's {@code AlternativeRoute} (plateau method) uses
 * max_weight_factor 1.25 and max_share_factor 0.6; {@link AlternativeParams#graphHopper()} gives those limits.
 * <p>
 * Not thread-safe: keeps its work arrays between queries; use one per thread.
 */
public final class AlternativeRoutes {
    private static final double EPS = 1e-9;

    private final Weighting weighting;
    private final Graph graph;
    private final AlternativeParams params;
    private final TwoWaySearch search;
    private final Router localRouter;
    private final int[] nodeStamp;
    private int stamp;
    /** One edge-mark array per accepted route of a query (footprints), stamped per query. */
    private int[][] edgeMarks = new int[0][];
    private int markStamp;
    // candidates of the current query, in parallel arrays (one per plateau)
    private final IntList candVia = new IntList();
    private final IntList candStart = new IntList();
    private final IntList candEnd = new IntList();
    private final DoubleList candPlateau = new DoubleList();
    private final MinHeap candHeap = new MinHeap();
    private float[][] dpForward = new float[0][];
    private float[][] dpBackward = new float[0][];

    /**
     * @param weighting the cost of edges; its time gives each route's travel time
     * @param params    limits and tuning values (validated by {@link AlternativeParams})
     */
    public AlternativeRoutes(Weighting weighting, AlternativeParams params) {
        if (weighting == null || params == null) {
            throw new IllegalArgumentException("weighting and params must not be null");
        }
        this.weighting = weighting;
        this.graph = weighting.graph();
        this.params = params;
        this.search = new TwoWaySearch(weighting);
        // local-optimality tests are point-to-point searches: landmarks speed them up where the graph has some
        this.localRouter = new Router(weighting, new BidirectionalLandmarkAStar(weighting));
        this.nodeStamp = new int[graph.nodeCount()];
    }

    public AlternativeParams params() {
        return params;
    }

    public Weighting weighting() {
        return weighting;
    }

    /** @return the best route and the admissible alternatives between two snapped points */
    public AlternativeSet find(Snap from, Snap to) {
        return find(RouteEnds.of(weighting, from, to));
    }

    /** @return the best route and the admissible alternatives between two nodes */
    public AlternativeSet find(int fromNode, int toNode) {
        return find(RouteEnds.of(graph, fromNode, toNode));
    }

    private record Candidate(int via, int start, int end, double plateau) {
    }

    private record Accepted(Alternative alt, RouteFootprint footprint, int slot) {
    }

    /** The outcome of the T-test for one candidate. */
    private enum LocalOptimality {
        PASSED,
        FAILED,
        /** Deciding would need a search beyond the query's cap, so the route is not shown to be locally optimal. */
        UNDECIDED
    }

    /** What one query works on and counts; the work arrays of the instance are shared by all queries. */
    private static final class Query {
        final RouteEnds ends;
        /** Cost of the best route. */
        final double d;
        final EdgePath best;
        final RouteFootprint bestFootprint;
        /** Accepted routes, the best first. */
        final List<Accepted> accepted = new ArrayList<>();
        int checked;
        int loops;
        int shared;
        int local;
        int localSearches;

        Query(RouteEnds ends, double d, Alternative best, RouteFootprint bestFootprint) {
            this.ends = ends;
            this.d = d;
            this.best = best.path();
            this.bestFootprint = bestFootprint;
            accepted.add(new Accepted(best, bestFootprint, 0));
        }

        AlternativeSet result(int candidates, int settled) {
            List<Alternative> routes = new ArrayList<>();
            for (Accepted a : accepted) {
                routes.add(a.alt);
            }
            return new AlternativeSet(routes, candidates, checked, loops, shared, local, settled, localSearches);
        }
    }

    private AlternativeSet find(RouteEnds ends) {
        double c = params.maxRoutes() > 1 ? params.maxStretch() : 1;
        search.run(ends, c, ends.directCost);
        double searchBest = search.best();
        double d = Math.min(searchBest, ends.directCost);
        if (!(d < Double.POSITIVE_INFINITY)) {
            return new AlternativeSet(List.of(), 0, 0, 0, 0, 0, search.settledCount(), 0);
        }
        EdgePath optPath;
        int optVia;
        if (ends.directCost <= searchBest) {
            optPath = EdgePath.of(weighting, ends.direct, search.settledCount());
            optVia = -1;
        } else {
            optVia = search.meet();
            optPath = extract(ends, optVia);
        }
        nextMarkStamp();
        RouteFootprint optFp = footprint(optPath, 0);
        Alternative opt = new Alternative(optPath, optVia, 1, 1, true, optPath.weight());
        if (params.maxRoutes() == 1 || d <= 0) {
            return new AlternativeSet(List.of(opt), 0, 0, 0, 0, 0, search.settledCount(), 0);
        }
        Query q = new Query(ends, d, opt, optFp);
        computeSharing(ends, optFp, 0);
        int candidateCount = candidates(q, optVia);
        while (!candHeap.isEmpty()) {
            if (q.accepted.size() >= params.maxRoutes() || q.checked >= params.maxCandidateChecks()) {
                break;
            }
            int ci = candHeap.pop();
            consider(q, new Candidate(candVia.get(ci), candStart.get(ci), candEnd.get(ci), candPlateau.get(ci)));
        }
        return q.result(candidateCount, search.settledCount());
    }

    /** Accepts the candidate or counts why it is refused. */
    private void consider(Query q, Candidate cand) {
        // pre-filter by the tree sharing with every accepted route (the best one was done when collecting)
        for (Accepted a : q.accepted) {
            if (a.slot > 0 && dpForward[a.slot][cand.via] + dpBackward[a.slot][cand.via]
                    > sharingLimitM(a.footprint.lengthM())) {
                q.shared++;
                return;
            }
        }
        q.checked++;
        EdgePath p = extract(q.ends, cand.via);
        if (hasLoop(p)) {
            q.loops++;
            return;
        }
        double gamma = params.maxShare();
        for (Accepted a : q.accepted) {
            if (a.footprint.shareOf(p) > gamma + EPS) {
                q.shared++;
                return;
            }
        }
        boolean ok = tTest(q, p, cand) == LocalOptimality.PASSED;
        if (!ok && params.requireLocalOptimality()) {
            q.local++;
            return;
        }
        RouteFootprint fp = footprint(p, q.accepted.size());
        int slot = -1;
        if (q.accepted.size() + 1 < params.maxRoutes()) {
            slot = q.accepted.size();
            computeSharing(q.ends, fp, slot);
        }
        Alternative alt = new Alternative(p, cand.via, p.weight() / q.best.weight(), q.bestFootprint.shareOf(p), ok,
                cand.plateau);
        q.accepted.add(new Accepted(alt, fp, slot));
    }

    /**
     * Collects one candidate per plateau of via nodes within the bound, the best route's plateau left out, into
     * the candidate arrays and the heap by rank. @return the number of candidates
     */
    private int candidates(Query q, int optVia) {
        TwoWaySearch.Side f = search.fwd;
        TwoWaySearch.Side b = search.bwd;
        candVia.clear();
        candStart.clear();
        candEnd.clear();
        candPlateau.clear();
        candHeap.clear();
        IntList order = f.order;
        double bestLengthM = q.bestFootprint.lengthM();
        double optLen = Math.max(1e-9, bestLengthM);
        double tooMuch = sharingLimitM(bestLengthM);
        double d = q.d;
        int plateaus = 0;
        for (int i = 0; i < order.size(); i++) {
            int v = order.get(i);
            if (!search.isCandidate(v)) {
                continue;
            }
            int pe = f.parent[v];
            if (pe >= 0 && isPlateauEdge(pe)) {
                continue;  // not the first node of its plateau
            }
            int end = v;
            boolean isOpt = v == optVia;
            while (true) {
                int e = b.parent[end];
                if (e < 0 || !isPlateauEdge(e)) {
                    break;
                }
                end = graph.target(e);
                isOpt |= end == optVia;
            }
            if (isOpt) {
                continue;
            }
            plateaus++;
            double w0 = f.weight[v];
            double w1 = f.weight[end];
            int via = v;
            double bestMid = -1;
            for (int x = v; ; x = graph.target(b.parent[x])) {
                double mid = Math.min(f.weight[x] - w0, w1 - f.weight[x]);
                if (mid > bestMid) {
                    bestMid = mid;
                    via = x;
                }
                if (x == end) {
                    break;
                }
            }
            double cost = f.weight[v] + b.weight[v];
            double plateau = w1 - w0;
            double sharedM = dpForward[0][via] + dpBackward[0][via];
            if (sharedM > tooMuch) {
                q.shared++;   // the best route is always accepted: this candidate never can be
                continue;
            }
            double rank = cost;
            if (params.ranking() == AlternativeParams.Ranking.PLATEAU) {
                rank = 2 * cost + d * Math.min(1, sharedM / optLen) - plateau;
            }
            candHeap.push(rank, candVia.size());
            candVia.add(via);
            candStart.add(v);
            candEnd.add(end);
            candPlateau.add(plateau);
        }
        return plateaus;
    }

    /** @return metres of tree sharing with a route of the given length above which a candidate is surely rejected */
    private double sharingLimitM(double routeLengthM) {
        // tree sharing equals the route's sharing up to float rounding, allowed for generously
        return params.maxShare() * routeLengthM + 1 + 1e-4 * routeLengthM;
    }

    private void nextMarkStamp() {
        markStamp++;
        if (markStamp == Integer.MAX_VALUE) {
            for (int[] m : edgeMarks) {
                if (m != null) {
                    Arrays.fill(m, 0);
                }
            }
            markStamp = 1;
        }
    }

    private RouteFootprint footprint(EdgePath p, int slot) {
        if (edgeMarks.length <= slot) {
            edgeMarks = Arrays.copyOf(edgeMarks, slot + 1);
        }
        if (edgeMarks[slot] == null) {
            edgeMarks[slot] = new int[graph.edgeCount()];
        }
        return new RouteFootprint(p, params.corridorCellM(), edgeMarks[slot], markStamp);
    }


    /** An edge u-&gt;w on both trees: the forward tree enters w by it and the backward tree leaves u by it. */
    private boolean isPlateauEdge(int e) {
        int u = graph.source(e);
        int w = graph.target(e);
        return search.bwd.isSettled(u) && search.bwd.parent[u] == e && search.fwd.isSettled(w)
                && search.fwd.parent[w] == e;
    }

    /** Fills slot's arrays with the metres each tree path shares with the footprint (parents before children). */
    private void computeSharing(RouteEnds ends, RouteFootprint fp, int slot) {
        int n = graph.nodeCount();
        if (dpForward.length <= slot) {
            dpForward = Arrays.copyOf(dpForward, slot + 1);
            dpBackward = Arrays.copyOf(dpBackward, slot + 1);
        }
        if (dpForward[slot] == null) {
            dpForward[slot] = new float[n];
            dpBackward[slot] = new float[n];
        }
        fill(search.fwd, ends.sourceSegments, fp, dpForward[slot]);
        fill(search.bwd, ends.targetSegments, fp, dpBackward[slot]);
    }

    private void fill(TwoWaySearch.Side side, EdgePath.Segment[] rootSegments, RouteFootprint fp, float[] dp) {
        float[] rootShare = new float[rootSegments.length];
        for (int i = 0; i < rootSegments.length; i++) {
            EdgePath.Segment s = rootSegments[i];
            rootShare[i] = s == null ? 0 : (float) fp.sharedM(s.edge(), s.from(), s.to());
        }
        IntList order = side.order;
        for (int i = 0; i < order.size(); i++) {
            int v = order.get(i);
            if (!search.isCandidate(v)) {
                // only candidates are looked up, and their tree ancestors are candidates; 0 keeps the value a lower
                // bound should rounding ever drop an ancestor
                dp[v] = 0;
                continue;
            }
            int p = side.parent[v];
            float value;
            if (p < 0) {
                value = rootShare[-1 - p];
            } else {
                int prev = side.isBackward() ? graph.target(p) : graph.source(p);
                value = dp[prev] + (float) fp.sharedM(p, 0, 1);
            }
            dp[v] = value;
        }
    }

    /** @return the route through v: start segment, forward tree path, backward tree path, end segment */
    private EdgePath extract(RouteEnds ends, int v) {
        TwoWaySearch.Side f = search.fwd;
        TwoWaySearch.Side b = search.bwd;
        IntList fEdges = new IntList();
        int x = v;
        int p = f.parent[x];
        while (p >= 0) {
            fEdges.add(p);
            x = graph.source(p);
            p = f.parent[x];
        }
        List<EdgePath.Segment> segs = new ArrayList<>();
        EdgePath.Segment first = ends.sourceSegments[-1 - p];
        if (first != null) {
            segs.add(first);
        }
        for (int i = fEdges.size() - 1; i >= 0; i--) {
            segs.add(new EdgePath.Segment(fEdges.get(i), 0, 1));
        }
        x = v;
        p = b.parent[x];
        while (p >= 0) {
            segs.add(new EdgePath.Segment(p, 0, 1));
            x = graph.target(p);
            p = b.parent[x];
        }
        EdgePath.Segment last = ends.targetSegments[-1 - p];
        if (last != null) {
            segs.add(last);
        }
        return EdgePath.of(weighting, segs, search.settledCount());
    }

    /** @return true when the route passes a node twice or covers a piece of an edge (either way) twice */
    boolean hasLoop(EdgePath p) {
        stamp++;
        if (stamp == Integer.MAX_VALUE) {
            Arrays.fill(nodeStamp, 0);
            stamp = 1;
        }
        for (int n : p.nodes()) {
            if (nodeStamp[n] == stamp) {
                return true;
            }
            nodeStamp[n] = stamp;
        }
        // whole edges driven twice repeat a node; only partial end pieces can overlap another piece unseen
        List<EdgePath.Segment> segs = p.segments();
        for (int i = 0; i < segs.size(); i++) {
            EdgePath.Segment s = segs.get(i);
            if (s.from() <= 0 && s.to() >= 1) {
                continue;
            }
            int e = s.edge();
            int r = graph.reverseEdge(e);
            for (int j = 0; j < segs.size(); j++) {
                EdgePath.Segment o = segs.get(j);
                if (j == i || (o.edge() != e && o.edge() != r)) {
                    continue;
                }
                double a = s.from();
                double z = s.to();
                double oa = o.edge() == e ? o.from() : 1 - o.to();
                double oz = o.edge() == e ? o.to() : 1 - o.from();
                if (Math.min(z, oz) - Math.max(a, oa) > EPS) {
                    return true;
                }
            }
        }
        return false;
    }

    /**
     * The T-test: the piece of cost alpha * d centred on the via node (clipped to the route) must be a shortest
     * path between its end points.
     */
    private LocalOptimality tTest(Query q, EdgePath p, Candidate cand) {
        double d = q.d;
        double half = params.localOptimality() * d / 2;
        double xv = search.fwd.weight[cand.via];
        double a = Math.max(0, xv - half);
        double b = Math.min(p.weight(), xv + half);
        if (b - a <= EPS * Math.max(1, d)) {
            return LocalOptimality.PASSED;
        }
        double pStart = search.fwd.weight[cand.start];
        double pEnd = search.fwd.weight[cand.end];
        double tol = EPS * Math.max(1, d);
        if (pStart <= a + tol && pEnd >= b - tol) {
            return LocalOptimality.PASSED;  // a piece of one shortest path tree path is a shortest path
        }
        // a piece of the window that is no shortest path fails the whole window: first test the small piece
        // over the two edges at v (a few dozen nodes to search), which rejects most kinks of grid-like terrain
        int pe = search.fwd.parent[cand.via];
        int be = search.bwd.parent[cand.via];
        if (q.localSearches >= params.maxLocalSearches()) {
            return LocalOptimality.UNDECIDED;
        }
        if (pe >= 0 && be >= 0) {
            double small = Math.max(weighting.weight(pe), weighting.weight(be)) * (1 + 1e-6);
            if (small < 0.5 * half && !isShortest(q, p, Math.max(0, xv - small), Math.min(p.weight(), xv + small),
                    tol)) {
                return LocalOptimality.FAILED;
            }
            if (q.localSearches >= params.maxLocalSearches()) {
                return LocalOptimality.UNDECIDED;
            }
        }
        return isShortest(q, p, a, b, tol) ? LocalOptimality.PASSED : LocalOptimality.FAILED;
    }

    /** @return true when the route's piece between the costs a and b from its start is a shortest path */
    private boolean isShortest(Query q, EdgePath p, double a, double b, double tol) {
        Snap sa = pointAt(p, a);
        Snap sb = pointAt(p, b);
        q.localSearches++;
        EdgePath shortest = localRouter.route(sa, sb);
        return shortest != null && shortest.weight() >= (b - a) - tol - 1e-7 * (b - a);
    }

    /** @return the point of the route at the given cost from its start, as a snap for the router */
    private Snap pointAt(EdgePath p, double cost) {
        double acc = 0;
        List<EdgePath.Segment> segs = p.segments();
        for (int i = 0; i < segs.size(); i++) {
            EdgePath.Segment s = segs.get(i);
            double w = weighting.weight(s.edge());
            double sw = s.share() * w;
            if (acc + sw >= cost || i == segs.size() - 1) {
                double f = w > 0 ? s.from() + (cost - acc) / w : s.from();
                f = Math.max(s.from(), Math.min(s.to(), f));
                // only edge and fraction matter for routing; the position fields are not used
                return new Snap(s.edge(), f, Double.NaN, Double.NaN, Double.NaN, Double.NaN, 0);
            }
            acc += sw;
        }
        throw new IllegalStateException("empty route");
    }
}
