package org.robustroute.robustness.model;

import java.util.Locale;

/**
 * Which form turns a capacity and a demand into a success probability (MODELS.md section 1), chosen by
 * {@code probability_form} in {@code config/robustness.yaml}.
 */
public enum ProbabilityForm {
    /**
     * The reliability index of structural and geotechnical practice, the default: bearing
     * {@code beta = ln(C_design / D) / sqrt(ln(1 + V^2))} (lognormal capacity), slope
     * {@code beta = (theta_max - theta) / sigma_theta}, {@code P = Phi(beta)}.
     */
    RELIABILITY,
    /**
     * The study's form (eq. 3.11 with eq. 3.14 un-swapped), kept to reproduce the study's figures:
     * {@code P = erf(max(0, m) / (sigma sqrt 2))} with the bearing sigma taken as the largest change of q_f under
     * the moisture and temperature deltas.
     */
    STUDY;

    /** @return the config name */
    public String configName() {
        return name().toLowerCase(Locale.ROOT);
    }

    /** @return the form of a config name, or null */
    public static ProbabilityForm parse(String s) {
        for (ProbabilityForm f : values()) {
            if (f.configName().equals(s)) {
                return f;
            }
        }
        return null;
    }
}
