package org.robustroute.app.gui;

import java.util.LinkedHashMap;
import java.util.Map;

/**
 * The robustness index of a route as the route list shows it.
 *
 * @param index   the index, 0 (fragile) .. 1 (robust)
 * @param factors the factors it is made of, name to value, in display order
 */
public record RobustnessView(double index, Map<String, Double> factors) {
    public RobustnessView {
        factors = java.util.Collections.unmodifiableMap(new LinkedHashMap<>(factors));
    }
}
