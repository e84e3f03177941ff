package org.robustroute.robustness.model;

import java.util.EnumMap;
import java.util.Map;

/** Friction coefficients mu per surface, dry and wet (study Table 4.1, from Wong's handbook). */
public final class FrictionTable {
    private final EnumMap<FrictionSurface, double[]> mu = new EnumMap<>(FrictionSurface.class);

    /**
     * @param dryWet for every {@link FrictionSurface}, {mu dry, mu wet} (dimensionless)
     * @throws IllegalArgumentException when a surface is missing
     */
    public FrictionTable(Map<FrictionSurface, double[]> dryWet) {
        for (FrictionSurface s : FrictionSurface.values()) {
            double[] v = dryWet.get(s);
            if (v == null || v.length != 2) {
                throw new IllegalArgumentException("friction table lacks surface " + s.configName());
            }
            mu.put(s, v.clone());
        }
    }

    /** @return mu on the dry surface */
    public double dry(FrictionSurface s) {
        return mu.get(s)[0];
    }

    /** @return mu on the wet surface */
    public double wet(FrictionSurface s) {
        return mu.get(s)[1];
    }

    /**
     * @param wetShare how wet the surface is, 0 dry .. 1 wet (see {@link Wetness})
     * @return {@code mu = mu_dry - s * (mu_dry - mu_wet)}
     */
    public double mu(FrictionSurface s, double wetShare) {
        double d = dry(s);
        return d - wetShare * (d - wet(s));
    }
}
