package org.robustroute.robustness.index;

import java.util.List;
import java.util.Map;

/**
 * A combination method with the weight of each factor (used by the weighted geometric mean only).
 *
 * @param weights       weight per factor name, non-negative
 * @param defaultWeight weight of a factor not listed
 */
public record CombinationRule(CombinationMethod method, Map<String, Double> weights, double defaultWeight) {

    /** The project default: weighted geometric mean, every weight 1. */
    public static final CombinationRule DEFAULT = new CombinationRule(CombinationMethod.GEOMETRIC_MEAN, Map.of(), 1);

    public CombinationRule {
        weights = Map.copyOf(weights);
    }

    /** @return the weight of the named factor */
    public double weight(String factor) {
        return weights.getOrDefault(factor, defaultWeight);
    }

    /** @return the combined index of the factors, in [0, 1]; 1 for no factors */
    public double combine(List<Factor> factors) {
        if (factors.isEmpty()) {
            return 1;
        }
        switch (method) {
            case PRODUCT: {
                double p = 1;
                for (Factor f : factors) {
                    p *= f.value();
                }
                return p;
            }
            case MINIMUM: {
                double m = 1;
                for (Factor f : factors) {
                    m = Math.min(m, f.value());
                }
                return m;
            }
            default: {
                // [prod I_i^w_i]^(1/W) = exp(sum w_i ln I_i / W); a zero factor with positive weight gives 0
                double sumW = 0;
                double sumLog = 0;
                for (Factor f : factors) {
                    double w = weight(f.name());
                    if (w == 0) {
                        continue;
                    }
                    sumW += w;
                    sumLog += w * Math.log(f.value());
                }
                return sumW == 0 ? 1 : Math.exp(sumLog / sumW);
            }
        }
    }
}
