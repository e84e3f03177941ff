package org.robustroute.robustness.index;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;

class RobustnessIndexTest {
    private final List<Factor> factors = List.of(
            new Factor("slope", 0.9, 50.0, 11.6, 3, "grade"),
            new Factor("bearing", 0.4, 50.1, 11.7, 7, "soil"),
            Factor.withoutPlace("exposure", 1.0, "no threat"));

    @Test
    void productMultipliesTheFactors() {
        // 0.9 * 0.4 * 1.0 = 0.36
        RobustnessIndex i = RobustnessIndex.combine(factors,
                new CombinationRule(CombinationMethod.PRODUCT, Map.of(), 1));
        assertThat(i.value()).isCloseTo(0.36, within(1e-12));
    }

    @Test
    void geometricMeanWithEqualWeightsIsTheCubeRootOfTheProduct() {
        // (0.36)^(1/3) = 0.711379
        assertThat(RobustnessIndex.combine(factors).value()).isCloseTo(0.711379, within(1e-6));
    }

    @Test
    void weightedGeometricMeanFollowsTheWeights() {
        // weights slope 2, bearing 1, exposure 1: (0.9^2 * 0.4 * 1)^(1/4) = 0.324^(1/4) = 0.754460
        RobustnessIndex i = RobustnessIndex.combine(factors, new CombinationRule(CombinationMethod.GEOMETRIC_MEAN,
                Map.of("slope", 2.0), 1));
        assertThat(i.value()).isCloseTo(0.754460, within(1e-6));
        // weight 0 leaves the factor out: (0.9 * 1)^(1/2) = 0.948683
        RobustnessIndex j = RobustnessIndex.combine(factors, new CombinationRule(CombinationMethod.GEOMETRIC_MEAN,
                Map.of("bearing", 0.0), 1));
        assertThat(j.value()).isCloseTo(0.948683, within(1e-6));
    }

    @Test
    void minimumTakesTheWeakestFactor() {
        RobustnessIndex i = RobustnessIndex.combine(factors,
                new CombinationRule(CombinationMethod.MINIMUM, Map.of(), 1));
        assertThat(i.value()).isEqualTo(0.4);
        assertThat(i.weakest().name()).isEqualTo("bearing");
        assertThat(i.weakest().edge()).isEqualTo(7);
    }

    @Test
    void aZeroFactorZeroesTheMeanAndProduct() {
        List<Factor> f = List.of(Factor.withoutPlace("slope", 0, "closed"), Factor.withoutPlace("bearing", 1, ""));
        assertThat(RobustnessIndex.combine(f).value()).isZero();
    }

    @Test
    void extraNamedFactorsCanBeAdded() {
        // the roadblock simulation adds "reroute": (0.36 * 0.5)^(1/4) = 0.651356
        RobustnessIndex i = RobustnessIndex.combine(factors).with(Factor.withoutPlace("reroute", 0.5, "sim"));
        assertThat(i.factors()).extracting(Factor::name).containsExactly("slope", "bearing", "exposure", "reroute");
        assertThat(i.value()).isCloseTo(0.651356, within(1e-6));
        // replacing keeps one factor of the name
        RobustnessIndex k = i.with(Factor.withoutPlace("reroute", 1, "sim"));
        assertThat(k.factors()).hasSize(4);
        assertThat(k.value()).isCloseTo(Math.pow(0.36, 0.25), within(1e-12));
        assertThat(k.describe()).contains("reroute").contains("bearing   0.400").contains("edge 7");
    }

    @Test
    void factorsOutsideTheUnitIntervalOrTwiceNamedAreRefused() {
        assertThatThrownBy(() -> Factor.withoutPlace("slope", 1.2, "")).hasMessageContaining("[0, 1]");
        assertThatThrownBy(() -> RobustnessIndex.combine(List.of(Factor.withoutPlace("a", 1, ""),
                Factor.withoutPlace("a", 1, "")))).hasMessage("factor a given twice");
    }
}
