package org.robustroute.graph.rules;

import java.util.Locale;

/** Formats rule values for people: at most two decimals, no trailing zeros ({@code 7.5}, {@code 15}, {@code 3.81}). */
final class LimitText {
    private LimitText() {
    }

    static String number(double x) {
        String s = String.format(Locale.ROOT, "%.2f", x);
        s = s.replaceAll("0+$", "");
        return s.endsWith(".") ? s.substring(0, s.length() - 1) : s;
    }

    static String value(LimitKind k, double x) {
        return k.unit() == LimitKind.Unit.CLASS ? "MLC " + number(x) : number(x) + " " + k.unit().symbol();
    }
}
