package org.robustroute.app.cli;

import java.lang.annotation.ElementType;
import java.lang.annotation.Retention;
import java.lang.annotation.RetentionPolicy;
import java.lang.annotation.Target;

/**
 * The allowed values of a numeric command line option, inclusive; {@link OptionRanges} refuses anything else (and
 * NaN and infinities) before the command runs. The option's {@code --help} text states the same range, as
 * {@link OptionRanges#text(Range)} writes it.
 */
@Retention(RetentionPolicy.RUNTIME)
@Target(ElementType.FIELD)
public @interface Range {
    /** Smallest allowed value. */
    double min();

    /** Largest allowed value. */
    double max();

    /** Unit for messages, for example {@code m} or {@code %}; empty for counts. */
    String unit() default "";
}
