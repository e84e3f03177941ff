package org.robustroute.robustness.model;

/**
 * Rating cone index of a soil against moisture (MODELS.md section 5: the NATO Reference Mobility Model's RCI, cone
 * index times remoulding index), as points interpolated linearly and held constant beyond the first and last.
 *
 * @param moisturePct strictly increasing moisture contents, percent
 * @param rciKpa      rating cone index at each, kPa (1 NRMM cone index unit = 1 psi = 6.895 kPa)
 * @param source      where the points come from, for people
 */
public record ConeIndexCurve(double[] moisturePct, double[] rciKpa, String source) {

    public ConeIndexCurve {
        if (moisturePct.length == 0 || moisturePct.length != rciKpa.length) {
            throw new IllegalArgumentException("cone index curve needs equal, non-empty moisture and RCI lists");
        }
        moisturePct = moisturePct.clone();
        rciKpa = rciKpa.clone();
    }

    /** @return the rating cone index at the moisture (percent), kPa */
    public double rciKpa(double w) {
        int n = moisturePct.length;
        if (w <= moisturePct[0]) {
            return rciKpa[0];
        }
        if (w >= moisturePct[n - 1]) {
            return rciKpa[n - 1];
        }
        int hi = 1;
        while (moisturePct[hi] < w) {
            hi++;
        }
        double t = (w - moisturePct[hi - 1]) / (moisturePct[hi] - moisturePct[hi - 1]);
        return rciKpa[hi - 1] + t * (rciKpa[hi] - rciKpa[hi - 1]);
    }
}
