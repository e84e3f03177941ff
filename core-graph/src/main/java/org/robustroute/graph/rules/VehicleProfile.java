package org.robustroute.graph.rules;

import java.util.EnumSet;
import java.util.List;
import java.util.Set;

/**
 * What the road rules need to know of a vehicle: its size and mass, the OSM access tags that speak for it (most
 * specific first, as {@link AccessConfig#profile} derives them from the categories it counts as), the permits it
 * holds, the barriers it may pass and the limit kinds that bind it.
 *
 * @param config           the rules of {@code config/access.yaml} the profile was made with
 * @param name             vehicle name, for messages
 * @param massT            total mass, tonnes
 * @param axleLoadT        heaviest axle load, tonnes
 * @param heightM          height, metres
 * @param widthM           width, metres
 * @param lengthM          length, metres
 * @param militaryClass    military load class (STANAG 2021), NaN when the vehicle has none
 * @param accessChain      access tags in the order they decide, for example [hgv, goods, motor_vehicle, vehicle,
 *                         access]
 * @param permits          permits held: {@link AccessValue#PRIVATE}, {@link AccessValue#AGRICULTURAL},
 *                         {@link AccessValue#FORESTRY}, {@link AccessValue#EMERGENCY}
 * @param passableBarriers barrier types the vehicle passes unless the barrier's access tags say otherwise
 * @param limits           limit kinds that apply to the vehicle
 */
public record VehicleProfile(AccessConfig config, String name, double massT, double axleLoadT, double heightM, double widthM,
                             double lengthM, double militaryClass, List<String> accessChain,
                             Set<AccessValue> permits, Set<String> passableBarriers, Set<LimitKind> limits) {

    public VehicleProfile {
        accessChain = List.copyOf(accessChain);
        permits = permits.isEmpty() ? EnumSet.noneOf(AccessValue.class) : EnumSet.copyOf(permits);
        passableBarriers = Set.copyOf(passableBarriers);
        limits = limits.isEmpty() ? EnumSet.noneOf(LimitKind.class) : EnumSet.copyOf(limits);
    }

    /** @return true when the vehicle counts as the access category (directly or as a more general one) */
    public boolean counts(String category) {
        return accessChain.contains(category);
    }

    /** @return the vehicle's measure a limit of the kind is compared with (tonnes, metres, class) */
    public double measure(LimitKind k) {
        switch (k) {
            case MAXAXLELOAD:
                return axleLoadT;
            case MAXHEIGHT:
                return heightM;
            case MAXWIDTH:
                return widthM;
            case MAXLENGTH:
                return lengthM;
            case MILITARY_CLASS:
                return militaryClass;
            default:
                return massT;
        }
    }
}
