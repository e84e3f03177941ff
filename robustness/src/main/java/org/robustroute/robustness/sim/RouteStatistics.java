package org.robustroute.robustness.sim;

import java.util.Arrays;
import java.util.List;

/**
 * Summary of a route's roadblock penalties. Mean, variance and maximum are over the finite penalties (a cut has no
 * finite cost; cuts are counted apart); P50 and P90 are nearest-rank percentiles over all points with a cut counted
 * as +Infinity, so a route cut at more than 10 % of its points has P90 = +Infinity. Length shares weight each
 * point by the stretch it stands for.
 *
 * @param points               sample points
 * @param cutPoints            points whose block cuts the route
 * @param mean                 mean finite penalty, seconds (weighting units); 0 when none is finite
 * @param variance             sample variance of the finite penalties (n - 1), seconds squared
 * @param p50                  median penalty over all points, +Infinity when cut
 * @param p90                  90th percentile over all points, +Infinity when cut
 * @param maxFinite            largest finite penalty
 * @param cutShare             share of the route's length where a block cuts the route
 * @param beyondToleranceShare share of the length where the penalty exceeds the tolerance or the route is cut
 * @param reroutability        the re-routability factor of MODELS.md section 9: 1 - beyondToleranceShare
 * @param ciLow                lower end of the confidence interval of the mean (random sampling only, else NaN)
 * @param ciHigh               upper end of that interval (random sampling only, else NaN)
 * @param histogram            penalty histogram
 */
public record RouteStatistics(int points, int cutPoints, double mean, double variance, double p50, double p90,
                              double maxFinite, double cutShare, double beyondToleranceShare, double reroutability,
                              double ciLow, double ciHigh, Histogram histogram) {

    /**
     * @param toleranceS  penalty up to which a block is re-routable, seconds
     * @param confidenceZ normal quantile for the mean's confidence interval, or NaN for none (equidistant points
     *                    are not a random sample, so they get no interval)
     */
    static RouteStatistics of(List<SampleResult> samples, double toleranceS, int bins, double confidenceZ) {
        int n = samples.size();
        double[] all = new double[n];
        double sum = 0;
        int finite = 0;
        int cut = 0;
        double max = 0;
        double totalW = 0;
        double cutW = 0;
        double beyondW = 0;
        for (int i = 0; i < n; i++) {
            BlockVerdict v = samples.get(i).verdict();
            double w = samples.get(i).point().weightM();
            totalW += w;
            all[i] = v.cut() ? Double.POSITIVE_INFINITY : v.penalty();
            if (v.cut()) {
                cut++;
                cutW += w;
            } else {
                finite++;
                sum += v.penalty();
                max = Math.max(max, v.penalty());
            }
            if (!v.within(toleranceS)) {
                beyondW += w;
            }
        }
        double mean = finite > 0 ? sum / finite : 0;
        double ss = 0;
        for (SampleResult s : samples) {
            if (!s.verdict().cut()) {
                double d = s.verdict().penalty() - mean;
                ss += d * d;
            }
        }
        double variance = finite > 1 ? ss / (finite - 1) : 0;
        Arrays.sort(all);
        double cutShare = totalW > 0 ? cutW / totalW : 0;
        double beyond = totalW > 0 ? beyondW / totalW : 0;
        double lo = Double.NaN;
        double hi = Double.NaN;
        if (!Double.isNaN(confidenceZ) && finite > 1) {
            double half = confidenceZ * Math.sqrt(variance / finite);
            lo = mean - half;
            hi = mean + half;
        }
        return new RouteStatistics(n, cut, mean, variance, percentile(all, 0.5), percentile(all, 0.9), max, cutShare,
                beyond, 1 - beyond, lo, hi, Histogram.of(samples, bins));
    }

    /** Nearest rank: the smallest value with at least the share p of the values at or below it. */
    private static double percentile(double[] sorted, double p) {
        if (sorted.length == 0) {
            return 0;
        }
        int rank = (int) Math.ceil(p * sorted.length);
        return sorted[Math.max(0, Math.min(sorted.length - 1, rank - 1))];
    }
}
