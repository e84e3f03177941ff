package org.robustroute.robustness;

import java.util.Collections;
import java.util.Map;
import java.util.TreeMap;
import org.robustroute.graph.LasClass;
import org.robustroute.graph.rules.VehicleProfile;
import org.robustroute.robustness.model.ContactPressure;
import org.robustroute.robustness.model.MmpConstants;
import org.robustroute.robustness.model.SlopeLimits;
import org.robustroute.robustness.model.WheelPressure;

/**
 * A vehicle as configured in {@code config/vehicles/NAME.yaml} (MODELS.md section 3). Masses in kg, lengths in
 * metres, pressures in kPa, speeds in km/h.
 *
 * @param axleLoadsKg          load per axle, kg (wheeled)
 * @param trackContactLengthM  length of one track on the ground (tracked), metres
 * @param trackBeltWidthM      width of one track belt (tracked), metres
 * @param trackWidthM          lateral distance between the wheels or tracks used for the tipping angle, metres
 * @param comHeightM           height of the centre of mass, metres
 * @param landClassFactors     LAS class to off-road speed factor; a class not listed is impassable
 * @param tyreDeflectionM      tyre deflection under load for the MMP (wheeled), metres; NaN to derive it from the
 *                             wheel load and tyre pressure ({@link WheelPressure#membraneDeflectionM})
 * @param roadWheelsPerTrack   road wheels on one track (tracked MMP); 0 when not given
 * @param trackPitchM          track pitch (tracked MMP), metres; NaN when not given
 * @param roadWheelDiameterM   road wheel diameter (tracked MMP), metres; NaN when not given
 * @param vehicleConeIndexKpa  vehicle cone index VCI1 for the cone index criterion (NRMM), kPa; NaN when not given
 * @param roadRules            what the road rules see of the vehicle: its size and mass in tonnes and metres, the
 *                             OSM access categories it counts as, its permits and the barriers it passes
 *                             ({@code config/access.yaml})
 */
public record Vehicle(String name, Kind kind, double massKg, double[] axleLoadsKg, int wheelsPerAxle,
                      double tyreRadiusM, double tyreWidthM, double tyrePressureKpa, double trackContactLengthM,
                      double trackBeltWidthM, PressureModel pressureModel, double widthM, double trackWidthM,
                      double heightM, double comHeightM, double lengthM, double topSpeedKmh, double offRoadSpeedKmh,
                      Map<Integer, Double> landClassFactors, double tyreDeflectionM, int roadWheelsPerTrack,
                      double trackPitchM, double roadWheelDiameterM, double vehicleConeIndexKpa,
                      VehicleProfile roadRules) {

    /** Standard gravity, m/s2. */
    public static final double G = 9.80665;

    /** Running gear. */
    public enum Kind { WHEELED, TRACKED }

    /**
     * How ground pressure is estimated (MODELS.md section 3): {@code MMP} (Larminie for wheels, Rowland for tracks,
     * the default), {@code MELLGREN} (nominal wheel pressure, study 3.1.3.2), {@code PCA} (Oloo et al., corrected),
     * {@code NOMINAL} (tracked: weight over the two track prints).
     */
    public enum PressureModel {
        MMP, MELLGREN, PCA, NOMINAL;

        /** @return the config name */
        public String configName() {
            return name().toLowerCase(java.util.Locale.ROOT);
        }
    }

    public Vehicle {
        axleLoadsKg = axleLoadsKg == null ? null : axleLoadsKg.clone();
        landClassFactors = Collections.unmodifiableMap(new TreeMap<>(landClassFactors));
    }

    @Override
    public double[] axleLoadsKg() {
        return axleLoadsKg == null ? null : axleLoadsKg.clone();
    }

    /**
     * @param mmp the MMP constants of {@code config/robustness.yaml} (used by the MMP model only)
     * @return the ground contact: the MMP of the vehicle, or under the other models the largest pressure over the
     * axles (or the tracks), with its width
     */
    public ContactPressure contactPressure(MmpConstants mmp) {
        if (kind == Kind.TRACKED) {
            if (pressureModel == PressureModel.MMP) {
                return WheelPressure.mmpTracked(massKg * G / 1000, roadWheelsPerTrack, trackBeltWidthM, trackPitchM,
                        roadWheelDiameterM, mmp.trackedK());
            }
            return WheelPressure.tracked(massKg * G, trackContactLengthM, trackBeltWidthM);
        }
        if (pressureModel == PressureModel.MMP) {
            int wheels = axleLoadsKg.length * wheelsPerAxle;
            double d = 2 * tyreRadiusM;
            // MMP is a mean over the wheels (W / n), so the deflection is that of the mean wheel load
            double delta = Double.isNaN(tyreDeflectionM)
                    ? WheelPressure.membraneDeflectionM(massKg * G / wheels, tyrePressureKpa, tyreWidthM, d)
                    : tyreDeflectionM;
            return WheelPressure.mmpWheeled(massKg * G / 1000, wheels, tyreWidthM, d, delta,
                    mmp.wheeledK(axleLoadsKg.length));
        }
        ContactPressure worst = null;
        for (double axleKg : axleLoadsKg) {
            double axleN = axleKg * G;
            ContactPressure p = pressureModel == PressureModel.PCA
                    ? WheelPressure.pca(axleN, wheelsPerAxle, tyrePressureKpa)
                    : WheelPressure.mellgren(axleN / wheelsPerAxle, tyreRadiusM, tyreWidthM);
            if (worst == null || p.pressureKpa() > worst.pressureKpa()) {
                worst = p;
            }
        }
        return worst;
    }

    /** @return the side tilt at which the vehicle tips, {@code atan(b / (2 h_com))}, radians */
    public double tippingAngleRad() {
        return SlopeLimits.tippingAngle(trackWidthM, comHeightM);
    }

    /** @return true when the vehicle may drive off-road over the LAS class (water only on ice, see the weighting) */
    public boolean passable(int landClass) {
        return landClass != LasClass.BUILDING && landClassFactors.containsKey(landClass);
    }

    /** @return off-road speed factor of the class, 0 when impassable */
    public double speedFactor(int landClass) {
        return passable(landClass) ? landClassFactors.get(landClass) : 0;
    }
}
