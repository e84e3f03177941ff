package org.robustroute.robustness.model;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;

class FrictionAndSlopeTest {

    @Test
    void climbingLimitIsArctanOfFriction() {
        // dry asphalt mu 0.75: atan(0.75) = 36.870 deg; wet off-road mu 0.40: 21.801 deg; snow 0.15: 8.531 deg
        assertThat(Math.toDegrees(SlopeLimits.climbAngle(0.75))).isCloseTo(36.870, within(1e-3));
        assertThat(Math.toDegrees(SlopeLimits.climbAngle(0.40))).isCloseTo(21.801, within(1e-3));
        assertThat(Math.toDegrees(SlopeLimits.climbAngle(0.15))).isCloseTo(8.531, within(1e-3));
    }

    @Test
    void tippingAngleOfTheRadarTruck() {
        // b = 2.5 m, centre of mass 1.45 m -> h = 2.9 m; atan(2.5 / 2.9) = 40.764 deg
        assertThat(Math.toDegrees(SlopeLimits.tippingAngle(2.5, 1.45))).isCloseTo(40.764, within(1e-3));
    }

    @Test
    void speedFollowsTheCosineLaw() {
        // v = 30 cos(pi/2 * 10/20) = 30 cos(45 deg) = 21.2132 km/h
        double max = Math.toRadians(20);
        assertThat(SlopeSpeed.speed(30, Math.toRadians(10), max)).isCloseTo(21.2132, within(1e-4));
        assertThat(SlopeSpeed.speed(30, Math.toRadians(-10), max)).isCloseTo(21.2132, within(1e-4));
        assertThat(SlopeSpeed.speed(30, 0, max)).isEqualTo(30);
    }

    @Test
    void slopeAtOrBeyondTheLimitIsInfeasible() {
        double max = Math.toRadians(20);
        assertThat(SlopeSpeed.speed(30, max, max)).isZero();
        assertThat(SlopeSpeed.speed(30, Math.toRadians(25), max)).isZero();
        assertThat(SlopeSpeed.speed(30, Math.toRadians(19.99), max)).isGreaterThan(0);
    }

    @Test
    void wetnessThresholdAndContinuousModels() {
        Wetness threshold = new Wetness(Wetness.Model.THRESHOLD, 2, 10);
        assertThat(threshold.wetShare(2)).isZero();
        assertThat(threshold.wetShare(2.1)).isEqualTo(1);
        Wetness cont = new Wetness(Wetness.Model.CONTINUOUS, 2, 10);
        // s = clamp(5 / 10) = 0.5
        assertThat(cont.wetShare(5)).isEqualTo(0.5);
        assertThat(cont.wetShare(30)).isEqualTo(1);
        assertThat(cont.wetShare(0)).isZero();
    }

    @Test
    void frictionMovesFromDryToWet() {
        java.util.Map<FrictionSurface, double[]> m = new java.util.EnumMap<>(FrictionSurface.class);
        for (FrictionSurface s : FrictionSurface.values()) {
            m.put(s, new double[]{0.75, 0.45});
        }
        FrictionTable t = new FrictionTable(m);
        // mu = 0.75 - 0.5 * (0.75 - 0.45) = 0.60
        assertThat(t.mu(FrictionSurface.ASPHALT, 0.5)).isCloseTo(0.60, within(1e-12));
        assertThat(t.mu(FrictionSurface.ASPHALT, 0)).isEqualTo(0.75);
        assertThat(t.mu(FrictionSurface.ASPHALT, 1)).isCloseTo(0.45, within(1e-12));
    }
}
