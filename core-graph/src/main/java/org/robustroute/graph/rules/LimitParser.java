package org.robustroute.graph.rules;

import java.util.Locale;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * Reads OSM limit values into tonnes or metres (wiki.openstreetmap.org/wiki/Map_features/Units): masses in
 * {@code t} (the default), {@code kg}, {@code lbs} and {@code st} (short tons); lengths in {@code m} (the default),
 * {@code ft}, {@code in} and the feet-inches forms {@code 12'6"} and {@code 12 ft 6 in}. A decimal comma is read
 * as a point. {@code none}, {@code unsigned} and {@code no_sign} mean no limit; {@code maxheight=default} is the
 * legal default height and {@code below_default} a clearance below it whose value is not signed.
 */
public final class LimitParser {
    /** Metres per international foot and inch. */
    private static final double M_PER_FT = 0.3048;
    private static final double M_PER_IN = 0.0254;
    /** Tonnes per pound (avoirdupois) and per short ton (2000 lb). */
    private static final double T_PER_LB = 0.00045359237;
    private static final double T_PER_ST = 2000 * T_PER_LB;

    private static final Pattern NUMBER_UNIT = Pattern.compile("([0-9]+(?:\\.[0-9]+)?)\\s*([a-z\"']*)\\.?");
    private static final Pattern FEET_INCHES = Pattern.compile(
            "([0-9]+(?:\\.[0-9]+)?)\\s*(?:'|ft|feet)\\s*(?:([0-9]+(?:\\.[0-9]+)?)\\s*(?:\"|''|in|inch|inches))?");

    /** What a limit value said. */
    public enum Outcome { VALUE, NONE, DEFAULT, BELOW_DEFAULT, UNREADABLE }

    /**
     * @param outcome what the value said
     * @param value   the limit in the kind's unit (tonnes, metres, class) for {@link Outcome#VALUE}, else NaN
     */
    public record Parsed(Outcome outcome, double value) {
        static final Parsed NONE = new Parsed(Outcome.NONE, Double.NaN);
        static final Parsed UNREADABLE = new Parsed(Outcome.UNREADABLE, Double.NaN);
    }

    private LimitParser() {
    }

    /** @return the value of a tag of the kind */
    public static Parsed parse(LimitKind kind, String raw) {
        if (raw == null) {
            return Parsed.UNREADABLE;
        }
        String v = raw.trim().toLowerCase(Locale.ROOT).replace(',', '.');
        switch (v) {
            case "none":
            case "unsigned":
            case "no_sign":
            case "no_indications":
                return Parsed.NONE;
            case "default":
                return kind.unit() == LimitKind.Unit.METRES ? new Parsed(Outcome.DEFAULT, Double.NaN) : Parsed.UNREADABLE;
            case "below_default":
                return kind.unit() == LimitKind.Unit.METRES
                        ? new Parsed(Outcome.BELOW_DEFAULT, Double.NaN) : Parsed.UNREADABLE;
            default:
                break;
        }
        double d;
        switch (kind.unit()) {
            case TONNES:
                d = tonnes(v);
                break;
            case METRES:
                d = metres(v);
                break;
            default:
                d = militaryClass(v);
                break;
        }
        return d > 0 && Double.isFinite(d) ? new Parsed(Outcome.VALUE, d) : Parsed.UNREADABLE;
    }

    /** @return the mass in tonnes, NaN when unreadable */
    static double tonnes(String v) {
        Matcher m = NUMBER_UNIT.matcher(v);
        if (!m.matches()) {
            return Double.NaN;
        }
        double x = Double.parseDouble(m.group(1));
        switch (m.group(2)) {
            case "":
            case "t":
                return x;
            case "kg":
                return x / 1000;
            case "lbs":
            case "lb":
                return x * T_PER_LB;
            case "st":
                return x * T_PER_ST;
            default:
                return Double.NaN;
        }
    }

    /** @return the length in metres, NaN when unreadable */
    static double metres(String v) {
        Matcher fi = FEET_INCHES.matcher(v);
        if (fi.matches()) {
            double ft = Double.parseDouble(fi.group(1));
            double in = fi.group(2) == null ? 0 : Double.parseDouble(fi.group(2));
            return ft * M_PER_FT + in * M_PER_IN;
        }
        Matcher m = NUMBER_UNIT.matcher(v);
        if (!m.matches()) {
            return Double.NaN;
        }
        double x = Double.parseDouble(m.group(1));
        switch (m.group(2)) {
            case "":
            case "m":
                return x;
            case "in":
            case "\"":
                return x * M_PER_IN;
            default:
                return Double.NaN;
        }
    }

    /** @return the military load class, NaN when unreadable (a plain number, optionally prefixed MLC) */
    static double militaryClass(String v) {
        String s = v.startsWith("mlc") ? v.substring(3).trim() : v;
        try {
            return Double.parseDouble(s);
        } catch (NumberFormatException e) {
            return Double.NaN;
        }
    }
}
