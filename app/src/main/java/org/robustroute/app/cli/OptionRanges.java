package org.robustroute.app.cli;

import java.lang.reflect.Field;
import org.robustroute.graph.config.ConfigNode;
import picocli.CommandLine;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Model.OptionSpec;

/**
 * The one validation layer of numeric command line options: before a command runs, every option with a
 * {@link Range} (on the command, its mixins and argument groups) is checked, so that -1 alternatives, NaN
 * coordinates of a box or a moisture step of 1e-9 are refused in one line instead of running, hanging or giving
 * an arbitrary result.
 */
final class OptionRanges {
    private OptionRanges() {
    }

    /** @return the range as the options' help texts state it, for example {@code 0 .. 10} or {@code 1 .. 5000 m} */
    static String text(Range r) {
        return ConfigNode.range(r.min(), r.max(), r.unit());
    }

    /** @return the range of a field-backed option, or null */
    static Range of(OptionSpec option) {
        return option.userObject() instanceof Field f ? f.getAnnotation(Range.class) : null;
    }

    /**
     * @throws CommandLine.ParameterException naming the option, the value and the allowed range for the first
     *                                        value outside it; printed as one line with a pointer to --help
     */
    static void check(CommandLine.ParseResult parsed) {
        for (CommandLine cl : parsed.asCommandLineList()) {
            String problem = problem(cl.getCommandSpec());
            if (problem != null) {
                throw new CommandLine.ParameterException(cl, problem);
            }
        }
    }

    /** @return what is wrong with the first option value outside its range, or null */
    static String problem(CommandSpec spec) {
        for (OptionSpec o : spec.options()) {
            Range r = of(o);
            Object v = o.getValue();
            if (r == null || v == null) {
                continue;
            }
            // a list option (--areas 74,540) has each of its values checked
            for (Object e : v instanceof java.util.Collection<?> c ? c : java.util.List.of(v)) {
                if (e instanceof Number n) {
                    String problem = problem(o.longestName(), n.doubleValue(), r);
                    if (problem != null) {
                        return problem;
                    }
                }
            }
        }
        return null;
    }

    private static String problem(String option, double d, Range r) {
        if (!Double.isFinite(d)) {
            return option + " " + d + " is not a number; give one in " + text(r);
        }
        if (d < r.min() || d > r.max()) {
            return option + " " + ConfigNode.fmt(d) + " is outside the allowed range " + text(r);
        }
        return null;
    }
}
