package org.robustroute.robustness.sim;

import java.util.ArrayList;
import java.util.List;
import org.robustroute.graph.Graph;
import org.robustroute.graph.routing.EdgePath;

/**
 * Turns one block into a {@link BlockVerdict} under a penalty model, with either detour solver. Both solvers see
 * exactly the same search ends, so they can only differ in the cost they find.
 * <p>
 * Rules at the route's ends, the same for both models:
 * <ul>
 * <li>The block affects the route only when a piece of the route actually touches it; otherwise the penalty is 0
 * (the planned route still works and nothing can be cheaper than planned).</li>
 * <li>The start lies inside the block: the vehicle is standing in it when it appears. It may leave along its own
 * start edge, either way (those two pieces stay open); every other closed edge stays closed. Both models then
 * re-plan from the start. Likewise a destination inside the block may be entered along its own edge.</li>
 * <li>The start lies outside the block but its start edge is closed: only the pieces of that edge that touch the
 * block close (a block 200 m ahead on the start edge lets the vehicle turn back, not drive through).</li>
 * <li>An alternative route may cost more than the best route avoiding the block; the penalty is clamped at 0 rather
 * than reported as a gain, since it measures what the block costs the planned trip.</li>
 * </ul>
 */
final class BlockEvaluator {
    private BlockEvaluator() {
    }

    static BlockVerdict evaluate(RouteContext ctx, Roadblock block, int[] closedEdges, PenaltyModel model,
                                 DetourSolver solver) {
        BlockedWeighting blocked = new BlockedWeighting(ctx.weighting, closedEdges);
        int[] closed = blocked.closedEdges();
        int first = firstTouchedSegment(ctx, block, blocked);
        if (first < 0) {
            return BlockVerdict.unaffected(closed);
        }
        Graph g = ctx.graph;
        SearchEndpoints targets = underBlock(g, ctx.destination, block, blocked,
                block.contains(ctx.endLat, ctx.endLon));
        SearchEndpoints sources;
        double prefix;
        double along;
        if (model == PenaltyModel.DISCOVERED && first > 0 && ctx.nodeBefore[first] >= 0) {
            sources = SearchEndpoints.node(ctx.nodeBefore[first]);
            prefix = ctx.costToNodeBefore[first];
            along = ctx.alongToNodeBefore[first];
        } else {
            sources = underBlock(g, ctx.start, block, blocked, block.contains(ctx.startLat, ctx.startLon));
            prefix = 0;
            along = 0;
        }
        Detour d = solver.solve(ctx, sources, targets, blocked);
        if (!d.found()) {
            return new BlockVerdict(closed, true, Double.POSITIVE_INFINITY, true, along, null, d.settled());
        }
        double penalty = Math.max(0, prefix + d.cost() - ctx.routeCost);
        List<EdgePath.Segment> segs = new ArrayList<>();
        EdgePath.Segment head = sources.pieces()[d.sourceIndex()];
        if (head != null) {
            segs.add(head);
        }
        for (int e : d.edges()) {
            segs.add(new EdgePath.Segment(e, 0, 1));
        }
        EdgePath.Segment tail = targets.pieces()[d.targetIndex()];
        if (tail != null) {
            segs.add(tail);
        }
        segs.removeIf(s -> s.share() <= 0);
        EdgePath detour = EdgePath.of(ctx.weighting, segs, d.settled());
        return new BlockVerdict(closed, true, penalty, false, along, detour, d.settled());
    }

    /** @return index of the first route segment that touches the block, -1 when none does */
    static int firstTouchedSegment(RouteContext ctx, Roadblock block, BlockedWeighting blocked) {
        for (int i = 0; i < ctx.segments.size(); i++) {
            EdgePath.Segment s = ctx.segments.get(i);
            if (blocked.isClosed(s.edge())
                    && (s.from() <= 0 && s.to() >= 1 || block.crossesEdgePart(ctx.graph, s.edge(), s.from(), s.to()))) {
                return i;
            }
        }
        return -1;
    }

    /** @return the ends with the pieces the block touches closed, unless the end point lies inside the block */
    private static SearchEndpoints underBlock(Graph g, SearchEndpoints open, Roadblock block,
                                              BlockedWeighting blocked, boolean endInside) {
        if (endInside) {
            return open;
        }
        double[] costs = open.costs().clone();
        for (int i = 0; i < costs.length; i++) {
            EdgePath.Segment p = open.pieces()[i];
            if (p != null && blocked.isClosed(p.edge()) && block.crossesEdgePart(g, p.edge(), p.from(), p.to())) {
                costs[i] = Double.POSITIVE_INFINITY;
            }
        }
        return open.withCosts(costs);
    }
}
