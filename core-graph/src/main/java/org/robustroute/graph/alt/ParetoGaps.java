package org.robustroute.graph.alt;

import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.config.ConfigFiles;
import org.robustroute.graph.config.ConfigNode;

/**
 * How far apart two routes of the time against robustness front must be for both to be offered: at least
 * {@code minTimeGapS} seconds of travel time, or more than {@code minProbabilityGap} of success probability.
 * Routes closer in both are the same choice to an operator (the North Bayreuth demo found three trade-offs within
 * 0.1 s of each other).
 *
 * @param minTimeGapS       seconds, at least 0
 * @param minProbabilityGap success probability, in [0, 1]
 */
public record ParetoGaps(double minTimeGapS, double minProbabilityGap) {
    /** The file name inside the config directory. */
    public static final String FILE = "pareto.yaml";
    /** No filtering: every supported point of the front is offered. */
    public static final ParetoGaps NONE = new ParetoGaps(0, 0);

    /** Checks the ranges. */
    public ParetoGaps {
        if (!(minTimeGapS >= 0 && minTimeGapS < Double.POSITIVE_INFINITY)) {
            throw new IllegalArgumentException("minimum time gap must be finite and >= 0 s, got " + minTimeGapS);
        }
        if (!(minProbabilityGap >= 0 && minProbabilityGap <= 1)) {
            throw new IllegalArgumentException("minimum probability gap must be in [0, 1], got " + minProbabilityGap);
        }
    }

    /** @return the gaps of {@code config/pareto.yaml} */
    public static ParetoGaps load(ConfigSource source) {
        ConfigNode n = ConfigFiles.open(source, FILE);
        n.allowOnly("min_time_gap_s", "min_probability_gap");
        return new ParetoGaps(n.number("min_time_gap_s", 0, 86_400, "s"),
                n.number("min_probability_gap", 0, 1, ""));
    }

    /**
     * @param timeA seconds; {@code probabilityA} in [0, 1]; likewise for B
     * @return true when the two routes differ by too little in both time and probability to be offered together
     */
    public boolean tooClose(double timeA, double probabilityA, double timeB, double probabilityB) {
        return Math.abs(timeA - timeB) < minTimeGapS && Math.abs(probabilityA - probabilityB) <= minProbabilityGap;
    }
}
