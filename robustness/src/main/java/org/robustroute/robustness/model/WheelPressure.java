package org.robustroute.robustness.model;

/** Wheel and track to ground pressure (study 3.1.3.2). Loads in newtons, pressures in kPa. */
public final class WheelPressure {
    private WheelPressure() {
    }

    /**
     * Mellgren's nominal ground pressure (eq. 3.13): {@code p = G_k / (r * b)}.
     *
     * @param wheelLoadN  load on one wheel, N
     * @param tyreRadiusM tyre radius r, metres
     * @param tyreWidthM  tyre width b, metres (also the contact width)
     */
    public static ContactPressure mellgren(double wheelLoadN, double tyreRadiusM, double tyreWidthM) {
        return new ContactPressure(wheelLoadN / (tyreRadiusM * tyreWidthM) / 1000, tyreWidthM);
    }

    /**
     * PCA contact area in the form of Oloo et al.: the axle load P over n tyres at pressure P_t gives the contact
     * area {@code A = P / (n P_t)}, a rectangle of length {@code h = 0.8712 sqrt(A / 0.5227)} and width
     * {@code b = 0.6 h}; the contact pressure is {@code P / (n h b)}. The study's form has n = 2.
     *
     * @param axleLoadN        load on the axle, N
     * @param tyresPerAxle     tyres sharing it
     * @param tyrePressureKpa  inflation pressure, kPa
     */
    public static ContactPressure pca(double axleLoadN, int tyresPerAxle, double tyrePressureKpa) {
        double area = axleLoadN / (tyresPerAxle * tyrePressureKpa * 1000);
        double h = 0.8712 * Math.sqrt(area / 0.5227);
        double b = 0.6 * h;
        return new ContactPressure(axleLoadN / (tyresPerAxle * h * b) / 1000, b);
    }

    /**
     * Nominal ground pressure of a tracked vehicle: its weight over the two track contact patches.
     *
     * @param weightN          vehicle weight, N
     * @param contactLengthM   length of one track on the ground, metres
     * @param trackWidthM      width of one track belt, metres (the contact width)
     */
    public static ContactPressure tracked(double weightN, double contactLengthM, double trackWidthM) {
        return new ContactPressure(weightN / (2 * contactLengthM * trackWidthM) / 1000, trackWidthM);
    }
}
