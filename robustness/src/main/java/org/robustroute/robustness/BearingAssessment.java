package org.robustroute.robustness;

/**
 * Whether a soil carries the vehicle under a weather (MODELS.md sections 1, 5-7).
 *
 * @param soil         soil name
 * @param moisturePct  moisture after rain, percent
 * @param frozen       true when frost multiplied the cohesion
 * @param cohesionKpa  cohesion used, kPa
 * @param phiDeg       friction angle, degrees
 * @param qfKpa        bearing capacity, kPa
 * @param sigmaKpa     its standard deviation, kPa
 * @param pressureKpa  the vehicle's ground pressure, kPa
 * @param probability  success probability erf(max(0, q_f - p) / (sigma sqrt 2))
 */
public record BearingAssessment(String soil, double moisturePct, boolean frozen, double cohesionKpa, double phiDeg,
                                double qfKpa, double sigmaKpa, double pressureKpa, double probability) {

    /** @return a one-line reason for people */
    public String reason() {
        return String.format(java.util.Locale.ROOT, "%s at %.1f %% moisture%s: q_f %.0f kPa vs %.0f kPa wheel pressure"
                        + " (sigma %.0f kPa)", soil, moisturePct, frozen ? " (frozen)" : "", qfKpa, pressureKpa,
                sigmaKpa);
    }
}
