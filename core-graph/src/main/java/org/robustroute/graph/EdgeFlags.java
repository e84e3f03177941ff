package org.robustroute.graph;

/** Bit flags of an edge, combined in {@link Graph#flags(int)}. */
public final class EdgeFlags {
    /** The edge is on a bridge ({@code bridge=*} other than no). */
    public static final int BRIDGE = 1;
    /** The edge is in a tunnel. */
    public static final int TUNNEL = 1 << 1;
    /** The edge fords a stream ({@code ford=yes}). */
    public static final int FORD = 1 << 2;
    /** The edge crosses water pixels (class 9): only thick ice opens it. */
    public static final int WATER = 1 << 3;
    /** The edge is part of a roundabout. */
    public static final int ROUNDABOUT = 1 << 4;
    /** The OSM way is one-way and this edge runs the allowed direction. */
    public static final int ONEWAY = 1 << 5;

    private EdgeFlags() {
    }
}
