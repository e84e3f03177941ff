package org.robustroute.graph;

import java.util.Locale;

/**
 * Ground surface of an edge, in the categories of the friction table (MODELS.md section 4).
 * Snow and ice are not stored: they are what the weather makes of a surface at query time.
 */
public enum Surface {
    ASPHALT, CONCRETE, GRAVEL, OFFROAD;

    private static final Surface[] VALUES = values();

    /** @return the surface with the given ordinal, as stored in graph arrays */
    public static Surface of(int ordinal) {
        return VALUES[ordinal];
    }

    /** @return the lower-case name used in config files, for example {@code offroad} */
    public String configName() {
        return name().toLowerCase(Locale.ROOT);
    }
}
