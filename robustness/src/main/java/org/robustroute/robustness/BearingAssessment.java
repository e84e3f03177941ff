package org.robustroute.robustness;

import java.util.Locale;

/**
 * Whether a soil carries the vehicle under a weather (MODELS.md sections 1, 5-7).
 *
 * @param soil          soil name
 * @param moisturePct   moisture after rain, percent
 * @param frozen        true when frost makes the ground carry (deep enough, or the study's frozen ground)
 * @param thawing       true in a thaw after frost (capacity weakened)
 * @param frostDepthM   frost depth (Stefan), metres
 * @param cohesionKpa   cohesion used, kPa
 * @param phiDeg        friction angle, degrees
 * @param qfKpa         bearing capacity at the moisture, kPa
 * @param designQfKpa   design capacity: the lowest over the moisture range (reliability form), kPa; q_f in the
 *                      study form
 * @param sigmaKpa      the study form's sigma of q_f, kPa; NaN in the reliability form
 * @param capacityCov   coefficient of variation of the capacity (reliability form)
 * @param pressureKpa   the vehicle's ground pressure, kPa
 * @param probability   success probability in the configured form
 * @param coneIndex     true under the cone index criterion: qfKpa and designQfKpa are then the rating cone index
 *                      RCI and pressureKpa the vehicle cone index VCI
 */
public record BearingAssessment(String soil, double moisturePct, boolean frozen, boolean thawing, double frostDepthM,
                                double cohesionKpa, double phiDeg, double qfKpa, double designQfKpa, double sigmaKpa,
                                double capacityCov, double pressureKpa, double probability, boolean coneIndex) {

    /** @return a one-line reason for people */
    public String reason() {
        String state = frozen ? String.format(Locale.ROOT, " (frozen %.0f cm deep)", 100 * frostDepthM)
                : thawing ? " (thawing)" : "";
        if (coneIndex) {
            return String.format(Locale.ROOT, "%s at %.1f %% moisture%s: design RCI %.0f kPa (%.0f kPa at the"
                    + " moisture) vs VCI %.0f kPa", soil, moisturePct, state, designQfKpa, qfKpa, pressureKpa);
        }
        if (Double.isNaN(sigmaKpa)) {
            return String.format(Locale.ROOT, "%s at %.1f %% moisture%s: design q_f %.0f kPa (%.0f kPa at the"
                    + " moisture) vs %.0f kPa ground pressure (V %.2f)", soil, moisturePct, state, designQfKpa, qfKpa,
                    pressureKpa, capacityCov);
        }
        return String.format(Locale.ROOT, "%s at %.1f %% moisture%s: q_f %.0f kPa vs %.0f kPa ground pressure"
                + " (sigma %.0f kPa)", soil, moisturePct, state, qfKpa, pressureKpa, sigmaKpa);
    }
}
