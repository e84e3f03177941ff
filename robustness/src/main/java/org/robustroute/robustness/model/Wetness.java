package org.robustroute.robustness.model;

import java.util.Locale;

/**
 * How wet the ground surface is after rain (MODELS.md section 4). The study's binary threshold (wet when the rain
 * of the last 24 h exceeds a few mm) is sensitive near the threshold, so a continuous ramp is offered too.
 *
 * @param model           threshold or continuous
 * @param thresholdMm     threshold model: wet when rain in 24 h exceeds this, mm
 * @param fullWetMm       continuous model: rain in 24 h that makes the ground fully wet, mm
 */
public record Wetness(Model model, double thresholdMm, double fullWetMm) {

    /** The two wetness models. */
    public enum Model {
        THRESHOLD, CONTINUOUS;

        /** @return the model of a config name, or null when unknown */
        public static Model parse(String s) {
            for (Model m : values()) {
                if (m.configName().equals(s)) {
                    return m;
                }
            }
            return null;
        }

        public String configName() {
            return name().toLowerCase(Locale.ROOT);
        }
    }

    /**
     * @param rain24hMm rain in the last 24 h, mm
     * @return wet share s in [0, 1]: threshold 0 or 1, continuous clamp(rain / fullWet, 0, 1)
     */
    public double wetShare(double rain24hMm) {
        if (model == Model.THRESHOLD) {
            return rain24hMm > thresholdMm ? 1 : 0;
        }
        return Math.max(0, Math.min(1, rain24hMm / fullWetMm));
    }

    /** @return the same settings with another model */
    public Wetness withModel(Model m) {
        return new Wetness(m, thresholdMm, fullWetMm);
    }
}
