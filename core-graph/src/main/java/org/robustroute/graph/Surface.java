package org.robustroute.graph;

import java.util.Locale;

/**
 * Ground surface of an edge, in the categories of the friction table (MODELS.md section 4), plus {@link #MIXED}.
 * Snow and ice are not stored: they are what the weather makes of a surface at query time. New categories are
 * appended, since graph files store the ordinal.
 */
public enum Surface {
    ASPHALT, CONCRETE, GRAVEL, OFFROAD,
    /**
     * An even mixture of hard and soft material ({@code tracktype=grade3}, MODELS.md section 4): gravel friction,
     * and a soil whose strength the moisture changes less than a field's.
     */
    MIXED;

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
