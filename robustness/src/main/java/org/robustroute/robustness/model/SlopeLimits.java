package org.robustroute.robustness.model;

/** The largest slopes a vehicle can drive (study 3.1.3.1). Angles in radians. */
public final class SlopeLimits {
    private SlopeLimits() {
    }

    /** @return the steepest climb before the wheels slip, {@code atan(mu)} (eq. 3.12), radians */
    public static double climbAngle(double mu) {
        return Math.atan(mu);
    }

    /**
     * A box of width b and height h with its centre of mass in the middle tips over at {@code atan(b / h)}.
     *
     * @param trackWidthM   track width b, metres
     * @param comHeightM    height of the centre of mass, metres (h = twice this)
     * @return the tipping angle, radians
     */
    public static double tippingAngle(double trackWidthM, double comHeightM) {
        return Math.atan(trackWidthM / (2 * comHeightM));
    }

    /** @return the angle of a rise over run, radians, unsigned */
    public static double angleOf(double riseOverRun) {
        return Math.atan(Math.abs(riseOverRun));
    }
}
