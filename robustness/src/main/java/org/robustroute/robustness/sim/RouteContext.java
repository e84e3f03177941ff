package org.robustroute.robustness.sim;

import java.util.ArrayList;
import java.util.List;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.routing.EdgePath;
import org.robustroute.graph.routing.ShortestPathTree;

/**
 * Everything about one route that every block of it shares: its segments with their cost and distance from the
 * start, the search ends at its start and destination, and (for the fast method) the backward shortest-path tree
 * to the destination in the open graph. Immutable once built; shared by the worker threads.
 */
final class RouteContext {
    final Graph graph;
    final Weighting weighting;
    final EdgePath route;
    /** segments of positive length, in travel order */
    final List<EdgePath.Segment> segments;
    /** open cost of the route from the start to the start of segment i (i = size: the whole route) */
    final double[] costBefore;
    /** metres from the start to the start of segment i (i = size: the route's length) */
    final double[] alongBefore;
    /** the last graph node reached at or before the start of segment i, -1 when none (still on the start edge) */
    final int[] nodeBefore;
    /** route cost from the start to nodeBefore[i] */
    final double[] costToNodeBefore;
    /** metres from the start to nodeBefore[i] */
    final double[] alongToNodeBefore;
    final double routeCost;
    final double lengthM;
    final double startLat;
    final double startLon;
    final double endLat;
    final double endLon;
    /** start ends with open costs */
    final SearchEndpoints start;
    /** destination ends with open costs */
    final SearchEndpoints destination;
    private final ShortestPathTree tree;

    /**
     * @param withTree true to run the backward search the fast method needs
     * @throws IllegalArgumentException for an empty route or a route the weighting cannot drive
     */
    RouteContext(EdgePath route, Weighting weighting, boolean withTree) {
        this.graph = weighting.graph();
        if (route.graph() != graph) {
            throw new IllegalArgumentException("the route belongs to another graph than the weighting");
        }
        this.weighting = weighting;
        this.route = route;
        List<EdgePath.Segment> segs = new ArrayList<>();
        for (EdgePath.Segment s : route.segments()) {
            if (s.share() > 0) {
                segs.add(s);
            }
        }
        if (segs.isEmpty()) {
            throw new IllegalArgumentException("the route is empty (start and destination coincide)");
        }
        this.segments = List.copyOf(segs);
        int n = segs.size();
        costBefore = new double[n + 1];
        alongBefore = new double[n + 1];
        nodeBefore = new int[n];
        costToNodeBefore = new double[n];
        alongToNodeBefore = new double[n];
        int lastNode = -1;
        double lastCost = 0;
        double lastAlong = 0;
        for (int i = 0; i < n; i++) {
            EdgePath.Segment s = segs.get(i);
            if (s.from() <= 0) {
                lastNode = graph.source(s.edge());
                lastCost = costBefore[i];
                lastAlong = alongBefore[i];
            }
            nodeBefore[i] = lastNode;
            costToNodeBefore[i] = lastCost;
            alongToNodeBefore[i] = lastAlong;
            double w = weighting.weight(s.edge());
            costBefore[i + 1] = costBefore[i] + s.share() * w;
            alongBefore[i + 1] = alongBefore[i] + s.share() * graph.length(s.edge());
            if (s.to() >= 1) {
                lastNode = graph.target(s.edge());
                lastCost = costBefore[i + 1];
                lastAlong = alongBefore[i + 1];
            }
        }
        this.routeCost = costBefore[n];
        if (!(routeCost < Double.POSITIVE_INFINITY)) {
            throw new IllegalArgumentException("the route uses an edge the weighting '" + weighting.name()
                    + "' forbids; simulate it under the weighting it was planned with");
        }
        this.lengthM = alongBefore[n];
        double[][] line = route.polyline();
        startLat = line[0][0];
        startLon = line[1][0];
        endLat = line[0][line[0].length - 1];
        endLon = line[1][line[1].length - 1];
        this.start = startEnds(segs.get(0));
        this.destination = destinationEnds(segs.get(n - 1));
        this.tree = withTree
                ? new ShortestPathTree(weighting, true, destination.nodes(), destination.costs(),
                Double.POSITIVE_INFINITY)
                : null;
    }

    private SearchEndpoints startEnds(EdgePath.Segment first) {
        // the route starts on the edge itself, not on a turn-state copy of it
        int e = graph.baseEdge(first.edge());
        double f = first.from();
        List<Integer> nodes = new ArrayList<>();
        List<Double> costs = new ArrayList<>();
        List<EdgePath.Segment> pieces = new ArrayList<>();
        if (f <= 0) {
            add(nodes, costs, pieces, graph.source(e), 0, null);
        }
        add(nodes, costs, pieces, graph.target(e), (1 - f) * weighting.weight(e), new EdgePath.Segment(e, f, 1));
        int rev = graph.reverseEdge(e);
        if (rev >= 0 && f > 0) {
            add(nodes, costs, pieces, graph.target(rev), f * weighting.weight(rev), new EdgePath.Segment(rev, 1 - f, 1));
        }
        return toEndpoints(nodes, costs, pieces);
    }

