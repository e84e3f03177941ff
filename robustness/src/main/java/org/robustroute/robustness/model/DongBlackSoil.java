package org.robustroute.robustness.model;

/**
 * The black soil of north-east China measured by Dong et al. (study eq. 3.7):
 * {@code phi(w) = 34.35 exp(-w / 8.69) + 27.52} degrees;
 * {@code c(w) = 18.47 w - 20.85} for w below 12 %, {@code -257.92 ln(w) + 908.95} from 12 % on, kPa, clamped at 0.
 */
public final class DongBlackSoil implements Soil {
    private final String name;
    private final double unitWeight;
    private final double dryDensity;

    /**
     * @param unitWeightKnM3  gamma, kN/m3 (18 by default)
     * @param dryDensityKgM3  dry density, kg/m3 (1300 by default)
     */
    public DongBlackSoil(String name, double unitWeightKnM3, double dryDensityKgM3) {
        this.name = name;
        this.unitWeight = unitWeightKnM3;
        this.dryDensity = dryDensityKgM3;
    }

    @Override
    public String name() {
        return name;
    }

    @Override
    public double phiDeg(double w) {
        return 34.35 * Math.exp(-w / 8.69) + 27.52;
    }

    @Override
    public double cohesionKpa(double w) {
        double c = w < 12 ? 18.47 * w - 20.85 : -257.92 * Math.log(w) + 908.95;
        return Math.max(0, c);
    }

    @Override
    public double unitWeightKnM3() {
        return unitWeight;
    }

    @Override
    public double dryDensityKgM3() {
        return dryDensity;
    }
}
