package org.robustroute.robustness.model;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;

class SoilModelsTest {

    @Test
    void wheelPressureByPcaOfTheRadarTruckAxleIsTheTyrePressure() {
        // axle 5000 kg * 9.80665 = 49033 N over 2 tyres at 350 kPa: A = 49033 / 700000 = 0.070048 m2,
        // L = sqrt(A / 0.5227) = 0.36607 m, b = 0.6 L = 0.21964 m (not the study's 0.6 h = 0.19135 m),
        // p = P / (2 * 0.8712 L * 0.6 L) = 349.99 kPa: the tyre pressure up to the rounding of 0.5227
        ContactPressure p = WheelPressure.pca(5000 * 9.80665, 2, 350);
        assertThat(p.widthM()).isCloseTo(0.21964, within(1e-5));
        assertThat(p.pressureKpa()).isCloseTo(349.99, within(0.01));
    }

    @Test
    void meanMaximumPressureOfTheRadarTruckByLarminie() {
        // W = 147.10 kN on 6 wheels of b 0.37 m, d 1.1 m; membrane deflection 24517 N / (pi * 350 kPa *
        // sqrt(0.37 * 1.1)) = 34.95 mm; MMP = 3.90 * 147.10 / (6 * 0.37^0.85 * 1.1^1.15 * sqrt(0.03495 / 1.1))
        // = 573.69 / (6 * 0.42948 * 1.11578 * 0.17825) = 1119.25 kPa
        double delta = WheelPressure.membraneDeflectionM(15000 * 9.80665 / 6, 350, 0.37, 1.1);
        assertThat(delta).isCloseTo(0.03495, within(1e-5));
        ContactPressure p = WheelPressure.mmpWheeled(15000 * 9.80665 / 1000, 6, 0.37, 1.1, delta, 3.90);
        assertThat(p.pressureKpa()).isCloseTo(1119.25, within(0.01));
        assertThat(p.widthM()).isEqualTo(0.37);
    }

    @Test
    void meanMaximumPressureOfATrackByRowland() {
        // 12300 kg: W = 120.62 kN; 1.26 W / (2 * 5 * 0.38 * sqrt(0.152 * 0.61)) = 151.98 / 1.1571 = 131.35 kPa
        ContactPressure p = WheelPressure.mmpTracked(12300 * 9.80665 / 1000, 5, 0.38, 0.152, 0.61, 1.26);
        assertThat(p.pressureKpa()).isCloseTo(131.35, within(0.01));
        assertThat(p.widthM()).isEqualTo(0.38);
    }

    @Test
    void wheelPressureByMellgren() {
        // wheel load 24517 N / (0.55 m * 0.37 m) = 120.47 kPa, contact width = tyre width
        ContactPressure p = WheelPressure.mellgren(5000 * 9.80665 / 2, 0.55, 0.37);
        assertThat(p.pressureKpa()).isCloseTo(120.47, within(0.01));
        assertThat(p.widthM()).isEqualTo(0.37);
    }

    @Test
    void trackedNominalGroundPressure() {
        // 12300 kg * 9.80665 = 120622 N over 2 * 2.67 m * 0.38 m = 2.0292 m2 -> 59.44 kPa
        assertThat(WheelPressure.tracked(12300 * 9.80665, 2.67, 0.38).pressureKpa()).isCloseTo(59.44, within(0.01));
    }

    @Test
    void bearingFactorsAtZeroAndThirtyDegrees() {
        // phi = 0: Nq = exp(0) / (2 cos^2 45) = 1, Nc = 5.14, Ngamma = 0
        assertThat(BearingCapacity.nq(0)).isCloseTo(1, within(1e-12));
        assertThat(BearingCapacity.nc(0)).isEqualTo(5.14);
        assertThat(BearingCapacity.ngamma(0)).isCloseTo(0, within(1e-12));
        // phi = 30: Nq = exp(2 pi (0.75 - 1/12) tan 30) / (2 cos^2 60) = exp(2.41840) / 0.5 = 22.456
        // Nc = 21.456 / tan 30 = 37.162; Ngamma = 2 * 23.456 * 0.57735 / (1 + 0.4 sin 120) = 20.116
        assertThat(BearingCapacity.nq(30)).isCloseTo(22.456, within(1e-3));
        assertThat(BearingCapacity.nc(30)).isCloseTo(37.162, within(1e-3));
        assertThat(BearingCapacity.ngamma(30)).isCloseTo(20.116, within(1e-3));
    }

