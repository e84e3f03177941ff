package org.robustroute.robustness;

import org.robustroute.robustness.config.ModelSettings;
import org.robustroute.robustness.model.BearingCapacity;
import org.robustroute.robustness.model.BearingCriterion;
import org.robustroute.robustness.model.ContactPressure;
import org.robustroute.robustness.model.Frost;
import org.robustroute.robustness.model.ProbabilityForm;
import org.robustroute.robustness.model.Soil;
import org.robustroute.robustness.model.SoilMoisture;
import org.robustroute.robustness.model.SoilProperties;
import org.robustroute.robustness.model.SuccessProbability;

/**
 * Bearing capacity of a soil against the vehicle's ground pressure (MODELS.md sections 1, 5-7): moisture from rain
 * (eq. 3.18, capped at saturation; snow adds none), frost, and the success probability in the configured form.
 * <p>
 * Reliability form (default): the design capacity is the lowest q_f over {@code w - dw .. w + dw}, so the moisture
 * uncertainty is a design value and not a sigma (the study's sigma, the largest change of q_f under the deltas,
 * exceeds q_f itself on the steep dry branch of c(w) and made P 0.27 at 50 times the pressure);
 * {@code P = Phi(ln(C_design / D) / sqrt(ln(1 + V^2)))} with V the soil's coefficient of variation. The lowest q_f
 * over the range is found on a fine sample of it (every 1/20 of the range and both ends), which catches the
 * cohesion peak of a soil strongest inside the range.
 * <p>
 * Study form: {@code P = erf(max(0, q_f - D) / (sigma sqrt 2))} with sigma the largest change of q_f under
 * moisture +-dw and temperature +-dT, never below a share of q_f (3.1.2.8).
 */
public final class BearingModel {
    /** Samples of the design moisture range on each side of the moisture. */
    private static final int DESIGN_SAMPLES = 10;

    private final ModelSettings settings;
    private final ContactPressure contact;
    private final BearingCriterion criterion;
    private final double vciKpa;

    /** The vehicle's ground pressure (and cone index) under the criterion of the settings. */
    public BearingModel(ModelSettings settings, Vehicle vehicle) {
        this(settings, vehicle, settings.bearingCriterion());
    }

    /**
     * @param criterion Terzaghi or the cone index
     * @throws org.robustroute.graph.DataException when the cone index criterion meets a vehicle without
     *                                             {@code vehicle_cone_index_kpa}
     */
    public BearingModel(ModelSettings settings, Vehicle vehicle, BearingCriterion criterion) {
        this.settings = settings;
        this.contact = vehicle.contactPressure(settings.mmp());
        this.criterion = criterion;
        this.vciKpa = vehicle.vehicleConeIndexKpa();
        if (criterion == BearingCriterion.CONE_INDEX && !(vciKpa > 0)) {
            throw new org.robustroute.graph.DataException("vehicle '" + vehicle.name() + "' has no"
                    + " vehicle_cone_index_kpa, which bearing_criterion: cone_index needs; give its VCI1 in the"
                    + " vehicle file or choose terzaghi in robustness.yaml");
        }
    }

    /** Terzaghi's criterion against a given contact (tests and tables). */
    public BearingModel(ModelSettings settings, ContactPressure contact) {
        this.settings = settings;
        this.contact = contact;
        this.criterion = BearingCriterion.TERZAGHI;
        this.vciKpa = Double.NaN;
    }

    /** @return the criterion in use */
    public BearingCriterion criterion() {
        return criterion;
    }

    /** @return the demand: the ground pressure (Terzaghi) or the vehicle cone index, kPa */
    public double demandKpa() {
        return criterion == BearingCriterion.CONE_INDEX ? vciKpa : contact.pressureKpa();
    }

    /** @return the vehicle contact used */
    public ContactPressure contact() {
        return contact;
    }

    private Frost frost() {
        return settings.soils().frost();
    }

    /** @return the soil's saturation moisture, percent */
    public double saturationPct(Soil soil) {
        return settings.soils().properties(soil).saturationPct(soil.dryDensityKgM3());
    }

    /** @return the soil's moisture under the weather, percent: snow below 0 C adds none; capped at saturation */
    public double moisture(Soil soil, Weather w) {
        double rain = w.precipitationIsSnow() ? 0 : w.rain24hMm();
        return SoilMoisture.moisture(w.seasonMoisturePct(), rain, settings.soils().topLayerM(),
                soil.dryDensityKgM3(), saturationPct(soil));
    }

    /** @return the frost depth under the weather (Stefan), metres; 0 without a freezing index */
    public double frostDepthM(Soil soil, Weather w) {
        double f = Frost.freezingIndex(w.temperatureC(), w.daysBelowZero(), w.freezingIndexCDays());
        return Frost.depthM(settings.soils().properties(soil).frostKCm(), f);
    }

    /** The frost state of a soil under a weather. */
    private enum FrostState { NONE, FROZEN, SHALLOW, THAW }

