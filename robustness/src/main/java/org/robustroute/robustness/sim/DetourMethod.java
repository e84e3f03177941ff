package org.robustroute.robustness.sim;

/** How the detour of each block is searched. Both give the same penalties; only their speed differs. */
public enum DetourMethod {
    /** A* with the open graph's distance to the destination as heuristic and the clean-node early exit. */
    FAST,
    /** One full Dijkstra per block: the reference the fast method is checked and timed against. */
    NAIVE
}
