package org.robustroute.robustness.model;

import java.util.Locale;

/**
 * Frost in the ground (MODELS.md section 7), from {@code frost} in {@code config/soils.yaml}.
 * <p>
 * Form {@code depth}, the default: the frost depth follows Stefan's solution {@code z = k sqrt(F)} with F the
 * freezing index (degree-days below 0 C) and k per soil. Frost deeper than the bearing depth carries the vehicle
 * with the strength of frozen ground (the capacity is the larger of that strength and the unfrozen q_f); shallower
 * frost does not help, since the wheel load reaches the unfrozen soil under it. A thaw after frost (temperature
 * above 0 with a freezing index left in the ground) is the weakest state: the melt water cannot drain through the
 * frozen layer below, so the unfrozen capacity is multiplied by the thaw factor.
 * <p>
 * Why not the study's cohesion factor: it multiplies a cohesion that wet soil no longer has (0 above about 34 %
 * for black soil), so frozen saturated ground stayed closed. Form {@code study} keeps it for the study's figures.
 *
 * @param form                 depth (default) or study
 * @param minDays              study form: days below 0 C after which the ground counts as frozen
 * @param cohesionFactor       study form: cohesion of frozen ground over the unfrozen cohesion
 * @param bearingDepthM        depth form: frost deeper than this carries the vehicle, metres
 * @param frozenStrengthKpa    depth form: bearing capacity of frozen ground, kPa
 * @param thawCapacityFactor   depth form: factor on the unfrozen capacity during a thaw after frost, in (0, 1]
 * @param defaultKCm           depth form: Stefan coefficient k of soils without their own, cm per sqrt(C day)
 */
public record Frost(Form form, double minDays, double cohesionFactor, double bearingDepthM,
                    double frozenStrengthKpa, double thawCapacityFactor, double defaultKCm) {

    /** How frost enters the bearing capacity. */
    public enum Form {
        DEPTH, STUDY;

        /** @return the config name */
        public String configName() {
            return name().toLowerCase(Locale.ROOT);
        }
    }

    /**
     * @param temperatureC          air temperature, C
     * @param daysBelowZero         days below 0 C
     * @param givenFreezingIndex    freezing index of the weather, C days; NaN when not given
     * @return the freezing index F, C days: the given one, else days below zero times the negative temperature
     */
    public static double freezingIndex(double temperatureC, double daysBelowZero, double givenFreezingIndex) {
        if (!Double.isNaN(givenFreezingIndex)) {
            return givenFreezingIndex;
        }
        return daysBelowZero * Math.max(0, -temperatureC);
    }

    /** @return Stefan's frost depth {@code z = k sqrt(F)}, metres, for k in cm per sqrt(C day) */
    public static double depthM(double kCm, double freezingIndex) {
        return kCm * Math.sqrt(Math.max(0, freezingIndex)) / 100;
    }
}
