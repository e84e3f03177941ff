package org.robustroute.graph;

/** LAS 1.4 classification codes used for land classes of terrain and link edges. */
public final class LasClass {
    /** No class known (road edges). */
    public static final int NONE = 0;
    public static final int UNCLASSIFIED = 1;
    public static final int GROUND = 2;
    public static final int LOW_VEGETATION = 3;
    public static final int MEDIUM_VEGETATION = 4;
    public static final int HIGH_VEGETATION = 5;
    public static final int BUILDING = 6;
    public static final int WATER = 9;
    public static final int ROAD_SURFACE = 11;
    public static final int BRIDGE_DECK = 17;

    private LasClass() {
    }
}
