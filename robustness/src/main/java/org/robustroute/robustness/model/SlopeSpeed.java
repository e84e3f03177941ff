package org.robustroute.robustness.model;

/** Speed on a slope (study eq. 3.15): {@code v = v0 * cos(pi/2 * theta / theta_max)}, 0 at or beyond theta_max. */
public final class SlopeSpeed {
    private SlopeSpeed() {
    }

    /**
     * @param flatSpeed     speed on the flat, any unit
     * @param thetaRad      absolute grade angle along the edge, radians (uphill and downhill alike: friction limits
     *                      braking as it limits climbing)
     * @param thetaMaxRad   the largest drivable angle, radians
     * @return the speed in the unit of {@code flatSpeed}; 0 means infeasible
     */
    public static double speed(double flatSpeed, double thetaRad, double thetaMaxRad) {
        double t = Math.abs(thetaRad);
        if (!(t < thetaMaxRad)) {
            return 0;
        }
        return flatSpeed * Math.cos(Math.PI / 2 * t / thetaMaxRad);
    }
}
