package org.robustroute.graph.rules;

/**
 * The physical limits an OSM way can carry, each with the key it is tagged under and the unit it is stored in
 * (tonnes for masses, metres for lengths, the class number for military load classes).
 */
public enum LimitKind {
    MAXWEIGHT("maxweight", Unit.TONNES),
    MAXWEIGHT_HGV("maxweight:hgv", Unit.TONNES),
    MAXWEIGHTRATING("maxweightrating", Unit.TONNES),
    MAXAXLELOAD("maxaxleload", Unit.TONNES),
    MAXHEIGHT("maxheight", Unit.METRES),
    MAXWIDTH("maxwidth", Unit.METRES),
    MAXLENGTH("maxlength", Unit.METRES),
    BRIDGE_MAXWEIGHT("bridge:maxweight", Unit.TONNES),
    /** NATO military load class (STANAG 2021) of a bridge, tagged {@code maxweight:military} or {@code mlc}. */
    MILITARY_CLASS("maxweight:military", Unit.CLASS);

    /** How a limit's value is measured. */
    public enum Unit {
        TONNES("t"), METRES("m"), CLASS("MLC");

        private final String symbol;

        Unit(String symbol) {
            this.symbol = symbol;
        }

        /** @return the unit as printed after a value, for example {@code t} */
        public String symbol() {
            return symbol;
        }
    }

    private static final LimitKind[] VALUES = values();
    private final String key;
    private final Unit unit;

    LimitKind(String key, Unit unit) {
        this.key = key;
        this.unit = unit;
    }

    /** @return the OSM key, for example {@code maxweight:hgv} */
    public String key() {
        return key;
    }

    /** @return the unit the value is stored in */
    public Unit unit() {
        return unit;
    }

    /** @return the kind with the given ordinal, as stored in the rule table */
    public static LimitKind of(int ordinal) {
        return VALUES[ordinal];
    }

    /** @return the kind tagged under the OSM key, or null */
    public static LimitKind fromKey(String key) {
        for (LimitKind k : VALUES) {
            if (k.key.equals(key)) {
                return k;
            }
        }
        return "mlc".equals(key) ? MILITARY_CLASS : null;
    }
}
