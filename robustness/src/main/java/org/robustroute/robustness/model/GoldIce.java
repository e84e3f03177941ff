package org.robustroute.robustness.model;

/**
 * Load a floating ice sheet carries by Gold's formula (study 3.1.2.6): {@code P = A * h^2}, P in kg, h the ice
 * thickness in cm, A in kg/cm2 (3.5 .. 7; 3.5 is the careful end).
 */
public final class GoldIce {
    private GoldIce() {
    }

    /** @return the load the ice carries, kg */
    public static double capacityKg(double thicknessCm, double aKgPerCm2) {
        return aKgPerCm2 * thicknessCm * thicknessCm;
    }

    /** @return the ice thickness needed for the mass, cm */
    public static double requiredThicknessCm(double massKg, double aKgPerCm2) {
        return Math.sqrt(massKg / aKgPerCm2);
    }
}
