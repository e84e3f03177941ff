package org.robustroute.graph;

import java.util.Locale;

/**
 * OSM {@code highway=*} class of a road edge. Terrain and link edges carry {@link #NONE}.
 * Default speeds per class live in {@code config/roads.yaml}, not here.
 */
public enum RoadClass {
    NONE, MOTORWAY, MOTORWAY_LINK, TRUNK, TRUNK_LINK, PRIMARY, PRIMARY_LINK, SECONDARY, SECONDARY_LINK,
    TERTIARY, TERTIARY_LINK, UNCLASSIFIED, RESIDENTIAL, LIVING_STREET, SERVICE, ROAD, TRACK;

    private static final RoadClass[] VALUES = values();

    /** @return the class with the given ordinal, as stored in graph arrays */
    public static RoadClass of(int ordinal) {
        return VALUES[ordinal];
    }

    /** @return the OSM tag value, for example {@code motorway_link} */
    public String osmValue() {
        return name().toLowerCase(Locale.ROOT);
    }

    /**
     * @param highway an OSM {@code highway} value
     * @return the class, or null when the value is not one of these classes
     */
    public static RoadClass fromOsm(String highway) {
        if (highway == null) {
            return null;
        }
        for (RoadClass c : VALUES) {
            if (c != NONE && c.osmValue().equals(highway)) {
                return c;
            }
        }
        return null;
    }
}
