package org.robustroute.robustness.model;

/**
 * What a soil of {@code config/soils.yaml} has besides its strength: the spread of its capacity, how much water it
 * holds, how deep frost enters it and its cone index.
 *
 * @param capacityCov      coefficient of variation V of the bearing capacity (MODELS.md section 1)
 * @param specificGravity  specific gravity of the solids G_s (2.65 for most mineral soils)
 * @param frostKCm         Stefan coefficient k of the frost depth, cm per sqrt(C day)
 * @param coneIndex        rating cone index against moisture, or null when the soil has none
 */
public record SoilProperties(double capacityCov, double specificGravity, double frostKCm, ConeIndexCurve coneIndex) {

    /** Properties without a cone index curve. */
    public SoilProperties(double capacityCov, double specificGravity, double frostKCm) {
        this(capacityCov, specificGravity, frostKCm, null);
    }

    /**
     * @param dryDensityKgM3 dry density rho_d, kg/m3
     * @return the moisture at saturation {@code w_sat = 100 (rho_w / rho_d - 1 / G_s)}, percent (about 39 % for
     * 1300 kg/m3 and G_s 2.65): rain cannot make the soil wetter than its pores hold
     */
    public double saturationPct(double dryDensityKgM3) {
        return 100 * (SoilMoisture.WATER_DENSITY_KG_M3 / dryDensityKgM3 - 1 / specificGravity);
    }
}
