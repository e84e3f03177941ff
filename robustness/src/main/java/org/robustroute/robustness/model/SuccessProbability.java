package org.robustroute.robustness.model;

/**
 * The success probability of one factor (MODELS.md section 1): a capacity compared with a demand.
 * <p>
 * The project's form is the reliability index ({@link #lognormal}, {@link #normal}): {@code P = Phi(beta)}, 0.5
 * where the (design) capacity equals the demand, tending to 0 below it and to 1 above it. Phi(beta) is never
 * exactly 0 for a finite margin; hard limits (a building, open water, a closed road) are set to 0 by the caller.
 * <p>
 * The study's form ({@link #of}) is {@code P = 2 * max(0, Phi(m / sigma) - 0.5) = erf(max(0, m) / (sigma sqrt 2))},
 * m = capacity - demand: 0 once the demand reaches the capacity. (The study's eq. 3.14 has its two terms swapped;
 * this is the corrected form.) It is kept for {@code probability_form: study}.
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
     * Reliability index with a multiplicative (lognormal) capacity error: {@code beta = ln(C / D) / s} with
     * {@code s = sqrt(ln(1 + V^2))}, {@code P = Phi(beta)}.
     *
     * @param capacity design capacity C, any unit (kPa for bearing)
     * @param demand   demand D, same unit, positive
     * @param cov      coefficient of variation V of the capacity, positive
     * @return P in [0, 1]; 0 when the capacity is 0 or NaN
     */
    public static double lognormal(double capacity, double demand, double cov) {
        if (!(cov > 0)) {
            throw new IllegalArgumentException("coefficient of variation must be positive, got " + cov);
        }
        if (!(capacity > 0)) {
            return 0;
        }
        if (!(demand > 0)) {
            return 1;
        }
        return phi(Math.log(capacity / demand) / Math.sqrt(Math.log(1 + cov * cov)));
    }

    /**
     * Reliability index with an additive (normal) error: {@code beta = margin / sigma}, {@code P = Phi(beta)}.
     *
     * @param margin capacity minus demand (for a slope: theta_max - theta), any unit
     * @param sigma  standard deviation of the error, same unit, positive
     * @return P in [0, 1]; 0 for a NaN margin
     */
    public static double normal(double margin, double sigma) {
        if (!(sigma > 0)) {
            throw new IllegalArgumentException("sigma must be positive, got " + sigma);
        }
        if (Double.isNaN(margin)) {
            return 0;
        }
        return phi(margin / sigma);
    }

    /** @return the standard normal distribution function {@code Phi(x) = (1 + erf(x / sqrt 2)) / 2} */
    public static double phi(double x) {
        if (x == Double.POSITIVE_INFINITY) {
            return 1;
        }
        if (x == Double.NEGATIVE_INFINITY) {
            return 0;
        }
        // erfc form for the lower tail keeps small probabilities relative-accurate instead of 1 - (1 - tiny)
        return x >= 0 ? 1 - 0.5 * erfc(x / SQRT2) : 0.5 * erfc(-x / SQRT2);
    }

    /** @return the probability of the form: {@link #normal} or the study's {@link #of} */
    public static double additive(ProbabilityForm form, double margin, double sigma) {
        return form == ProbabilityForm.STUDY ? of(margin, sigma) : normal(margin, sigma);
    }

    /**
     * The error function, fractional error below 1.2e-7 everywhere (Chebyshev fit of erfc, Numerical Recipes
     * 2nd ed. section 6.2).
     */
    public static double erf(double x) {
        double r = 1 - erfc(Math.abs(x));
        return x >= 0 ? r : -r;
    }

    /** @return the complementary error function of {@code x >= 0}, {@code 1 - erf(x)}, same fit as {@link #erf} */
    private static double erfc(double z) {
        double t = 1 / (1 + 0.5 * z);
        double erfc = t * Math.exp(-z * z - 1.26551223 + t * (1.00002368 + t * (0.37409196 + t * (0.09678418
                + t * (-0.18628806 + t * (0.27886807 + t * (-1.13520398 + t * (1.48851587
                + t * (-0.82215223 + t * 0.17087277)))))))));
        return erfc;
    }
}
