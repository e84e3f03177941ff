package org.robustroute.robustness.index;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Locale;

/**
 * The robustness index of a route (MODELS.md section 2): its factors, each in [0, 1] with the weakest place, and
 * their combination by the configured rule. Further factors (the roadblock simulation's {@code reroute}) are
 * added with {@link #with(Factor)}.
 */
public final class RobustnessIndex {
    /** The factors whose product is the success probability. */
    public static final List<String> SUCCESS_FACTORS = List.of("slope", "bearing", "exposure");

    private final List<Factor> factors;
    private final CombinationRule rule;
    private final double value;

    private RobustnessIndex(List<Factor> factors, CombinationRule rule) {
        this.factors = Collections.unmodifiableList(new ArrayList<>(factors));
        this.rule = rule;
        this.value = rule.combine(this.factors);
    }

    /** @return the index of the factors combined by the rule */
    public static RobustnessIndex combine(List<Factor> factors, CombinationRule rule) {
        for (int i = 0; i < factors.size(); i++) {
            for (int j = i + 1; j < factors.size(); j++) {
                if (factors.get(i).name().equals(factors.get(j).name())) {
                    throw new IllegalArgumentException("factor " + factors.get(i).name() + " given twice");
                }
            }
        }
        return new RobustnessIndex(factors, rule);
    }

    /** @return the index of the factors by the default rule (geometric mean, weights 1) */
    public static RobustnessIndex combine(List<Factor> factors) {
        return combine(factors, CombinationRule.DEFAULT);
    }

    /** @return a new index with the factor added, or replacing the factor of the same name */
    public RobustnessIndex with(Factor f) {
        List<Factor> out = new ArrayList<>();
        for (Factor g : factors) {
            if (!g.name().equals(f.name())) {
                out.add(g);
            }
        }
        out.add(f);
        return new RobustnessIndex(out, rule);
    }

    /** @return the combined index, in [0, 1] */
    public double value() {
        return value;
    }

    /**
     * The headline figure for an operator (MODELS.md section 2): the chance to arrive without being stopped by the
     * ground, a slope or a threat, the product of the slope, bearing and exposure factors. Re-routability is a share
     * of length, not a probability, so it is in the index but not here. The geometric mean of the index hides a real
     * no-go (bearing 0.1 still scores 0.56), which is why both are shown.
     *
     * @return the product of the {@link #SUCCESS_FACTORS} present, in [0, 1]; 1 without any
     */
    public double successProbability() {
        double p = 1;
        for (Factor f : factors) {
            if (SUCCESS_FACTORS.contains(f.name())) {
                p *= f.value();
            }
        }
        return p;
    }

    /** @return the factors in order */
    public List<Factor> factors() {
        return factors;
    }

    /** @return the factor of that name, or null */
    public Factor factor(String name) {
        for (Factor f : factors) {
            if (f.name().equals(name)) {
                return f;
            }
        }
        return null;
    }

    /** @return the rule used to combine */
    public CombinationRule rule() {
        return rule;
    }

    /** @return the weakest factor (smallest value), or null without factors */
    public Factor weakest() {
        Factor w = null;
        for (Factor f : factors) {
            if (w == null || f.value() < w.value()) {
                w = f;
            }
        }
        return w;
    }

    /** @return a multi-line summary: the index, then one line per factor with its weakest place */
    public String describe() {
        StringBuilder sb = new StringBuilder();
        sb.append(String.format(Locale.ROOT, "success probability %.3f, robustness index %.3f (%s)",
                successProbability(), value, rule.method().configName()));
        for (Factor f : factors) {
            sb.append(String.format(Locale.ROOT, "%n  %-9s %.3f", f.name(), f.value()));
            if (f.hasPlace()) {
                sb.append(String.format(Locale.ROOT, "  weakest at %.5f,%.5f (edge %d)", f.lat(), f.lon(), f.edge()));
            }
            if (f.reason() != null && !f.reason().isEmpty()) {
                sb.append(": ").append(f.reason());
            }
        }
        return sb.toString();
    }

    @Override
    public String toString() {
        return describe();
    }
}
