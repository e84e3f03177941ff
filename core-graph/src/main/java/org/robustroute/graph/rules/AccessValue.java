package org.robustroute.graph.rules;

import java.util.Locale;

/**
 * What an OSM access tag value means for a vehicle of the tagged category (wiki.openstreetmap.org/wiki/Key:access).
 * These are OSM tagging conventions; which tag counts for which vehicle is config ({@code config/access.yaml}).
 */
public enum AccessValue {
    /** yes, designated, permissive, official, discouraged: open. */
    YES,
    /** no, use_sidepath: closed. */
    NO,
    /** private: open only to a vehicle holding the {@code private} permit. */
    PRIVATE,
    /** destination, customers: open at the start or end of a route only. */
    DESTINATION,
    /** delivery: open to goods vehicles at the ends of a route, like destination. */
    DELIVERY,
    /** agricultural: open only to a vehicle with the {@code agricultural} permit. */
    AGRICULTURAL,
    /** forestry: open only to a vehicle with the {@code forestry} permit. */
    FORESTRY,
    /** emergency: open only to a vehicle with the {@code emergency} permit. */
    EMERGENCY;

    private static final AccessValue[] VALUES = values();

    /** @return the value with the given ordinal, as stored in the rule table */
    public static AccessValue of(int ordinal) {
        return VALUES[ordinal];
    }

    /**
     * @param osm a tag value such as {@code yes}, {@code Private} or {@code agricultural;forestry} (the first
     *            part of a list is read)
     * @return the meaning, or null when the value is not understood
     */
    public static AccessValue parse(String osm) {
        if (osm == null) {
            return null;
        }
        String v = osm.trim().toLowerCase(Locale.ROOT);
        int semi = v.indexOf(';');
        if (semi >= 0) {
            v = v.substring(0, semi).trim();
        }
        switch (v) {
            case "yes":
            case "designated":
            case "permissive":
            case "official":
            case "discouraged":
                return YES;
            case "no":
            case "use_sidepath":
                return NO;
            case "private":
            case "permit":
                return PRIVATE;
            case "destination":
            case "customers":
                return DESTINATION;
            case "delivery":
                return DELIVERY;
            case "agricultural":
                return AGRICULTURAL;
            case "forestry":
                return FORESTRY;
            case "emergency":
                return EMERGENCY;
            default:
                return null;
        }
    }

    /** @return the OSM spelling, for messages */
    public String osm() {
        return name().toLowerCase(Locale.ROOT);
    }
}
