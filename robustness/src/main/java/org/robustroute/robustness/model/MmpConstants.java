package org.robustroute.robustness.model;

import java.util.Map;
import java.util.TreeMap;

/**
 * The constants of the mean maximum pressure (MMP) formulas, from {@code ground_pressure} in
 * {@code config/robustness.yaml}: Larminie's K per number of axles for wheels, Rowland's constant for tracks.
 *
 * @param wheeledKByAxles K of Larminie's wheeled MMP per axle count (dimensionless, W in kN and lengths in m)
 * @param trackedK        Rowland's constant of the tracked MMP (1.26 in the source)
 */
public record MmpConstants(Map<Integer, Double> wheeledKByAxles, double trackedK) {

    public MmpConstants {
        if (wheeledKByAxles.isEmpty()) {
            throw new IllegalArgumentException("MMP constants need K for at least one axle count");
        }
        wheeledKByAxles = Map.copyOf(new TreeMap<>(wheeledKByAxles));
    }

    /**
     * @return K for the axle count; an axle count the source does not list takes the nearest listed one (Larminie
     * lists 2 to 4 axles; K grows with the axles, so a 5-axle vehicle with the 4-axle K is slightly optimistic)
     */
    public double wheeledK(int axles) {
        Double k = wheeledKByAxles.get(axles);
        if (k != null) {
            return k;
        }
        int best = -1;
        for (int a : new TreeMap<>(wheeledKByAxles).keySet()) {
            if (best < 0 || Math.abs(a - axles) < Math.abs(best - axles)) {
                best = a;
            }
        }
        return wheeledKByAxles.get(best);
    }
}
