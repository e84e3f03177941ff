package org.robustroute.graph;

/** What a graph node stands for. */
public enum NodeKind {
    /** An OSM junction or way end. */
    ROAD,
    /** A cell centre of the off-road terrain grid. */
    TERRAIN;

    private static final NodeKind[] VALUES = values();

    /** @return the kind with the given ordinal, as stored in graph arrays */
    public static NodeKind of(int ordinal) {
        return VALUES[ordinal];
    }
}
