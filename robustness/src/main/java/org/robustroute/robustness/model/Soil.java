package org.robustroute.robustness.model;

/** Shear strength of a soil as a function of its moisture content (study 3.1.2.3-3.1.2.4). */
public interface Soil {
    /** @return the soil's name in {@code config/soils.yaml} */
    String name();

    /** @return internal friction angle at moisture w (percent), degrees */
    double phiDeg(double moisturePct);

    /** @return cohesion at moisture w (percent), kPa, never negative */
    double cohesionKpa(double moisturePct);

    /** @return unit weight gamma, kN/m3 */
    double unitWeightKnM3();

    /** @return dry density rho_T, kg/m3 (for the moisture change after rain) */
    double dryDensityKgM3();
}
