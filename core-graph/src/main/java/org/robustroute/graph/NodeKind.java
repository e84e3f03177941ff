package org.robustroute.graph;

/** What a graph node stands for. */
public enum NodeKind {
    /** An OSM junction or way end. */
    ROAD,
    /** A cell centre of the off-road terrain grid. */
    TERRAIN,
    /**
     * A turn-state copy of a road junction: the same place, reached over an edge after which some turns are banned
     * ({@link Graph#baseNode(int)}). Searches treat it as any node; ends of routes are placed at the junction.
     */
    TURN;

    private static final NodeKind[] VALUES = values();

    /** @return the kind with the given ordinal, as stored in graph arrays */
    public static NodeKind of(int ordinal) {
        return VALUES[ordinal];
    }
}
