package org.robustroute.robustness.sim;

import java.util.List;

/**
 * Counts of finite penalties in equal bins from 0 to the largest finite penalty, plus the count of cut points.
 *
 * @param binWidth width of a bin, weighting units (seconds); 0 when every finite penalty is 0
 * @param counts   sample points per bin; a penalty equal to the upper edge falls into the last bin
 * @param cut      sample points whose block cuts the route
 */
public record Histogram(double binWidth, int[] counts, int cut) {

    /** @return the histogram of the verdicts' penalties */
    static Histogram of(List<SampleResult> samples, int bins) {
        double max = 0;
        int cut = 0;
        for (SampleResult s : samples) {
            if (s.verdict().cut()) {
                cut++;
            } else {
                max = Math.max(max, s.verdict().penalty());
            }
        }
        int[] counts = new int[bins];
        double width = max / bins;
        for (SampleResult s : samples) {
            if (!s.verdict().cut()) {
                int b = width > 0 ? (int) Math.floor(s.verdict().penalty() / width) : 0;
                counts[Math.min(bins - 1, Math.max(0, b))]++;
            }
        }
        return new Histogram(width, counts, cut);
    }

    /** @return the lower edge of the bin, weighting units */
    public double lowerEdge(int bin) {
        return bin * binWidth;
    }

    /** @return a copy of the counts, so the record stays immutable */
    @Override
    public int[] counts() {
        return counts.clone();
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Histogram h && Double.compare(h.binWidth, binWidth) == 0 && h.cut == cut
                && java.util.Arrays.equals(h.counts, counts);
    }

    @Override
    public int hashCode() {
        return 31 * (31 * Double.hashCode(binWidth) + java.util.Arrays.hashCode(counts)) + cut;
    }

    @Override
    public String toString() {
        return "Histogram[binWidth=" + binWidth + ", counts=" + java.util.Arrays.toString(counts) + ", cut=" + cut
                + "]";
    }
}