    @Test
    void terzaghiOlooCapacity() {
        // c = 10 kPa, phi = 30, B = 0.2 m, gamma = 18: q_f = 10 * 37.162 + 0.5 * 0.2 * 18 * 20.116 = 407.83 kPa
        assertThat(BearingCapacity.qf(10, 30, 0.2, 18)).isCloseTo(407.83, within(0.01));
        // purely cohesive clay: q_f = 5.14 c
        assertThat(BearingCapacity.qf(20, 0, 0.3, 18)).isCloseTo(102.8, within(1e-9));
    }

    @Test
    void sinkageIsZeroWhenTheSurfaceCarries() {
        assertThat(BearingCapacity.sinkageM(100, 10, 30, 0.2, 18)).isZero();
        // p = 500: D = (500 - 407.83) / (18 * 22.456) = 0.2280 m
        assertThat(BearingCapacity.sinkageM(500, 10, 30, 0.2, 18)).isCloseTo(0.2280, within(1e-4));
    }

    @Test
    void blackSoilOfDong() {
        DongBlackSoil s = new DongBlackSoil("black", 18, 1300);
        // w = 30: phi = 34.35 exp(-30/8.69) + 27.52 = 28.608 deg; c = -257.92 ln 30 + 908.95 = 31.713 kPa
        assertThat(s.phiDeg(30)).isCloseTo(28.608, within(1e-3));
        assertThat(s.cohesionKpa(30)).isCloseTo(31.713, within(1e-3));
        // w = 10 (dry branch): c = 18.47 * 10 - 20.85 = 163.85 kPa
        assertThat(s.cohesionKpa(10)).isCloseTo(163.85, within(1e-9));
        // w = 40: -257.92 ln 40 + 908.95 = -42.5 -> clamped at 0
        assertThat(s.cohesionKpa(40)).isZero();
        assertThat(s.cohesionKpa(1)).isZero();
    }

    @Test
    void tableSoilInterpolatesLinearlyAndHoldsItsEnds() {
        TableSoil s = new TableSoil("t", new double[]{10, 20}, new double[]{100, 50}, new double[]{30, 20}, 18, 1300);
        // halfway: c = 75, phi = 25; a quarter: c = 87.5
        assertThat(s.cohesionKpa(15)).isCloseTo(75, within(1e-12));
        assertThat(s.phiDeg(15)).isCloseTo(25, within(1e-12));
        assertThat(s.cohesionKpa(12.5)).isCloseTo(87.5, within(1e-12));
        assertThat(s.cohesionKpa(5)).isEqualTo(100);
        assertThat(s.cohesionKpa(40)).isEqualTo(50);
        assertThat(s.cohesionKpa(20)).isEqualTo(50);
    }

    @Test
    void rainRaisesTheTopLayerMoisture() {
        // 15 mm on a 0.1 m layer of dry density 1300: 100 * 0.015 * 1000 / (0.1 * 1300) = 11.538 %
        assertThat(SoilMoisture.rise(15, 0.1, 1300)).isCloseTo(11.538, within(1e-3));
        double wsat = new SoilProperties(0.3, 2.65, 4).saturationPct(1300);
        // w_sat = 100 (1000 / 1300 - 1 / 2.65) = 39.187 %
        assertThat(wsat).isCloseTo(39.187, within(1e-3));
        assertThat(SoilMoisture.moisture(26, 15, 0.1, 1300, wsat)).isCloseTo(37.538, within(1e-3));
        // 30 mm on 26 %: 26 + 23.1 = 49.1 % would be wetter than the pores hold
        assertThat(SoilMoisture.moisture(26, 30, 0.1, 1300, wsat)).isEqualTo(wsat);
    }

    @Test
    void goldFormulaForTheRadarTruck() {
        // h = sqrt(15000 / 3.5) = 65.47 cm; 70 cm carries 3.5 * 4900 = 17150 kg
        assertThat(GoldIce.requiredThicknessCm(15000, 3.5)).isCloseTo(65.465, within(1e-3));
        assertThat(GoldIce.capacityKg(70, 3.5)).isCloseTo(17150, within(1e-9));
    }
}
