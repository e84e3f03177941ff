package org.robustroute.graph.osm;

import java.util.Locale;
import java.util.Map;
import org.robustroute.graph.EdgeFlags;
import org.robustroute.graph.RoadClass;

/**
 * How the OSM tags of a way are read: whether it is an area, in which direction, on which surface, and under
 * which name. These are OSM tagging conventions (wiki.openstreetmap.org), not tunable parameters.
 */
final class WayTags {
    /** Travel directions a way allows, relative to its node order. */
    enum Direction { BOTH, FORWARD, BACKWARD, NONE }

    private WayTags() {
    }

    /** @return true for {@code area=yes}: a square or parking lot outline, not a road line */
    static boolean isArea(Map<String, String> tags) {
        return "yes".equals(tags.get("area"));
    }

    /** @return true for {@code junction=roundabout} and {@code junction=circular} */
    static boolean isRoundabout(Map<String, String> tags) {
        String j = tags.get("junction");
        return "roundabout".equals(j) || "circular".equals(j);
    }

    /**
     * Reads {@code oneway}. {@code yes/true/1} is forward, {@code -1/reverse} backward, {@code no/false/0} and
     * {@code alternating} (one lane, both directions take turns) both ways. {@code reversible} (direction
     * changes by time of day) gives {@link Direction#NONE}: a plan can rely on neither direction, so the way is
     * left out. Without the tag, roundabouts, motorways and motorway links are one-way (implied by OSM).
     *
     * @return the direction, or null for a value not listed above (the caller warns and uses both ways)
     */
    static Direction direction(Map<String, String> tags, RoadClass c) {
        String ow = tags.get("oneway");
        if (ow == null) {
            boolean implied = isRoundabout(tags) || c == RoadClass.MOTORWAY || c == RoadClass.MOTORWAY_LINK;
            return implied ? Direction.FORWARD : Direction.BOTH;
        }
        switch (ow.trim().toLowerCase(Locale.ROOT)) {
            case "yes":
            case "true":
            case "1":
                return Direction.FORWARD;
            case "-1":
            case "reverse":
                return Direction.BACKWARD;
            case "no":
            case "false":
            case "0":
            case "alternating":
                return Direction.BOTH;
            case "reversible":
                return Direction.NONE;
            default:
                return null;
        }
    }

    /** @return {@link EdgeFlags} for bridge, tunnel, ford and roundabout */
    static int flags(Map<String, String> tags) {
        int f = 0;
        if (isSet(tags.get("bridge"))) {
            f |= EdgeFlags.BRIDGE;
        }
        if (isSet(tags.get("tunnel"))) {
            f |= EdgeFlags.TUNNEL;
        }
        if (isSet(tags.get("ford"))) {
            f |= EdgeFlags.FORD;
        }
        if (isRoundabout(tags)) {
            f |= EdgeFlags.ROUNDABOUT;
        }
        return f;
    }

    /** @return true for a tag such as {@code bridge=yes|viaduct|...}, false when absent or {@code no} */
    static boolean isSet(String v) {
        if (v == null) {
            return false;
        }
        String s = v.trim().toLowerCase(Locale.ROOT);
        return !s.isEmpty() && !s.equals("no") && !s.equals("false") && !s.equals("0");
    }

    /** @return "ref name" (for example "B 22 Bayreuther Straße"), either part alone, or null */
    static String name(Map<String, String> tags) {
        String ref = blankToNull(tags.get("ref"));
        String name = blankToNull(tags.get("name"));
        if (ref != null && name != null) {
            return ref + " " + name;
        }
        return ref != null ? ref : name;
    }

    private static String blankToNull(String s) {
        if (s == null) {
            return null;
        }
        String t = s.trim();
        return t.isEmpty() ? null : t;
    }
}