    private SearchEndpoints destinationEnds(EdgePath.Segment last) {
        int e = last.edge();
        double t = last.to();
        List<Integer> nodes = new ArrayList<>();
        List<Double> costs = new ArrayList<>();
        List<EdgePath.Segment> pieces = new ArrayList<>();
        // a detour may reach the destination in any turn state: every turn-state twin of the edge is an end
        if (t >= 1) {
            for (int n : graph.arrivals(graph.target(e))) {
                add(nodes, costs, pieces, n, 0, null);
            }
        }
        for (int twin : graph.edgeTwins(e)) {
            add(nodes, costs, pieces, graph.source(twin), t * weighting.weight(twin), new EdgePath.Segment(twin, 0, t));
        }
        int rev = graph.reverseEdge(e);
        if (rev >= 0 && t < 1) {
            for (int twin : graph.edgeTwins(rev)) {
                add(nodes, costs, pieces, graph.source(twin), (1 - t) * weighting.weight(twin),
                        new EdgePath.Segment(twin, 0, 1 - t));
            }
        }
        return toEndpoints(nodes, costs, pieces);
    }

    private static void add(List<Integer> nodes, List<Double> costs, List<EdgePath.Segment> pieces, int node, double cost,
                            EdgePath.Segment piece) {
        nodes.add(node);
        costs.add(cost);
        pieces.add(piece);
    }

    private static SearchEndpoints toEndpoints(List<Integer> nodes, List<Double> costs, List<EdgePath.Segment> pieces) {
        int[] n = new int[nodes.size()];
        double[] c = new double[n.length];
        for (int i = 0; i < n.length; i++) {
            n[i] = nodes.get(i);
            c[i] = costs.get(i);
        }
        return new SearchEndpoints(n, c, pieces.toArray(new EdgePath.Segment[0]));
    }

    /** @return the backward tree to the destination in the open graph; only when built with the tree */
    ShortestPathTree backwardTree() {
        if (tree == null) {
            throw new IllegalStateException("route context built without the backward tree");
        }
        return tree;
    }

    /** @return {lat, lon} of the point {@code alongM} metres from the start along the route, degrees */
    double[] pointAt(double alongM) {
        int n = segments.size();
        double a = Math.max(0, Math.min(lengthM, alongM));
        int lo = 0;
        int hi = n - 1;
        while (lo < hi) {
            int mid = (lo + hi + 1) >>> 1;
            if (alongBefore[mid] <= a) {
                lo = mid;
            } else {
                hi = mid - 1;
            }
        }
        EdgePath.Segment s = segments.get(lo);
        double segLen = alongBefore[lo + 1] - alongBefore[lo];
        double t = segLen > 0 ? (a - alongBefore[lo]) / segLen : 0;
        double frac = s.from() + t * (s.to() - s.from());
        return org.robustroute.graph.EdgeGeometry.pointAt(graph, s.edge(), frac);
    }

    /** @return the route's polyline between two distances from its start, as {lats, lons}, degrees */
    double[][] polyline(double fromM, double toM) {
        org.robustroute.graph.util.DoubleList lats = new org.robustroute.graph.util.DoubleList();
        org.robustroute.graph.util.DoubleList lons = new org.robustroute.graph.util.DoubleList();
        double a = Math.max(0, fromM);
        double b = Math.min(lengthM, toM);
        for (int i = 0; i < segments.size() && alongBefore[i] <= b; i++) {
            double s0 = alongBefore[i];
            double s1 = alongBefore[i + 1];
            if (s1 < a || s1 <= s0) {
                continue;
            }
            EdgePath.Segment s = segments.get(i);
            double t0 = Math.max(0, (a - s0) / (s1 - s0));
            double t1 = Math.min(1, (b - s0) / (s1 - s0));
            double f0 = s.from() + t0 * s.share();
            double f1 = s.from() + t1 * s.share();
            org.robustroute.graph.EdgeGeometry.appendPart(graph, s.edge(), f0, f1, lats.size() > 0, lats, lons);
        }
        if (lats.size() == 0) {
            double[] p = pointAt(a);
            lats.add(p[0]);
            lons.add(p[1]);
        }
        return new double[][]{lats.toArray(), lons.toArray()};
    }
}
