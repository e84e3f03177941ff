package org.robustroute.graph.osm;

import java.util.Locale;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.robustroute.graph.RoadSpeeds;

/**
 * Reads OSM {@code maxspeed} values: numbers (km/h), numbers with a unit ({@code 50 mph}, {@code 10 knots},
 * {@code 30 km/h}), {@code none}, {@code walk}, the implicit country codes of {@code config/roads.yaml}
 * ({@code DE:urban}) and zone codes ({@code DE:zone30}, {@code DE:zone:30}). {@code signals} and
 * {@code variable} are valid but say nothing fixed: they give NaN without a warning. Anything else gives NaN and
 * a counted warning naming the way and the value.
 */
public final class MaxSpeedParser {
    private static final double KMH_PER_MPH = 1.609344;
    private static final double KMH_PER_KNOT = 1.852;
    /** Above this a value is a typo (km/h). */
    private static final double MAX_PLAUSIBLE_KMH = 300;
    private static final Pattern NUMBER =
            Pattern.compile("(\\d+(?:\\.\\d+)?)\\s*(km/h|kmh|kph|mph|knots)?", Pattern.CASE_INSENSITIVE);
    private static final Pattern CODE = Pattern.compile("[A-Za-z]{2}(?:-[A-Za-z0-9]+)?:[A-Za-z_:0-9]+");
    private static final Pattern ZONE = Pattern.compile("[A-Za-z]{2}(?:-[A-Za-z0-9]+)?:zone:?(\\d+)");

    private final RoadSpeeds speeds;
    private final ImportWarnings warnings;

    /**
     * @param speeds   holds the implicit codes
     * @param warnings receives a warning per value that cannot be read
     */
    public MaxSpeedParser(RoadSpeeds speeds, ImportWarnings warnings) {
        this.speeds = speeds;
        this.warnings = warnings;
    }

    /**
     * @param value the tag value, may be null
     * @param wayId the way carrying it, for the warning
     * @param key   the tag key ({@code maxspeed}, {@code maxspeed:forward}), for the warning
     * @return the speed in km/h, or NaN when absent, variable or unreadable
     */
    public double parse(String value, long wayId, String key) {
        if (value == null) {
            return Double.NaN;
        }
        String v = value.trim();
        String lower = v.toLowerCase(Locale.ROOT);
        if (lower.equals("signals") || lower.equals("variable")) {
            return Double.NaN;
        }
        if (lower.equals("none") || lower.equals("walk")) {
            return code(lower, value, wayId, key);
        }
        Matcher m = NUMBER.matcher(v);
        if (m.matches()) {
            double n = Double.parseDouble(m.group(1));
            String unit = m.group(2) == null ? "" : m.group(2).toLowerCase(Locale.ROOT);
            double kmh = unit.equals("mph") ? n * KMH_PER_MPH : unit.equals("knots") ? n * KMH_PER_KNOT : n;
            if (!(kmh > 0 && kmh <= MAX_PLAUSIBLE_KMH)) {
                return unreadable(value, wayId, key, "it is not a plausible speed");
            }
            return kmh;
        }
        if (CODE.matcher(v).matches()) {
            Double known = speeds.countryCodeKmh(v);
            if (known != null) {
                return known;
            }
            Matcher z = ZONE.matcher(v);
            if (z.matches()) {
                return Double.parseDouble(z.group(1));
            }
            return unreadable(value, wayId, key,
                    "the code is not listed under implicit_maxspeed_kmh in config/roads.yaml; add it there");
        }
        return unreadable(value, wayId, key, "expected a number, a number with mph/knots, none, walk or a code"
                + " such as DE:urban");
    }

    /**
     * @return the implicit code a way states without a {@code maxspeed} tag ({@code maxspeed:type},
     *         {@code source:maxspeed} or {@code zone:maxspeed}, for example {@code DE:rural}), or null when none
     *         of them holds a code (e.g. {@code source:maxspeed=sign})
     */
    static String implicitCode(java.util.Map<String, String> tags) {
        for (String k : new String[] {"maxspeed:type", "source:maxspeed", "zone:maxspeed"}) {
            String v = tags.get(k);
            if (v != null && CODE.matcher(v.trim()).matches()) {
                return v.trim();
            }
        }
        return null;
    }

    private double code(String code, String value, long wayId, String key) {
        Double known = speeds.countryCodeKmh(code);
        if (known != null) {
            return known;
        }
        return unreadable(value, wayId, key, "'" + code + "' is not listed under implicit_maxspeed_kmh in"
                + " config/roads.yaml; add it there");
    }

    private double unreadable(String value, long wayId, String key, String why) {
        warnings.warn("way " + wayId + ": cannot read " + key + "='" + value + "' (" + why
                + "); the road's class speed is used instead");
        return Double.NaN;
    }
}
