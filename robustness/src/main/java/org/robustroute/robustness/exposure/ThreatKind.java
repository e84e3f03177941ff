package org.robustroute.robustness.exposure;

/** The risk-rate models of a point threat (MODELS.md section 8). */
public enum ThreatKind {
    /** Eye, linear fall-off: {@code f = 1 - r / r_max}. */
    EYE_LINEAR("eye-linear"),
    /** Eye, exponential: {@code f = 2^(-2 r / r_max)}, 1 at the centre and 0.5 at r_max / 2. */
    EYE_EXPONENTIAL("eye-exponential"),
    /** Eye, inverse distance: {@code f = min(1, r_max / (4 r))}, 0.5 at r_max / 2. */
    EYE_INVERSE("eye-inverse"),
    /** Radar: 1 inside the range times the aspect factor of the vehicle's side turned to it. */
    RADAR("radar");

    private final String configName;

    ThreatKind(String configName) {
        this.configName = configName;
    }

    public String configName() {
        return configName;
    }

    /** @return the kind of a config name, or null */
    public static ThreatKind parse(String s) {
        for (ThreatKind k : values()) {
            if (k.configName.equals(s)) {
                return k;
            }
        }
        return null;
    }

    /**
     * @param r     distance from the threat, metres
     * @param rMax  range, metres
     * @param aspect radar aspect factor in [0, 1] (ignored by the eye models)
     * @return the risk rate f in [0, 1]; 0 beyond the range
     */
    public double rate(double r, double rMax, double aspect) {
        if (r > rMax) {
            return 0;
        }
        return switch (this) {
            case EYE_LINEAR -> 1 - r / rMax;
            case EYE_EXPONENTIAL -> Math.pow(2, -2 * r / rMax);
            case EYE_INVERSE -> r <= 0 ? 1 : Math.min(1, rMax / (4 * r));
            case RADAR -> aspect;
        };
    }

    /**
     * Radar aspect factor {@code L(theta) / max(l_w, l_l)}, {@code L = sqrt(l_w^2 cos^2 theta + l_l^2 sin^2 theta)}.
     *
     * @param cosTheta cosine of the angle between the heading and the line from the radar to the vehicle
     * @param widthM   vehicle width l_w, metres
     * @param lengthM  vehicle length l_l, metres
     */
    public static double aspectFactor(double cosTheta, double widthM, double lengthM) {
        double c2 = cosTheta * cosTheta;
        double l = Math.sqrt(widthM * widthM * c2 + lengthM * lengthM * (1 - c2));
        return l / Math.max(widthM, lengthM);
    }
}
