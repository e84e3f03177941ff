package org.robustroute.graph.rules;

import java.util.Locale;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * A condition of an OSM {@code :conditional} tag that depends only on the vehicle, so it can be decided without a
 * date: {@code weight>7.5}, {@code axleload>10}, {@code height>3.5}, {@code width>2.5}, {@code length>12} and the
 * same with {@code <} (wiki.openstreetmap.org/wiki/Conditional_restrictions). Encoded in one byte: the property
 * in the low bits, {@link #BELOW} for {@code <}.
 */
public final class Condition {
    public static final byte NONE = 0;
    public static final byte WEIGHT = 1;
    public static final byte AXLELOAD = 2;
    public static final byte HEIGHT = 3;
    public static final byte WIDTH = 4;
    public static final byte LENGTH = 5;
    /** Added to a property code for "less than". */
    public static final byte BELOW = 8;

    private static final Pattern FORM = Pattern.compile("\\(?\\s*(weight|axleload|height|width|length)\\s*([<>]=?)"
            + "\\s*([^)]+?)\\s*\\)?");

    /**
     * A parsed condition.
     *
     * @param code      property code plus {@link #BELOW}
     * @param threshold tonnes for weight and axle load, metres for the rest
     */
    public record Parsed(byte code, float threshold) {
    }

    private Condition() {
    }

    /** @return the condition, or null when it depends on a date, the weather or anything but the vehicle */
    public static Parsed parse(String text) {
        Matcher m = FORM.matcher(text.trim().toLowerCase(Locale.ROOT));
        if (!m.matches()) {
            return null;
        }
        byte prop;
        LimitKind unitOf;
        switch (m.group(1)) {
            case "weight":
                prop = WEIGHT;
                unitOf = LimitKind.MAXWEIGHT;
                break;
            case "axleload":
                prop = AXLELOAD;
                unitOf = LimitKind.MAXAXLELOAD;
                break;
            case "height":
                prop = HEIGHT;
                unitOf = LimitKind.MAXHEIGHT;
                break;
            case "width":
                prop = WIDTH;
                unitOf = LimitKind.MAXWIDTH;
                break;
            default:
                prop = LENGTH;
                unitOf = LimitKind.MAXLENGTH;
                break;
        }
        LimitParser.Parsed v = LimitParser.parse(unitOf, m.group(3));
        if (v.outcome() != LimitParser.Outcome.VALUE) {
            return null;
        }
        byte code = (byte) (prop + (m.group(2).startsWith("<") ? BELOW : 0));
        return new Parsed(code, (float) v.value());
    }

    /** @return true when the vehicle meets the condition (always for {@link #NONE}) */
    public static boolean holds(byte code, float threshold, VehicleProfile v) {
        if (code == NONE) {
            return true;
        }
        double x;
        switch (code & 7) {
            case WEIGHT:
                x = v.massT();
                break;
            case AXLELOAD:
                x = v.axleLoadT();
                break;
            case HEIGHT:
                x = v.heightM();
                break;
            case WIDTH:
                x = v.widthM();
                break;
            default:
                x = v.lengthM();
                break;
        }
        return (code & BELOW) != 0 ? x < threshold : x > threshold;
    }

    /** @return the condition as OSM writes it, for example {@code weight>7.5} */
    public static String describe(byte code, float threshold) {
        String[] names = {"", "weight", "axleload", "height", "width", "length"};
        return names[code & 7] + ((code & BELOW) != 0 ? "<" : ">") + LimitText.number(threshold);
    }
}
