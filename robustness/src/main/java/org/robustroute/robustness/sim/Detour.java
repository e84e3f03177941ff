package org.robustroute.robustness.sim;

/**
 * The cheapest way around a block found by a {@link DetourSolver}.
 *
 * @param cost        total cost from the chosen source to the destination, end costs included, weighting units
 * @param edges       the graph edges between the chosen source node and target node, in travel order
 * @param sourceIndex index of the source used in the sources given
 * @param targetIndex index of the target used in the targets given
 * @param settled     nodes the search settled (a measure of its work)
 */
record Detour(double cost, int[] edges, int sourceIndex, int targetIndex, int settled) {
}
