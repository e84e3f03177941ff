package org.robustroute.robustness;

import org.robustroute.robustness.config.ModelSettings;
import org.robustroute.robustness.model.BearingCapacity;
import org.robustroute.robustness.model.ContactPressure;
import org.robustroute.robustness.model.Soil;
import org.robustroute.robustness.model.SoilMoisture;
import org.robustroute.robustness.model.SuccessProbability;

/**
 * Bearing capacity of a soil against the vehicle's contact pressure, with moisture from rain (eq. 3.18), frost
 * (cohesion factor) and the study's sigma: the change of q_f under moisture +-delta_w and temperature +-delta_T
 * (3.1.2.8), never below a share of q_f.
 */
public final class BearingModel {
    private final ModelSettings settings;
    private final ContactPressure contact;

    public BearingModel(ModelSettings settings, Vehicle vehicle) {
        this(settings, vehicle.contactPressure());
    }

    public BearingModel(ModelSettings settings, ContactPressure contact) {
        this.settings = settings;
        this.contact = contact;
    }

    /** @return the vehicle contact used */
    public ContactPressure contact() {
        return contact;
    }

    /** @return the soil's moisture under the weather, percent */
    public double moisture(Soil soil, Weather w) {
        return SoilMoisture.moisture(w.seasonMoisturePct(), w.rain24hMm(), settings.soils().topLayerM(),
                soil.dryDensityKgM3());
    }

    /** @return q_f of the soil at that moisture and temperature, with frost when the days below zero allow it */
    public double qf(Soil soil, double moisturePct, double temperatureC, double daysBelowZero) {
        double w = Math.max(0, Math.min(100, moisturePct));
        double c = soil.cohesionKpa(w);
        if (temperatureC < 0 && daysBelowZero >= settings.soils().frostMinDays()) {
            c *= settings.soils().frostCohesionFactor();
        }
        return BearingCapacity.qf(c, soil.phiDeg(w), contact.widthM(), soil.unitWeightKnM3());
    }

    /** @return the assessment of the soil under the weather */
    public BearingAssessment assess(Soil soil, Weather w) {
        double m = moisture(soil, w);
        return assessAt(soil, m, w);
    }

    /** @return the assessment at a given moisture (percent), other conditions from the weather */
    public BearingAssessment assessAt(Soil soil, double moisturePct, Weather w) {
        double t = w.temperatureC();
        double days = w.daysBelowZero();
        boolean frozen = t < 0 && days >= settings.soils().frostMinDays();
        double q = qf(soil, moisturePct, t, days);
        double dw = settings.bearingMoistureDeltaPct();
        double dt = settings.bearingTemperatureDeltaC();
        double sigma = settings.bearingMinRelativeSigma() * q;
        for (int i = -1; i <= 1; i++) {
            for (int j = -1; j <= 1; j++) {
                if (i != 0 || j != 0) {
                    sigma = Math.max(sigma, Math.abs(qf(soil, moisturePct + i * dw, t + j * dt, days) - q));
                }
            }
        }
        double p = contact.pressureKpa();
        double prob = sigma > 0 ? SuccessProbability.of(q - p, sigma) : (q > p ? 1 : 0);
        double wc = Math.max(0, Math.min(100, moisturePct));
        double c = soil.cohesionKpa(wc) * (frozen ? settings.soils().frostCohesionFactor() : 1);
        return new BearingAssessment(soil.name(), moisturePct, frozen, c, soil.phiDeg(wc), q, sigma, p, prob);
    }
}
