package org.robustroute.graph;

import java.util.EnumMap;
import java.util.Map;

/**
 * Typical speed per road class (km/h), used where a way has no {@code maxspeed}, plus the legal defaults that OSM
 * country codes such as {@code DE:urban} stand for. Loaded from {@code config/roads.yaml}.
 */
public final class RoadSpeeds {
    private final EnumMap<RoadClass, Double> byClass;
    private final Map<String, Double> countryCodes;

    /**
     * @param byClass      typical speed per drivable class, km/h; a class missing here is not drivable
     * @param countryCodes speeds of implicit maxspeed values, keys like {@code DE:urban}, km/h
     */
    public RoadSpeeds(Map<RoadClass, Double> byClass, Map<String, Double> countryCodes) {
        this.byClass = new EnumMap<>(RoadClass.class);
        this.byClass.putAll(byClass);
        this.countryCodes = Map.copyOf(countryCodes);
    }

    /** @return true when vehicles may use roads of this class */
    public boolean isDrivable(RoadClass c) {
        return byClass.containsKey(c);
    }

    /** @return typical speed of the class, km/h; NaN when not drivable */
    public double speedKmh(RoadClass c) {
        Double v = byClass.get(c);
        return v == null ? Double.NaN : v;
    }

    /** @return the speed an implicit maxspeed code stands for, km/h, or null when unknown */
    public Double countryCodeKmh(String code) {
        return countryCodes.get(code);
    }

    /** @return the drivable classes and their speeds, km/h */
    public Map<RoadClass, Double> byClass() {
        return java.util.Collections.unmodifiableMap(byClass);
    }

    /** @return the implicit maxspeed codes and their speeds, km/h */
    public Map<String, Double> countryCodes() {
        return countryCodes;
    }

    /** @return the highest typical class speed, km/h */
    public double maxSpeedKmh() {
        return byClass.values().stream().mapToDouble(Double::doubleValue).max().orElse(0);
    }
}
