package org.robustroute.app.gui;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.robustroute.robustness.index.Factor;
import org.robustroute.robustness.index.RobustnessIndex;

/**
 * The robustness index of a route as the route list shows it.
 *
 * @param index       the index, 0 (fragile) .. 1 (robust)
 * @param factors     the factors it is made of, name to value, in display order
 * @param description the robustness module's summary with each factor's weakest place
 * @param source      the index itself (null for a view built by hand)
 * @param findings    what could stop the vehicle, in plain words, per factor of the conditions (may be empty)
 */
public record RobustnessView(double index, Map<String, Double> factors, String description, RobustnessIndex source,
                             List<RouteFindings.Finding> findings) {
    public RobustnessView {
        factors = java.util.Collections.unmodifiableMap(new LinkedHashMap<>(factors));
        findings = List.copyOf(findings);
    }

    /** @return the view of an index without findings */
    public static RobustnessView of(RobustnessIndex ri) {
        return of(ri, List.of());
    }

    /** @return the view of an index with the findings of its factors */
    static RobustnessView of(RobustnessIndex ri, List<RouteFindings.Finding> findings) {
        Map<String, Double> f = new LinkedHashMap<>();
        for (Factor x : ri.factors()) {
            f.put(x.name(), x.value());
        }
        return new RobustnessView(ri.value(), f, ri.describe(), ri, findings);
    }

    /**
     * @return the chance to arrive without being stopped by the ground, a slope or a threat (the product of the
     * slope, bearing and exposure factors, {@link RobustnessIndex#successProbability()}), 0 .. 1; NaN for a view
     * built by hand without its index
     */
    public double successProbability() {
        return source == null ? Double.NaN : source.successProbability();
    }

    /** @return the view of another index of the same route (a factor added), the findings kept */
    RobustnessView withIndex(RobustnessIndex ri) {
        return of(ri, findings);
    }
}
