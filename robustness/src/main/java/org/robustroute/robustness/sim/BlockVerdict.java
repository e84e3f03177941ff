package org.robustroute.robustness.sim;

import org.robustroute.graph.routing.EdgePath;

/**
 * What one roadblock does to one route.
 *
 * @param closedEdges   ids of the edges the block closes, ascending
 * @param affected      false when the route does not touch the block (penalty 0, no detour)
 * @param penalty       extra cost over the planned route, weighting units (seconds for time weightings);
 *                      +Infinity when {@code cut}
 * @param cut           true when the destination cannot be reached with the block in place
 * @param rerouteAlongM metres from the route's start to where the vehicle leaves the planned route: 0 for the
 *                      {@code known} model (or a block at the start), the last node before the block for
 *                      {@code discovered}
 * @param detour        the way from that point to the destination under the block, or null when unaffected or cut
 * @param settledNodes  nodes the detour search settled (its work)
 */
public record BlockVerdict(int[] closedEdges, boolean affected, double penalty, boolean cut, double rerouteAlongM,
                           EdgePath detour, int settledNodes) {

    /** @return the verdict for a block that leaves the route alone */
    static BlockVerdict unaffected(int[] closed) {
        return new BlockVerdict(closed, false, 0, false, 0, null, 0);
    }

    /** @return true when the block costs at most the tolerance, same units as the penalty; cut never is */
    public boolean within(double tolerance) {
        return !cut && penalty <= tolerance;
    }

    /** @return true when both verdicts close the same edges and send the vehicle the same way at the same cost */
    public boolean sameOutcome(BlockVerdict o) {
        if (!java.util.Arrays.equals(closedEdges, o.closedEdges) || affected != o.affected || cut != o.cut) {
            return false;
        }
        if (cut || !affected) {
            return true;
        }
        return penalty == o.penalty && rerouteAlongM == o.rerouteAlongM
                && java.util.Arrays.equals(detour.edges(), o.detour.edges());
    }
}
