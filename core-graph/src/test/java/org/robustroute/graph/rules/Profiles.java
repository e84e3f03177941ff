package org.robustroute.graph.rules;

import java.util.EnumSet;
import java.util.List;
import java.util.Set;

/** Vehicle profiles for the rule tests, built through the packaged config/access.yaml. */
final class Profiles {
    static final AccessConfig CONFIG = AccessConfig.load();

    private Profiles() {
    }

    /** A truck counting as hgv and goods. */
    static VehicleProfile truck(double massT, double heightM) {
        return CONFIG.profile("truck", massT, massT / 3, heightM, 2.5, 8, Double.NaN, List.of("hgv", "goods"),
                EnumSet.noneOf(AccessValue.class), Set.of());
    }

    /** A car (motorcar), 1.5 t, 1.5 m. */
    static VehicleProfile car() {
        return CONFIG.profile("car", 1.5, 0.8, 1.5, 1.8, 4.5, Double.NaN, List.of("motorcar"),
                EnumSet.noneOf(AccessValue.class), Set.of());
    }

    /** A truck holding permits. */
    static VehicleProfile truckWith(AccessValue... permits) {
        return CONFIG.profile("truck", 15, 5, 2.9, 2.5, 8, Double.NaN, List.of("hgv", "goods"),
                permits.length == 0 ? EnumSet.noneOf(AccessValue.class) : EnumSet.copyOf(List.of(permits)), Set.of());
    }
}
