package org.robustroute.robustness.sim;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class RouteStatisticsTest {

    private static List<SampleResult> samples(double... penalties) {
        List<SampleResult> out = new ArrayList<>();
        for (int i = 0; i < penalties.length; i++) {
            double p = penalties[i];
            boolean cut = p == Double.POSITIVE_INFINITY;
            SamplePoint pt = new SamplePoint(i, 0, 0, i * 10 + 5, i * 10, i * 10 + 10, 10);
            out.add(new SampleResult(pt, new BlockVerdict(new int[0], true, p, cut, 0, null, 0)));
        }
        return out;
    }

    @Test
    void summaryOfKnownPenalties() {
        double inf = Double.POSITIVE_INFINITY;
        // ten points: eight finite, two cut
        RouteStatistics s = RouteStatistics.of(samples(0, 10, 20, 30, 40, 50, 60, 1000, inf, inf), 45, 4,
                Double.NaN);
        assertThat(s.points()).isEqualTo(10);
        assertThat(s.cutPoints()).isEqualTo(2);
        assertThat(s.mean()).isCloseTo(1210 / 8.0, within(1e-9));
        double m = 1210 / 8.0;
        double ss = 0;
        for (double v : new double[]{0, 10, 20, 30, 40, 50, 60, 1000}) {
            ss += (v - m) * (v - m);
        }
        assertThat(s.variance()).isCloseTo(ss / 7, within(1e-9));
        assertThat(s.p50()).isEqualTo(40);
        assertThat(s.p90()).isEqualTo(inf);
        assertThat(s.maxFinite()).isEqualTo(1000);
        assertThat(s.cutShare()).isCloseTo(0.2, within(1e-12));
        // beyond 45 s: 50, 60, 1000 and the two cuts
        assertThat(s.beyondToleranceShare()).isCloseTo(0.5, within(1e-12));
        assertThat(s.reroutability()).isCloseTo(0.5, within(1e-12));
        assertThat(s.histogram().binWidth()).isEqualTo(250);
        assertThat(s.histogram().counts()).containsExactly(7, 0, 0, 1);
        assertThat(s.histogram().cut()).isEqualTo(2);
        assertThat(s.ciLow()).isNaN();
    }

    @Test
    void allZeroPenaltiesGiveOneFullBinAndFullReroutability() {
        RouteStatistics s = RouteStatistics.of(samples(0, 0, 0), 900, 5, 1.96);
        assertThat(s.histogram().counts()).containsExactly(3, 0, 0, 0, 0);
        assertThat(s.reroutability()).isEqualTo(1.0);
        assertThat(s.ciLow()).isEqualTo(0.0);
        assertThat(s.ciHigh()).isEqualTo(0.0);
    }
}
