package org.robustroute.robustness.sim;

/**
 * The cheapest way around a block found by a {@link DetourSolver}, or the proof that there is none.
 *
 * @param cost        total cost from the chosen source to the destination, end costs included, weighting units
 * @param edges       the graph edges between the chosen source node and target node, in travel order
 * @param sourceIndex index of the source used in the sources given
 * @param targetIndex index of the target used in the targets given
 * @param settled     nodes the search settled (a measure of its work)
 */
record Detour(double cost, int[] edges, int sourceIndex, int targetIndex, int settled) {

    /** @return the outcome of a search that found no way to the destination, with its work */
    static Detour unreachable(int settled) {
        return new Detour(Double.POSITIVE_INFINITY, new int[0], -1, -1, settled);
    }

    /** @return true when a way to the destination was found */
    boolean found() {
        return cost < Double.POSITIVE_INFINITY;
    }
}
