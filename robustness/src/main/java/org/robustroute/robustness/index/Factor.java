package org.robustroute.robustness.index;

/**
 * One factor of a route's robustness index, such as slope, bearing, exposure or reroute.
 *
 * @param name   factor name, also the key of its weight in {@code config/robustness.yaml}
 * @param value  the factor's success probability or score, in [0, 1]
 * @param lat    latitude of the weakest place on the route for this factor, degrees; NaN when none
 * @param lon    longitude of that place, degrees; NaN when none
 * @param edge   graph edge at that place, -1 when none
 * @param reason why the place is the weakest, for people (for example "grade 14.0 deg, max 21.8 deg wet off-road")
 */
public record Factor(String name, double value, double lat, double lon, int edge, String reason) {

    public Factor {
        if (name == null || name.isBlank()) {
            throw new IllegalArgumentException("a factor needs a name");
        }
        if (!(value >= 0 && value <= 1)) {
            throw new IllegalArgumentException("factor " + name + " must lie in [0, 1], got " + value);
        }
    }

    /** @return a factor with no weak place (value 1 unless told otherwise) */
    public static Factor withoutPlace(String name, double value, String reason) {
        return new Factor(name, value, Double.NaN, Double.NaN, -1, reason);
    }

    /** @return true when the factor names a place on the route */
    public boolean hasPlace() {
        return !Double.isNaN(lat);
    }
}
