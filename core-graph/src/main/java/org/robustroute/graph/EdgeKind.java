package org.robustroute.graph;

/** What a directed graph edge stands for. */
public enum EdgeKind {
    /** A stretch of OSM road between two junctions. */
    ROAD,
    /** A straight segment between two neighbouring terrain grid nodes. */
    TERRAIN,
    /** A straight segment joining a road node to a nearby terrain node. */
    LINK;

    private static final EdgeKind[] VALUES = values();

    /** @return the kind with the given ordinal, as stored in graph arrays */
    public static EdgeKind of(int ordinal) {
        return VALUES[ordinal];
    }

    /** @return true for edges that leave the road network (terrain and link edges) */
    public boolean isOffRoad() {
        return this != ROAD;
    }
}
