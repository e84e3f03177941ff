package org.robustroute.robustness.model;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;

class SuccessProbabilityTest {

    @Test
    void erfMatchesTabulatedValues() {
        // erf(1) = 0.8427007929, erf(0.5) = 0.5204998778, erf(-1) = -erf(1)
        assertThat(SuccessProbability.erf(1)).isCloseTo(0.8427007929, within(1e-7));
        assertThat(SuccessProbability.erf(0.5)).isCloseTo(0.5204998778, within(1e-7));
        assertThat(SuccessProbability.erf(-1)).isCloseTo(-0.8427007929, within(1e-7));
        assertThat(SuccessProbability.erf(0)).isCloseTo(0, within(1e-7));
    }

    @Test
    void marginOfOneSigmaGivesTheOneSigmaShare() {
        // P = erf(m / (sigma sqrt 2)): m = sigma -> erf(0.7071) = 0.6826894921 (68.3 %), m = 2 sigma -> 0.9544997
        assertThat(SuccessProbability.of(1, 1)).isCloseTo(0.6826894921, within(1e-7));
        assertThat(SuccessProbability.of(4, 2)).isCloseTo(0.9544997361, within(1e-7));
    }

    @Test
    void noMarginMeansCertainFailure() {
        assertThat(SuccessProbability.of(0, 1)).isZero();
        assertThat(SuccessProbability.of(-3, 1)).isZero();
        assertThat(SuccessProbability.of(Double.NaN, 1)).isZero();
    }

    @Test
    void probabilityGrowsWithTheMargin() {
        double prev = 0;
        for (double m = 0; m < 6; m += 0.01) {
            double p = SuccessProbability.of(m, 1);
            assertThat(p).isGreaterThanOrEqualTo(prev).isLessThanOrEqualTo(1);
            prev = p;
        }
        assertThat(SuccessProbability.of(Double.POSITIVE_INFINITY, 1)).isEqualTo(1);
    }
}
