package org.robustroute.robustness.model;

/**
 * Worst-case moisture of the top soil layer shortly after rain (study 3.1.4.3, eq. 3.18):
 * {@code delta_w = 100 * d_w * rho_w / (d_T * rho_T)}, {@code w = w0 + delta_w}.
 */
public final class SoilMoisture {
    /** Density of water, kg/m3. */
    public static final double WATER_DENSITY_KG_M3 = 1000;

    private SoilMoisture() {
    }

    /**
     * @param rainMm          rain in the last 24 h, mm
     * @param topLayerM       depth of the top layer d_T, metres (0.1 by default)
     * @param dryDensityKgM3  dry density of the soil rho_T, kg/m3
     * @return the rise in moisture content, percentage points
     */
    public static double rise(double rainMm, double topLayerM, double dryDensityKgM3) {
        return 100 * (rainMm / 1000) * WATER_DENSITY_KG_M3 / (topLayerM * dryDensityKgM3);
    }

    /**
     * @param saturationPct the soil's moisture at saturation, percent ({@link SoilProperties#saturationPct})
     * @return {@code w0 + rise}, percent, capped at saturation: the pores hold no more water, the rest runs off
     */
    public static double moisture(double seasonMoisturePct, double rainMm, double topLayerM, double dryDensityKgM3,
                                  double saturationPct) {
        return Math.min(saturationPct, seasonMoisturePct + rise(rainMm, topLayerM, dryDensityKgM3));
    }
}
