package org.robustroute.graph.routing;

import java.util.ArrayList;
import java.util.List;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Weighting;

/**
 * Routes between snapped points, which may lie part-way along edges, and through ordered via points. Not
 * thread-safe (it reuses its algorithm's work arrays).
 */
public final class Router {
    private final Weighting weighting;
    private final RoutingAlgorithm algorithm;

    /** A router whose landmark searches evaluate all the graph's landmarks. */
    public Router(Weighting weighting, AlgorithmKind kind) {
        this(weighting, kind.create(weighting));
    }

    /**
     * @param activeLandmarks how many landmarks {@code alt} and {@code bialt} evaluate per query, those that bound
     *                        its cost best ({@link RoutingConfig#activeLandmarks()}); the others ignore it
     */
    public Router(Weighting weighting, AlgorithmKind kind, int activeLandmarks) {
        this(weighting, kind.create(weighting, activeLandmarks));
    }

    public Router(Weighting weighting, RoutingAlgorithm algorithm) {
        this.weighting = weighting;
        this.algorithm = algorithm;
    }

    public Weighting weighting() {
        return weighting;
    }

    /** @return the fastest (cheapest) path from a to b, or null when b cannot be reached from a */
    public EdgePath route(Snap a, Snap b) {
        Graph g = weighting.graph();
        // a snap may land on a turn-state copy of an edge (same geometry): start from the edge itself
        int ea = g.baseEdge(a.edge());
        int eaRev = g.reverseEdge(ea);
        int eb = g.baseEdge(b.edge());
        int ebRev = g.reverseEdge(eb);
        double fa = a.fraction();
        double fb = b.fraction();

        EdgePath direct = directOnSameEdge(ea, fa, eb, fb, ebRev);
        if (direct == null && eaRev >= 0) {
            direct = directOnSameEdge(eaRev, 1 - fa, eb, fb, ebRev);
        }

        // sources: 0 = ahead along ea, 1 = back along its reverse
        int[] srcNodes = {g.target(ea), eaRev >= 0 ? g.target(eaRev) : g.source(ea)};
        double[] srcW = {(1 - fa) * weighting.weight(ea),
                eaRev >= 0 ? fa * weighting.weight(eaRev) : (fa == 0 ? 0 : Double.POSITIVE_INFINITY)};
        // targets: enter eb at its source, or its reverse at eb's target; each in every turn state (edge twins)
        int[] fwdTwins = g.edgeTwins(eb);
        int[] revTwins = ebRev >= 0 ? g.edgeTwins(ebRev) : g.arrivals(g.target(eb));
        int[] dstNodes = new int[fwdTwins.length + revTwins.length];
        double[] dstW = new double[dstNodes.length];
        int[] dstEdge = new int[dstNodes.length];
        for (int i = 0; i < fwdTwins.length; i++) {
            dstNodes[i] = g.source(fwdTwins[i]);
            dstW[i] = fb * weighting.weight(fwdTwins[i]);
            dstEdge[i] = fwdTwins[i];
        }
        for (int i = 0; i < revTwins.length; i++) {
            int k = fwdTwins.length + i;
            dstNodes[k] = ebRev >= 0 ? g.source(revTwins[i]) : revTwins[i];
            dstW[k] = ebRev >= 0 ? (1 - fb) * weighting.weight(revTwins[i]) : (fb == 1 ? 0 : Double.POSITIVE_INFINITY);
            dstEdge[k] = ebRev >= 0 ? revTwins[i] : -1;
        }
        SearchResult r = algorithm.search(new SearchEnds(srcNodes, srcW, dstNodes, dstW));
        if (!r.found() || !(r.weight() < Double.POSITIVE_INFINITY)) {
            return direct;
        }
        if (direct != null && direct.weight() <= r.weight()) {
            return direct;
        }
        List<EdgePath.Segment> segs = new ArrayList<>();
        if (r.sourceIndex() == 0) {
            segs.add(new EdgePath.Segment(ea, fa, 1));
        } else if (eaRev >= 0) {
            segs.add(new EdgePath.Segment(eaRev, 1 - fa, 1));
        }
        for (int e : r.edges()) {
            segs.add(new EdgePath.Segment(e, 0, 1));
        }
        int last = dstEdge[r.targetIndex()];
        if (r.targetIndex() < fwdTwins.length) {
            segs.add(new EdgePath.Segment(last, 0, fb));
        } else if (last >= 0) {
            segs.add(new EdgePath.Segment(last, 0, 1 - fb));
        }
        segs.removeIf(s -> s.share() <= 0);
        return EdgePath.of(weighting, segs, r.visited());
    }

    /** A path along one edge when both points lie on it in travel order, else null. */
    private EdgePath directOnSameEdge(int edge, double from, int eb, double fb, int ebRev) {
        double to;
        if (edge == eb) {
            to = fb;
        } else if (edge == ebRev) {
            to = 1 - fb;
        } else {
            return null;
        }
        if (to < from || weighting.weight(edge) == Double.POSITIVE_INFINITY) {
            return null;
        }
        List<EdgePath.Segment> segs = new ArrayList<>();
        if (to > from) {
            segs.add(new EdgePath.Segment(edge, from, to));
        }
        return EdgePath.of(weighting, segs, 0);
    }

    /**
     * @param points start, via points in order, destination (at least two)
     * @return the legs joined, or null when a leg has no path
     */
    public EdgePath routeVia(List<Snap> points) {
        List<EdgePath> legs = routeLegs(points);
        return legs == null ? null : EdgePath.concat(weighting, legs);
    }

    /** @return one path per consecutive pair of points, or null when a leg has no path */
    public List<EdgePath> routeLegs(List<Snap> points) {
        if (points.size() < 2) {
            throw new IllegalArgumentException("a route needs at least a start and a destination");
        }
        List<EdgePath> legs = new ArrayList<>();
        for (int i = 1; i < points.size(); i++) {
            EdgePath leg = route(points.get(i - 1), points.get(i));
            if (leg == null) {
                return null;
            }
            legs.add(leg);
        }
        return legs;
    }

    /** @return the cheapest node-to-node path, or null when unreachable */
    public EdgePath route(int from, int to) {
        Graph g = weighting.graph();
        int[] targets = g.arrivals(to);
        SearchResult r = algorithm.search(new SearchEnds(new int[]{g.baseNode(from)}, new double[]{0}, targets,
                new double[targets.length]));
        return r.found() ? EdgePath.ofEdges(weighting, r.edges(), r.visited()) : null;
    }
}
