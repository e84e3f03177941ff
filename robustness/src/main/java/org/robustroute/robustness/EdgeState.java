package org.robustroute.robustness;

import java.util.Locale;
import org.robustroute.robustness.exposure.PointThreat;
import org.robustroute.robustness.model.FrictionSurface;

/**
 * Everything the conditions weighting worked out for one directed edge: why it is open or closed, its speed, and
 * each factor's success probability. Angles in degrees, speeds in km/h, times in seconds.
 *
 * @param closedReason   null when the edge is open, else why it is closed
 * @param surface        the surface as the weather makes it (snow, ice, ...)
 * @param mu             friction coefficient used
 * @param tippingDeg     the cross-slope limit: the smaller of the tipping angle and the sliding angle atan(mu)
 * @param flatSpeedKmh   speed on the flat before slope, km/h (0 when the edge cannot be driven)
 * @param speedKmh       speed after the slope model, km/h
 * @param timeS          travel time, seconds (+Infinity when closed)
 * @param weight         routing cost: time plus penalty-zone seconds (+Infinity when closed)
 * @param bearing        soil assessment, null when the ground is paved or water
 * @param iceNeededCm    ice thickness Gold's formula needs, NaN off water
 * @param worstThreat    the threat contributing most exposure, or null
 * @param penaltySPerS   extra seconds per second from penalty zones
 */
public record EdgeState(int edge, String closedReason, FrictionSurface surface, double mu, double climbMaxDeg,
                        double gradeDeg, double crossSlopeDeg, double tippingDeg, double flatSpeedKmh,
                        double speedKmh, double timeS, double weight, double pSlope, double pBearing,
                        double pExposure, BearingAssessment bearing, double iceCm, double iceNeededCm,
                        PointThreat worstThreat, double penaltySPerS) {

    /** @return true when the edge can be driven */
    public boolean open() {
        return closedReason == null;
    }

    /** @return the slope factor's reason for people */
    public String slopeReason() {
        return String.format(Locale.ROOT, "grade %.1f deg vs max %.1f deg on %s (mu %.2f); cross-slope %.1f deg vs"
                + " max %.1f deg (tipping or sliding)", gradeDeg, climbMaxDeg, surface.configName(), mu, crossSlopeDeg, tippingDeg);
    }

    /** @return the bearing factor's reason for people */
    public String bearingReason() {
        if (!Double.isNaN(iceNeededCm)) {
            return String.format(Locale.ROOT, "ice %.1f cm vs %.1f cm needed (Gold)", iceCm, iceNeededCm);
        }
        return bearing == null ? "paved ground" : bearing.reason();
    }

    /** @return the exposure factor's reason for people */
    public String exposureReason() {
        if (worstThreat == null) {
            return "no threat in view";
        }
        return String.format(Locale.ROOT, "in view of %s (%s, range %.0f m)", worstThreat.name(),
                worstThreat.kind().configName(), worstThreat.rangeM());
    }

    /** @return a multi-line explanation for the CLI and GUI */
    public String describe() {
        StringBuilder sb = new StringBuilder();
        sb.append("edge ").append(edge).append(": ").append(open() ? "open" : "closed: " + closedReason);
        sb.append(String.format(Locale.ROOT, "%n  speed %.1f km/h (flat %.1f km/h), time %.1f s, cost %.1f s",
                speedKmh, flatSpeedKmh, timeS, weight));
        sb.append(String.format(Locale.ROOT, "%n  slope    P %.4f: %s", pSlope, slopeReason()));
        sb.append(String.format(Locale.ROOT, "%n  bearing  P %.4f: %s", pBearing, bearingReason()));
        sb.append(String.format(Locale.ROOT, "%n  exposure P %.4f: %s", pExposure, exposureReason()));
        if (penaltySPerS > 0) {
            sb.append(String.format(Locale.ROOT, "%n  penalty zone: +%.2f s per s", penaltySPerS));
        }
        return sb.toString();
    }
}
