package org.robustroute.graph.osm;

import java.util.Locale;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * Reads OSM {@code incline} values (MODELS.md section 3: the tagged grade wins over the DEM's): a percentage
 * ({@code 12%}, {@code -8 %}, {@code +5%}), a bare number (read as percent, the unit the OSM wiki documents first)
 * or an angle in degrees ({@code 5°}, {@code -3deg}). The sign is along the way's direction, positive uphill.
 * {@code up}, {@code down} and {@code yes} say which way the road climbs but not how steeply: they give NaN without
 * a warning, so that the DEM's grade stands. Anything else, and a grade steeper than 100 % (45 degrees, beyond
 * any road and any vehicle's climbing limit), gives NaN and a counted warning naming the way and the value.
 */
public final class InclineParser {
    /** Steeper than this (rise over run) is a typo: no road climbs more than 45 degrees. */
    private static final double MAX_PLAUSIBLE_GRADE = 1.0;
    private static final Pattern PERCENT = Pattern.compile("([+-]?\\d+(?:[.,]\\d+)?)\\s*%?");
    private static final Pattern DEGREES = Pattern.compile("([+-]?\\d+(?:[.,]\\d+)?)\\s*(?:°|deg|degrees?)",
            Pattern.CASE_INSENSITIVE);

    private final ImportWarnings warnings;

    /** @param warnings receives a warning per value that cannot be read */
    public InclineParser(ImportWarnings warnings) {
        this.warnings = warnings;
    }

    /**
     * @param value the tag value, may be null
     * @param wayId the way carrying it, for the warning
     * @return the grade along the way's direction, rise over run (0.12 for {@code 12%}); NaN when absent, only
     *         a direction, or unreadable
     */
    public double parse(String value, long wayId) {
        if (value == null) {
            return Double.NaN;
        }
        String v = value.trim();
        String lower = v.toLowerCase(Locale.ROOT);
        if (lower.equals("up") || lower.equals("down") || lower.equals("yes")) {
            return Double.NaN;
        }
        double grade;
        Matcher d = DEGREES.matcher(v);
        Matcher p = PERCENT.matcher(v);
        if (d.matches()) {
            double deg = number(d.group(1));
            grade = Math.abs(deg) < 90 ? Math.tan(Math.toRadians(deg)) : Double.POSITIVE_INFINITY;
        } else if (p.matches()) {
            grade = number(p.group(1)) / 100;
        } else {
            return unreadable(value, wayId, "expected a percentage such as 12% or -8%, an angle such as 5°, up or"
                    + " down");
        }
        if (!(Math.abs(grade) <= MAX_PLAUSIBLE_GRADE)) {
            return unreadable(value, wayId, "steeper than 100 % (45 degrees), which no road is");
        }
        return grade;
    }

    private static double number(String s) {
        return Double.parseDouble(s.replace(',', '.'));
    }

    private double unreadable(String value, long wayId, String why) {
        warnings.warn("way " + wayId + ": cannot read incline='" + value + "' (" + why
                + "); the grade from the DEM is used instead");
        return Double.NaN;
    }
}
