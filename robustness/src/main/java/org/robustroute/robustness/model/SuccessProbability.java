package org.robustroute.robustness.model;

/**
 * The success probability of one factor (MODELS.md section 1): a capacity compared with a demand whose margin
 * is uncertain with a normal error of standard deviation sigma.
 * <p>
 * {@code P = 2 * max(0, Phi(m / sigma) - 0.5) = erf(max(0, m) / (sigma * sqrt 2))}, m = capacity - demand. P is 0
 * once the demand reaches the capacity and tends to 1 as the margin grows. (The study's eq. 3.14 has its two terms
 * swapped; this is the corrected form.)
 */
public final class SuccessProbability {
    private static final double SQRT2 = Math.sqrt(2);

    private SuccessProbability() {
    }

    /**
     * @param margin capacity minus demand, in any unit
     * @param sigma  standard deviation of the margin, same unit, positive
     * @return the success probability in [0, 1]
     */
    public static double of(double margin, double sigma) {
        if (!(sigma > 0)) {
            throw new IllegalArgumentException("sigma must be positive, got " + sigma);
        }
        if (Double.isNaN(margin) || margin <= 0) {
            return 0;
        }
        if (margin == Double.POSITIVE_INFINITY) {
            return 1;
        }
        return erf(margin / (sigma * SQRT2));
    }

    /**
     * The error function, fractional error below 1.2e-7 everywhere (Chebyshev fit of erfc, Numerical Recipes
     * 2nd ed. section 6.2).
     */
    public static double erf(double x) {
        double z = Math.abs(x);
        double t = 1 / (1 + 0.5 * z);
        double erfc = t * Math.exp(-z * z - 1.26551223 + t * (1.00002368 + t * (0.37409196 + t * (0.09678418
                + t * (-0.18628806 + t * (0.27886807 + t * (-1.13520398 + t * (1.48851587
                + t * (-0.82215223 + t * 0.17087277)))))))));
        double r = 1 - erfc;
        return x >= 0 ? r : -r;
    }
}
