package org.robustroute.graph.alt;

import java.util.ArrayList;
import java.util.List;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.routing.EdgePath;
import org.robustroute.graph.routing.Snap;

/**
 * The ends of a query as search roots, the way {@link org.robustroute.graph.routing.Router} treats snapped
 * points: a point on edge u-&gt;v starts the forward search at v with the cost of the rest of the edge (and at u,
 * over the reverse edge, with the cost of the way back); each root remembers the partial edge that leads to it.
 */
final class RouteEnds {
    final int[] sourceNodes;
    final double[] sourceCosts;
    /** Partial segment from the start point to each source node, null when the start is the node itself. */
    final EdgePath.Segment[] sourceSegments;
    final int[] targetNodes;
    final double[] targetCosts;
    /** Partial segment from each target node to the destination point, null when the node is the destination. */
    final EdgePath.Segment[] targetSegments;
    /** The route along a single edge when both points lie on it in travel order, else null. */
    final List<EdgePath.Segment> direct;
    final double directCost;

    private RouteEnds(List<Root> src, List<Root> dst, List<EdgePath.Segment> direct, double directCost) {
        sourceNodes = src.stream().mapToInt(Root::node).toArray();
        sourceCosts = src.stream().mapToDouble(Root::cost).toArray();
        sourceSegments = src.stream().map(Root::segment).toArray(EdgePath.Segment[]::new);
        targetNodes = dst.stream().mapToInt(Root::node).toArray();
        targetCosts = dst.stream().mapToDouble(Root::cost).toArray();
        targetSegments = dst.stream().map(Root::segment).toArray(EdgePath.Segment[]::new);
        this.direct = direct;
        this.directCost = directCost;
    }

    private record Root(int node, double cost, EdgePath.Segment segment) {
    }

    static RouteEnds of(Graph g, int from, int to) {
        List<Root> dst = new ArrayList<>();
        for (int n : g.arrivals(to)) {
            dst.add(new Root(n, 0, null));
        }
        return new RouteEnds(List.of(new Root(g.baseNode(from), 0, null)), dst,
                from == to ? List.of() : null, from == to ? 0 : Double.POSITIVE_INFINITY);
    }

    static RouteEnds of(Weighting w, Snap a, Snap b) {
        Graph g = w.graph();
        int ea = g.baseEdge(a.edge());
        int eaRev = g.reverseEdge(ea);
        int eb = g.baseEdge(b.edge());
        int ebRev = g.reverseEdge(eb);
        double fa = a.fraction();
        double fb = b.fraction();
        List<Root> src = new ArrayList<>();
        addRoot(src, g.target(ea), (1 - fa) * w.weight(ea), new EdgePath.Segment(ea, fa, 1));
        if (eaRev >= 0) {
            addRoot(src, g.target(eaRev), fa * w.weight(eaRev), new EdgePath.Segment(eaRev, 1 - fa, 1));
        } else if (fa <= 0) {
            addRoot(src, g.source(ea), 0, null);
        }
        List<Root> dst = new ArrayList<>();
        // the destination edge may be entered in any turn state: each twin is a target
        for (int t : g.edgeTwins(eb)) {
            addRoot(dst, g.source(t), fb * w.weight(t), new EdgePath.Segment(t, 0, fb));
        }
        if (ebRev >= 0) {
            for (int t : g.edgeTwins(ebRev)) {
                addRoot(dst, g.source(t), (1 - fb) * w.weight(t), new EdgePath.Segment(t, 0, 1 - fb));
            }
        } else if (fb >= 1) {
            for (int n : g.arrivals(g.target(eb))) {
                addRoot(dst, n, 0, null);
            }
        }
        List<EdgePath.Segment> direct = null;
        double directCost = Double.POSITIVE_INFINITY;
        for (int e : new int[]{ea, eaRev}) {
            if (e < 0 || !(w.weight(e) < Double.POSITIVE_INFINITY)) {
                continue;
            }
            double from = e == ea ? fa : 1 - fa;
            double to;
            if (e == eb) {
                to = fb;
            } else if (e == ebRev) {
                to = 1 - fb;
            } else {
                continue;
            }
            double cost = (to - from) * w.weight(e);
            if (to >= from && cost < directCost) {
                directCost = cost;
                direct = to > from ? List.of(new EdgePath.Segment(e, from, to)) : List.of();
            }
        }
        return new RouteEnds(src, dst, direct, directCost);
    }

    private static void addRoot(List<Root> roots, int node, double cost, EdgePath.Segment seg) {
        if (!(cost < Double.POSITIVE_INFINITY)) {
            return;
        }
        roots.add(new Root(node, cost, seg != null && seg.share() > 0 ? seg : null));
    }
}
