package org.robustroute.robustness.sim;

/**
 * The settings of a roadblock simulation; defaults in {@code config/simulation.yaml} ({@link SimulationConfig}).
 *
 * @param spacingM      distance between equidistant sample points, metres
 * @param randomPoints  when positive, that many random sample points per route instead of equidistant ones
 * @param seed          seed of the random sample points
 * @param radiusM       roadblock circle radius, metres
 * @param toleranceS    penalty up to which a block counts as re-routable, seconds (weighting units)
 * @param model         how the penalty is counted
 * @param threads       worker threads, 0 for one per available processor
 * @param mergeRuns     search consecutive points that close the same edges once
 * @param histogramBins bins of the penalty histogram
 * @param confidenceZ   normal quantile of the Monte Carlo confidence interval (1.96 for 95 %)
 * @param method        detour search: the exact fast method or the naive reference
 */
public record SimulationSettings(double spacingM, int randomPoints, long seed, double radiusM, double toleranceS,
                                 PenaltyModel model, int threads, boolean mergeRuns, int histogramBins,
                                 double confidenceZ, DetourMethod method) {

    public SimulationSettings {
        check(spacingM > 0 && !Double.isInfinite(spacingM), "spacing", spacingM + " m", "a positive distance");
        check(randomPoints >= 0, "random points", String.valueOf(randomPoints), "0 or more");
        check(radiusM >= 0 && !Double.isInfinite(radiusM), "radius", radiusM + " m", "a distance >= 0");
        check(toleranceS >= 0 && !Double.isInfinite(toleranceS), "tolerance", toleranceS + " s", "a time >= 0");
        check(threads >= 0, "threads", String.valueOf(threads), "0 (one per processor) or more");
        check(histogramBins >= 1, "histogram bins", String.valueOf(histogramBins), "1 or more");
        check(confidenceZ > 0 && !Double.isInfinite(confidenceZ), "confidence z", String.valueOf(confidenceZ),
                "a positive number");
        if (model == null || method == null) {
            throw new IllegalArgumentException("simulation model and method must be given");
        }
    }

    private static void check(boolean ok, String what, String value, String allowed) {
        if (!ok) {
            throw new IllegalArgumentException("simulation " + what + " " + value + " is not allowed; use " + allowed);
        }
    }

    /**
     * @return the number of worker threads to run: the setting, but never more than the machine's processors (the
     *         work is CPU-bound, and every worker holds search arrays the size of the graph); the processors when 0
     */
    public int effectiveThreads() {
        int processors = Math.max(1, Runtime.getRuntime().availableProcessors());
        return threads > 0 ? Math.min(threads, processors) : processors;
    }

    /** @return true for Monte Carlo sampling */
    public boolean isRandom() {
        return randomPoints > 0;
    }

    /** @return a copy with equidistant points {@code metres} apart (random sampling off) */
    public SimulationSettings withSpacing(double metres) {
        return new SimulationSettings(metres, 0, seed, radiusM, toleranceS, model, threads, mergeRuns, histogramBins,
                confidenceZ, method);
    }

    /** @return a copy with {@code points} random points per route from the seed (0 points: equidistant) */
    public SimulationSettings withRandom(int points, long newSeed) {
        return new SimulationSettings(spacingM, points, newSeed, radiusM, toleranceS, model, threads, mergeRuns,
                histogramBins, confidenceZ, method);
    }

    /** @return a copy with another block radius, metres */
    public SimulationSettings withRadius(double metres) {
        return new SimulationSettings(spacingM, randomPoints, seed, metres, toleranceS, model, threads, mergeRuns,
                histogramBins, confidenceZ, method);
    }

    /** @return a copy with another re-routability tolerance, seconds */
    public SimulationSettings withTolerance(double seconds) {
        return new SimulationSettings(spacingM, randomPoints, seed, radiusM, seconds, model, threads, mergeRuns,
                histogramBins, confidenceZ, method);
    }

    /** @return a copy with another penalty model */
    public SimulationSettings withModel(PenaltyModel m) {
        return new SimulationSettings(spacingM, randomPoints, seed, radiusM, toleranceS, m, threads, mergeRuns,
                histogramBins, confidenceZ, method);
    }

    /** @return a copy with {@code n} worker threads (0: one per processor) */
    public SimulationSettings withThreads(int n) {
        return new SimulationSettings(spacingM, randomPoints, seed, radiusM, toleranceS, model, n, mergeRuns,
                histogramBins, confidenceZ, method);
    }

    /** @return a copy that searches equal consecutive blocks once ({@code true}) or every point ({@code false}) */
    public SimulationSettings withMergeRuns(boolean merge) {
        return new SimulationSettings(spacingM, randomPoints, seed, radiusM, toleranceS, model, threads, merge,
                histogramBins, confidenceZ, method);
    }

    /** @return a copy with another detour search method */
    public SimulationSettings withMethod(DetourMethod m) {
        return new SimulationSettings(spacingM, randomPoints, seed, radiusM, toleranceS, model, threads, mergeRuns,
                histogramBins, confidenceZ, m);
    }
}
