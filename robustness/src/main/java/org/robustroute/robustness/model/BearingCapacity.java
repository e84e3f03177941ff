package org.robustroute.robustness.model;

/**
 * Ultimate bearing capacity of the ground under a tyre at the surface (study 3.1.2.2, MODELS.md section 5).
 * Friction angles in degrees, cohesion and capacity in kPa.
 */
public final class BearingCapacity {
    private BearingCapacity() {
    }

    /** @return {@code Nq = exp(2 pi (0.75 - phi/360) tan phi) / (2 cos^2(45 + phi/2))} */
    public static double nq(double phiDeg) {
        double tan = Math.tan(Math.toRadians(phiDeg));
        double cos = Math.cos(Math.toRadians(45 + phiDeg / 2));
        return Math.exp(2 * Math.PI * (0.75 - phiDeg / 360) * tan) / (2 * cos * cos);
    }

    /** @return {@code Nc = (Nq - 1) / tan phi}, and 5.14 at phi = 0 */
    public static double nc(double phiDeg) {
        if (phiDeg <= 1e-9) {
            return 5.14;
        }
        return (nq(phiDeg) - 1) / Math.tan(Math.toRadians(phiDeg));
    }

    /** @return Coduto's {@code Ngamma = 2 (Nq + 1) tan phi / (1 + 0.4 sin(4 phi))} */
    public static double ngamma(double phiDeg) {
        double tan = Math.tan(Math.toRadians(phiDeg));
        return 2 * (nq(phiDeg) + 1) * tan / (1 + 0.4 * Math.sin(Math.toRadians(4 * phiDeg)));
    }

    /**
     * Terzaghi bearing capacity, Oloo et al. form at depth 0 (eq. 3.6): {@code q_f = c*Nc + 0.5*B*gamma*Ngamma}.
     *
     * @param cohesionKpa       soil cohesion c, kPa
     * @param phiDeg            internal friction angle, degrees
     * @param widthM            contact width B, metres
     * @param unitWeightKnM3    soil unit weight gamma, kN/m3
     * @return q_f, kPa
     */
    public static double qf(double cohesionKpa, double phiDeg, double widthM, double unitWeightKnM3) {
        return cohesionKpa * nc(phiDeg) + 0.5 * widthM * unitWeightKnM3 * ngamma(phiDeg);
    }

    /**
     * Sinkage estimate of the study's eq. 3.10, a diagnostic only: the depth at which the full Terzaghi formula
     * would carry the pressure, {@code D = (p - c Nc - 0.5 B gamma Ngamma) / (gamma Nq)}; 0 when the surface carries.
     *
     * @return metres
     */
    public static double sinkageM(double pressureKpa, double cohesionKpa, double phiDeg, double widthM,
                                  double unitWeightKnM3) {
        double d = (pressureKpa - qf(cohesionKpa, phiDeg, widthM, unitWeightKnM3)) / (unitWeightKnM3 * nq(phiDeg));
        return Math.max(0, d);
    }
}
