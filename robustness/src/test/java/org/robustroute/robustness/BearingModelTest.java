package org.robustroute.robustness;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;
import org.robustroute.robustness.config.ModelSettings;
import org.robustroute.robustness.config.VehicleLoader;
import org.robustroute.robustness.model.ContactPressure;
import org.robustroute.robustness.model.Soil;
import org.robustroute.robustness.model.WheelPressure;

class BearingModelTest {
    private final ModelSettings settings = TestConfig.settings();
    private final Vehicle truck = VehicleLoader.load(TestConfig.source(), "radar-truck");
    private final Soil black = settings.soils().soil("black-soil");
    private final Weather mild = new Weather("t", 20, 0, 12, 0, 0, null);

    /** @return the smallest moisture (0.01 % steps) at which the soil stops carrying */
    private static double cutOff(BearingModel m, Soil s, Weather w, double from, double to) {
        for (double x = from; x <= to; x += 0.01) {
            if (m.assessAt(s, x, w).probability() == 0) {
                return x;
            }
        }
        return Double.NaN;
    }

    @Test
    void blackSoilAtThirtyPercentByHand() {
        // w = 30: c = 31.713 kPa, phi = 28.608 deg -> Nc = 33.18, Ngamma = 16.07 (BearingCapacity formulas);
        // B = 0.19135 m: q_f = 31.713 * 33.18 + 0.5 * 0.19135 * 18 * 16.07 = 1052.2 + 27.7 = 1079.9 kPa
        BearingAssessment a = new BearingModel(settings, truck).assessAt(black, 30, mild);
        assertThat(a.qfKpa()).isCloseTo(1079.9, within(0.5));
        assertThat(a.pressureKpa()).isCloseTo(401.73, within(0.01));
        // sigma = |q_f(28 %) - q_f(30 %)| (the largest of the +-2 % changes): q_f(28) = 1709.2 -> 629.3 kPa
        assertThat(a.sigmaKpa()).isCloseTo(629.3, within(0.5));
        // P = erf((1079.9 - 401.7) / (629.3 sqrt 2)) = erf(0.7620) = 0.7188
        assertThat(a.probability()).isCloseTo(0.7188, within(0.002));
    }

    @Test
    void defaultTruckLosesBlackSoilBetween28And36Percent() {
        BearingModel m = new BearingModel(settings, truck);
        assertThat(m.assessAt(black, 28, mild).probability()).isGreaterThan(0.5);
        assertThat(m.assessAt(black, 36, mild).probability()).isZero();
        double cut = cutOff(m, black, mild, 20, 40);
        // q_f falls to the 401.7 kPa wheel pressure at about 32.5 % (c = 11.4 kPa)
        assertThat(cut).isBetween(28.0, 36.0);
        assertThat(cut).isCloseTo(32.46, within(0.1));
    }

    @Test
    void moreRainNeverOpensBlackOrRedSoil() {
        // "open" as the weighting decides it: P at least edges.min_success_probability
        BearingModel m = new BearingModel(settings, truck);
        double minP = settings.minEdgeProbability();
        for (String name : new String[]{"black-soil", "red-soil"}) {
            Soil s = settings.soils().soil(name);
            for (double w0 = 0; w0 <= 60; w0 += 1) {
                boolean wasOpen = true;
                for (double rain = 0; rain <= 80; rain += 0.5) {
                    boolean open = m.assess(s, new Weather("t", w0, rain, 12, 0, 0, null)).probability() >= minP;
                    assertThat(open && !wasOpen).as("%s w0 %s rain %s opens", name, w0, rain).isFalse();
                    wasOpen = open;
                }
            }
        }
    }

    @Test
    void moreRainNeverRaisesBlackSoilCapacityAboveItsWettestPeak() {
        // c(w) rises up to 12 % and falls after it; phi falls throughout: from 12 % on q_f only falls
        BearingModel m = new BearingModel(settings, truck);
        double prev = Double.MAX_VALUE;
        for (double w = 12; w <= 60; w += 0.1) {
            double q = m.qf(black, w, 12, 0);
            assertThat(q).isLessThanOrEqualTo(prev);
            prev = q;
        }
    }

    @Test
    void rainOpensGypseousSoilOnlyWhileItIsTooDry() {
        // the gypseous soil fails when too dry: a little rain may open it, as the study describes; past its
        // strongest moisture (12 %) more rain never opens it
        BearingModel m = new BearingModel(settings, truck);
        Soil g = settings.soils().soil("gypseous-soil");
        double minP = settings.minEdgeProbability();
        for (double w0 = 12; w0 <= 40; w0 += 1) {
            boolean wasOpen = true;
            for (double rain = 0; rain <= 40; rain += 0.5) {
                boolean open = m.assess(g, new Weather("t", w0, rain, 12, 0, 0, null)).probability() >= minP;
                assertThat(open && !wasOpen).isFalse();
                wasOpen = open;
            }
        }
        assertThat(m.assess(g, new Weather("t", 2, 0, 12, 0, 0, null)).probability()).isZero();
        assertThat(m.assess(g, new Weather("t", 2, 10, 12, 0, 0, null)).probability()).isGreaterThan(minP);
    }

