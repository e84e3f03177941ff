package org.robustroute.robustness.sim;

/**
 * Finds the cheapest path from any source to any target in a blocked graph. One instance per thread: it keeps its
 * work arrays between searches.
 */
interface DetourSolver {
    /**
     * @param route   the route being simulated (its backward tree serves as heuristic where the solver uses one)
     * @param sources where the search may start, with costs under this block
     * @param targets where it may end, with costs under this block
     * @param blocked the weighting with the block's edges closed
     * @return the detour, or {@link Detour#unreachable} when no target can be reached
     */
    Detour solve(RouteContext route, SearchEndpoints sources, SearchEndpoints targets, BlockedWeighting blocked);
}
