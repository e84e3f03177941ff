package org.robustroute.robustness.model;

/**
 * Wheel and track to ground pressure (study 3.1.3.2, MODELS.md section 3). Loads in newtons unless a method says
 * kN, lengths in metres, pressures in kPa.
 * <p>
 * Why the default is the mean maximum pressure (MMP): the study's PCA form makes the contact pressure the tyre's
 * inflation pressure whatever the load (the contact area grows with the load), so a 30 t truck on the same tyres
 * as a 7.5 t one was carried to a higher moisture. MMP grows with the load (as sqrt(W) for a wheel whose
 * deflection grows with its load, as W for a track), so a heavier vehicle never gets a higher bearing probability.
 */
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
     * PCA contact area in the form of Oloo et al., corrected: the axle load P over n tyres at pressure P_t gives the
     * contact area {@code A = P / (n P_t)}; with {@code L = sqrt(A / 0.5227)} the print is {@code 0.8712 L} long and
     * {@code b = 0.6 L} wide (0.8712 * 0.6 = 0.5227, so the print's area is A), and the contact pressure is P_t.
     * The study prints {@code b = 0.6 h} with h the print length, a transcription error that shrinks the area by
     * 13 % and raises p by 15 % (401.7 instead of 350 kPa for the default truck). The study's form has n = 2.
     *
     * @param axleLoadN        load on the axle, N
     * @param tyresPerAxle     tyres sharing it
     * @param tyrePressureKpa  inflation pressure, kPa
     */
    public static ContactPressure pca(double axleLoadN, int tyresPerAxle, double tyrePressureKpa) {
        double area = axleLoadN / (tyresPerAxle * tyrePressureKpa * 1000);
        double l = Math.sqrt(area / 0.5227);
        double length = 0.8712 * l;
        double b = 0.6 * l;
        return new ContactPressure(axleLoadN / (tyresPerAxle * length * b) / 1000, b);
    }

    /**
     * Mean maximum pressure of a wheeled vehicle, Larminie's form ("Modifications to the mean maximum pressure
     * system", J. Terramechanics 29(2), 1992; after Rowland): {@code MMP = K W / (n b^0.85 d^1.15 sqrt(delta / d))}.
     * Units as in the source: W in kN, b, d and delta in metres, MMP in kPa.
     *
     * @param weightKn    vehicle weight W, kN
     * @param wheels      number of wheels n (all axles)
     * @param tyreWidthM  tyre section width b, metres (also the contact width)
     * @param diameterM   overall tyre diameter d, metres
     * @param deflectionM tyre deflection under load delta, metres
     * @param k           Larminie's constant for the vehicle's number of axles (config/robustness.yaml)
     */
    public static ContactPressure mmpWheeled(double weightKn, int wheels, double tyreWidthM, double diameterM,
                                             double deflectionM, double k) {
        double mmp = k * weightKn / (wheels * Math.pow(tyreWidthM, 0.85) * Math.pow(diameterM, 1.15)
                * Math.sqrt(deflectionM / diameterM));
        return new ContactPressure(mmp, tyreWidthM);
    }

    /**
     * Tyre deflection under load where the vehicle file gives none: a toroidal membrane of diameter d and section
     * width b pressed by delta touches the ground in an ellipse of semi-axes {@code sqrt(d delta)} and
     * {@code sqrt(b delta)}, area {@code pi delta sqrt(b d)}, which the inflation pressure alone carries:
     * {@code delta = W_wheel / (pi p_t sqrt(b d))}. The carcass stiffness is ignored, so the deflection is an upper
     * estimate and the MMP a lower one; it grows with the load, which keeps the MMP load-aware.
     *
     * @param wheelLoadN      load on one wheel, N
     * @param tyrePressureKpa inflation pressure, kPa
     * @return deflection delta, metres
     */
    public static double membraneDeflectionM(double wheelLoadN, double tyrePressureKpa, double tyreWidthM,
                                             double diameterM) {
        return wheelLoadN / (Math.PI * tyrePressureKpa * 1000 * Math.sqrt(tyreWidthM * diameterM));
    }

    /**
     * Mean maximum pressure of a tracked vehicle (Rowland 1972): {@code MMP = 1.26 W / (2 n_r b sqrt(p d))}.
     * Units as in the source: W in kN, b, p and d in metres, MMP in kPa.
     *
     * @param weightKn          vehicle weight W, kN
     * @param roadWheelsPerTrack road wheels on one track n_r
     * @param beltWidthM        track belt width b, metres (also the contact width)
     * @param pitchM            track pitch p, metres
     * @param roadWheelDiameterM road wheel diameter d, metres
     * @param k                 Rowland's constant (1.26 in the source; config/robustness.yaml)
     */
    public static ContactPressure mmpTracked(double weightKn, int roadWheelsPerTrack, double beltWidthM,
                                             double pitchM, double roadWheelDiameterM, double k) {
        double mmp = k * weightKn / (2 * roadWheelsPerTrack * beltWidthM * Math.sqrt(pitchM * roadWheelDiameterM));
        return new ContactPressure(mmp, beltWidthM);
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