    @Test
    void heavierVehicleNeverGetsAHigherBearingProbabilityWithMellgrenPressure() {
        for (double w = 20; w <= 36; w += 0.5) {
            double prev = 2;
            for (double axleKg = 1000; axleKg <= 15000; axleKg += 250) {
                ContactPressure c = WheelPressure.mellgren(axleKg * Vehicle.G / 2, 0.55, 0.37);
                double p = new BearingModel(settings, c).assessAt(black, w, mild).probability();
                assertThat(p).as("w %s axle %s kg", w, axleKg).isLessThanOrEqualTo(prev);
                prev = p;
            }
        }
    }

    @Test
    void heavierTrackedVehicleNeverGetsAHigherBearingProbability() {
        for (double w = 28; w <= 36; w += 0.25) {
            double prev = 2;
            for (double mass = 5000; mass <= 80000; mass += 1000) {
                ContactPressure c = WheelPressure.tracked(mass * Vehicle.G, 2.67, 0.38);
                double p = new BearingModel(settings, c).assessAt(black, w, mild).probability();
                assertThat(p).isLessThanOrEqualTo(prev);
                prev = p;
            }
        }
    }

    @Test
    void pcaPressureDependsOnTyrePressureNotLoad() {
        // PCA: p = P / (n h b) with h b = 0.6 * 0.8712^2 A / 0.5227 = 0.87123 A and A = P / (n P_t):
        // p = P_t / 0.87123 whatever the load; a heavier axle only widens the contact (B grows as sqrt(load)),
        // which raises the 0.5 B gamma Ngamma term. Heavier at the same tyre pressure therefore never LOWERS the
        // PCA pressure - documented, and the reason the monotonicity above is pinned for Mellgren and tracks.
        ContactPressure light = WheelPressure.pca(3000 * Vehicle.G, 2, 350);
        ContactPressure heavy = WheelPressure.pca(9000 * Vehicle.G, 2, 350);
        assertThat(light.pressureKpa()).isCloseTo(heavy.pressureKpa(), within(1e-9));
        assertThat(heavy.widthM()).isCloseTo(light.widthM() * Math.sqrt(3), within(1e-9));
        // higher tyre pressure: higher ground pressure, lower P
        double pLow = new BearingModel(settings, WheelPressure.pca(5000 * Vehicle.G, 2, 250))
                .assessAt(black, 32, mild).probability();
        double pHigh = new BearingModel(settings, WheelPressure.pca(5000 * Vehicle.G, 2, 450))
                .assessAt(black, 32, mild).probability();
        assertThat(pHigh).isLessThan(pLow);
    }

    @Test
    void frostMultipliesCohesion() {
        BearingModel m = new BearingModel(settings, truck);
        Weather frozen = new Weather("f", 40, 0, -8, 10, 0, null);
        Weather cold = new Weather("c", 33, 0, -8, 1, 0, null);
        // unfrozen at 33 %: c = 908.95 - 257.92 ln 33 = 7.13 kPa -> q_f 257 kPa < 401.7: fails
        assertThat(m.assessAt(black, 33, mild).probability()).isZero();
        // one day below zero is not yet frozen ground (3 days needed)
        assertThat(m.assessAt(black, 33, cold).frozen()).isFalse();
        // frozen: c = 10 * 7.13 = 71.3 kPa -> q_f about 2400 kPa: carries (sigma is large this close to the
        // unfrozen cut-off, so P stays modest)
        BearingAssessment f = m.assessAt(black, 33, frozen);
        assertThat(f.frozen()).isTrue();
        assertThat(f.cohesionKpa()).isCloseTo(71.3, within(0.1));
        assertThat(f.qfKpa()).isGreaterThan(2000);
        assertThat(f.probability()).isGreaterThan(0.2);
        // the frozen preset's 25 %: c = 10 * 78.7 kPa, far above the wheel pressure
        assertThat(m.assessAt(black, 25, frozen).probability()).isGreaterThan(0.99);
    }

    @Test
    void gypseousSoilFailsWhenTooDryAndWhenTooWet() {
        BearingModel m = new BearingModel(settings, truck);
        Soil g = settings.soils().soil("gypseous-soil");
        assertThat(m.assessAt(g, 3, mild).probability()).isZero();
        assertThat(m.assessAt(g, 12, mild).probability()).isGreaterThan(0.5);
        assertThat(m.assessAt(g, 25, mild).probability()).isZero();
    }

    @Test
    void redSoilCarriesLongerThanBlackSoil() {
        BearingModel m = new BearingModel(settings, truck);
        Soil red = settings.soils().soil("red-soil");
        assertThat(cutOff(m, red, mild, 20, 60)).isGreaterThan(cutOff(m, black, mild, 20, 60));
    }
}
