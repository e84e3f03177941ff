package org.robustroute.robustness.index;

import java.util.Locale;

/** How the factors of a route combine into one robustness index (MODELS.md section 2, study eq. 3.1-3.3). */
public enum CombinationMethod {
    /** {@code I = prod I_i} (eq. 3.1). */
    PRODUCT,
    /** {@code I = [prod I_i^w_i]^(1 / sum w_i)} (eq. 3.2-3.3), the default. */
    GEOMETRIC_MEAN,
    /** {@code I = min I_i}. */
    MINIMUM;

    /** @return the config name, for example {@code geometric_mean} */
    public String configName() {
        return name().toLowerCase(Locale.ROOT);
    }

    /** @return the method of a config name, or null */
    public static CombinationMethod parse(String s) {
        for (CombinationMethod m : values()) {
            if (m.configName().equals(s)) {
                return m;
            }
        }
        return null;
    }
}
