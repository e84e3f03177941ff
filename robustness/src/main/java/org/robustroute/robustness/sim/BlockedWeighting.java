package org.robustroute.robustness.sim;

import java.util.Arrays;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Weighting;

/**
 * A weighting with some edges closed: a closed edge costs +Infinity, every other edge costs what the wrapped
 * weighting says. Closing edges only makes distances longer, which is what makes the open graph's distances an
 * admissible and consistent A* heuristic in the blocked graph. Immutable.
 */
public final class BlockedWeighting implements Weighting {
    private final Weighting base;
    private final int[] closed;

    /**
     * @param base   the weighting of the open graph (vehicle and weather included)
     * @param closed ids of the closed edges, any order, duplicates allowed
     */
    public BlockedWeighting(Weighting base, int[] closed) {
        this.base = base;
        int[] c = closed.clone();
        Arrays.sort(c);
        this.closed = Arrays.stream(c).distinct().toArray();
    }

    /** @return the weighting of the open graph */
    public Weighting base() {
        return base;
    }

    /** @return the closed edge ids, ascending */
    public int[] closedEdges() {
        return closed.clone();
    }

    /** @return number of closed edges */
    public int closedCount() {
        return closed.length;
    }

    /** @return true when the edge is closed by the block */
    public boolean isClosed(int edge) {
        // a block closes a handful of edges: a binary search beats any per-edge table allocated per block
        return Arrays.binarySearch(closed, edge) >= 0;
    }

    @Override
    public Graph graph() {
        return base.graph();
    }

    @Override
    public double weight(int edge) {
        return isClosed(edge) ? Double.POSITIVE_INFINITY : base.weight(edge);
    }

    @Override
    public double time(int edge) {
        return isClosed(edge) ? Double.POSITIVE_INFINITY : base.time(edge);
    }

    @Override
    public double minWeightPerMetre() {
        return base.minWeightPerMetre();
    }

    @Override
    public String name() {
        return base.name() + "+blocked";
    }
}