    private FrostState frostState(Soil soil, Weather w) {
        Frost f = frost();
        if (f.form() == Frost.Form.STUDY) {
            return w.temperatureC() < 0 && w.daysBelowZero() >= f.minDays() ? FrostState.FROZEN : FrostState.NONE;
        }
        double z = frostDepthM(soil, w);
        if (!(z > 0)) {
            return FrostState.NONE;
        }
        if (w.temperatureC() > 0) {
            return FrostState.THAW;
        }
        return z >= f.bearingDepthM() ? FrostState.FROZEN : FrostState.SHALLOW;
    }

    /** @return unfrozen q_f of the soil at that moisture (clamped to 0 .. 100 %), kPa */
    public double qf(Soil soil, double moisturePct) {
        double w = Math.max(0, Math.min(100, moisturePct));
        return BearingCapacity.qf(soil.cohesionKpa(w), soil.phiDeg(w), contact.widthM(), soil.unitWeightKnM3());
    }

    /** @return the capacity at that moisture with the frost state, kPa: q_f, or the rating cone index */
    private double capacity(Soil soil, double moisturePct, FrostState state) {
        Frost f = frost();
        if (criterion == BearingCriterion.CONE_INDEX) {
            double rci = settings.soils().properties(soil).coneIndex().rciKpa(Math.max(0, moisturePct));
            // frost acts on the cone index as on q_f: deep frost carries, a thaw weakens (the study form's
            // cohesion factor has no cone index counterpart and leaves it unchanged)
            return switch (f.form() == Frost.Form.STUDY ? FrostState.NONE : state) {
                case FROZEN -> Math.max(rci, f.frozenStrengthKpa());
                case THAW -> rci * f.thawCapacityFactor();
                default -> rci;
            };
        }
        if (f.form() == Frost.Form.STUDY) {
            if (state != FrostState.FROZEN) {
                return qf(soil, moisturePct);
            }
            double w = Math.max(0, Math.min(100, moisturePct));
            return BearingCapacity.qf(soil.cohesionKpa(w) * f.cohesionFactor(), soil.phiDeg(w), contact.widthM(),
                    soil.unitWeightKnM3());
        }
        double q = qf(soil, moisturePct);
        return switch (state) {
            case FROZEN -> Math.max(q, f.frozenStrengthKpa());
            case THAW -> q * f.thawCapacityFactor();
            default -> q;
        };
    }

    /** @return the assessment of the soil under the weather */
    public BearingAssessment assess(Soil soil, Weather w) {
        return assessAt(soil, moisture(soil, w), w);
    }

    /** @return the assessment at a given moisture (percent), other conditions from the weather */
    public BearingAssessment assessAt(Soil soil, double moisturePct, Weather w) {
        FrostState state = frostState(soil, w);
        double q = capacity(soil, moisturePct, state);
        double p = demandKpa();
        double dw = settings.bearingMoistureDeltaPct();
        double wc = Math.max(0, Math.min(100, moisturePct));
        double c = soil.cohesionKpa(wc);
        if (state == FrostState.FROZEN && frost().form() == Frost.Form.STUDY) {
            c *= frost().cohesionFactor();
        }
        SoilProperties props = settings.soils().properties(soil);
        double design;
        double sigma;
        double prob;
        if (settings.probabilityForm() == ProbabilityForm.STUDY) {
            design = q;
            sigma = studySigma(soil, moisturePct, w, q);
            prob = sigma > 0 ? SuccessProbability.of(q - p, sigma) : (q > p ? 1 : 0);
        } else {
            design = q;
            // the design range never reaches past saturation: no weather makes the soil wetter than that
            double hi = Math.min(moisturePct + dw, Math.max(moisturePct, saturationPct(soil)));
            double lo = moisturePct - dw;
            for (int i = 0; i <= 2 * DESIGN_SAMPLES; i++) {
                double x = lo + (hi - lo) * i / (2.0 * DESIGN_SAMPLES);
                design = Math.min(design, capacity(soil, x, state));
            }
            sigma = Double.NaN;
            prob = SuccessProbability.lognormal(design, p, props.capacityCov());
        }
        return new BearingAssessment(soil.name(), moisturePct, state == FrostState.FROZEN,
                state == FrostState.THAW, frostDepthM(soil, w), c, soil.phiDeg(wc), q, design, sigma,
                props.capacityCov(), p, prob, criterion == BearingCriterion.CONE_INDEX);
    }

    /** The study's sigma: the largest change of q_f under moisture +-dw and temperature +-dT. */
    private double studySigma(Soil soil, double moisturePct, Weather w, double q) {
        double dw = settings.bearingMoistureDeltaPct();
        double dt = settings.bearingTemperatureDeltaC();
        double sigma = settings.bearingMinRelativeSigma() * q;
        for (int i = -1; i <= 1; i++) {
            for (int j = -1; j <= 1; j++) {
                if (i != 0 || j != 0) {
                    Weather shifted = w.withTemperature(w.temperatureC() + j * dt);
                    double qi = capacity(soil, moisturePct + i * dw, frostState(soil, shifted));
                    sigma = Math.max(sigma, Math.abs(qi - q));
                }
            }
        }
        return sigma;
    }
}
