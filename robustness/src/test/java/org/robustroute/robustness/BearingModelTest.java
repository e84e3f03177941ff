package org.robustroute.robustness;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;
import org.robustroute.robustness.config.ModelSettings;
import org.robustroute.robustness.config.VehicleLoader;
import org.robustroute.robustness.model.ContactPressure;
import org.robustroute.robustness.model.Soil;
import org.robustroute.robustness.model.SuccessProbability;
import org.robustroute.robustness.model.WheelPressure;

/** The bearing model under the project's default forms (reliability index, MMP, frost depth). */
class BearingModelTest {
    private final ModelSettings settings = TestConfig.settings();
    private final Vehicle truck = VehicleLoader.load(TestConfig.source(), "radar-truck");
    private final Soil black = settings.soils().soil("black-soil");
    private final Weather mild = new Weather("t", 20, 0, 12, 0, 0, null);

    /** @return the smallest moisture (0.01 % steps) at which P falls below the edge threshold */
    static double cutOff(BearingModel m, Soil s, Weather w, double from, double to, double minP) {
        for (double x = from; x <= to; x += 0.01) {
            if (m.assessAt(s, x, w).probability() < minP) {
                return x;
            }
        }
        return Double.NaN;
    }

    @Test
    void blackSoilAtThirtyPercentByHand() {
        // design moisture range 28 .. 32 %: q_f falls throughout, so C_design = q_f(32 %): c = 908.95 - 257.92
        // ln 32 = 15.06 kPa, phi = 28.38 deg -> Nc 32.29, Ngamma 15.7; B = 0.37 m: 15.06 * 32.29 + 0.5 * 0.37 * 18
        // * 15.7 = 542.7 kPa against the MMP 1119.25 kPa: beta = ln(542.7 / 1119.25) / sqrt(ln 1.09) = -2.466
        BearingAssessment a = new BearingModel(settings, truck).assessAt(black, 30, mild);
        assertThat(a.pressureKpa()).isCloseTo(1119.25, within(0.01));
        assertThat(a.designQfKpa()).isCloseTo(542.7, within(0.1));
        assertThat(a.designQfKpa()).isCloseTo(new BearingModel(settings, truck).qf(black, 32), within(1e-9));
        assertThat(a.probability()).isCloseTo(SuccessProbability.phi(Math.log(542.7 / 1119.25)
                / Math.sqrt(Math.log(1.09))), within(1e-4));
        assertThat(a.probability()).isCloseTo(0.0068, within(0.0002));
    }

    @Test
    void capacityOfThreeTimesTheDemandGivesAtLeast99Percent() {
        // beta = ln 3 / sqrt(ln 1.09) = 3.742 -> P = 0.99991 whatever the soil or pressure; at 2x P = 0.9908
        for (Soil s : settings.soils().soils().values()) {
            for (double w = 0; w <= 45; w += 0.5) {
                for (double p = 30; p <= 3000; p *= 1.3) {
                    BearingAssessment a = new BearingModel(settings, new ContactPressure(p, 0.37)).assessAt(s, w, mild);
                    if (a.designQfKpa() >= 3 * p) {
                        assertThat(a.probability()).as("%s w %s p %s", s.name(), w, p).isGreaterThanOrEqualTo(0.99);
                    }
                    if (a.designQfKpa() >= 2 * p) {
                        assertThat(a.probability()).isGreaterThanOrEqualTo(0.99);
                    }
                }
            }
        }
        // the miscalibrations are gone: 18x and 50x the demand are practically certain
        BearingModel m = new BearingModel(settings, truck);
        assertThat(SuccessProbability.lognormal(18, 1, 0.3)).isGreaterThan(0.999999);
        assertThat(m.assessAt(black, 2, mild).probability()).isEqualTo(1.0);
    }

    @Test
    void designCapacityEqualToTheDemandGivesOneHalf() {
        assertThat(SuccessProbability.lognormal(400, 400, 0.3)).isCloseTo(0.5, within(1e-7));
        assertThat(SuccessProbability.lognormal(300, 400, 0.3)).isLessThan(0.5);
    }

    @Test
    void defaultTruckLosesBlackSoilBetween28And36Percent() {
        // the weighting closes an edge below edges.min_success_probability (0.05): at 29.45 % moisture
        BearingModel m = new BearingModel(settings, truck);
        double cut = cutOff(m, black, mild, 20, 40, settings.minEdgeProbability());
        assertThat(cut).isBetween(28.0, 36.0);
        assertThat(cut).isCloseTo(29.45, within(0.02));
        assertThat(m.assessAt(black, 36, mild).probability()).isLessThan(1e-9);
    }

    @Test
    void moreRainNeverRaisesTheProbabilityOnBlackSoilAboveItsCohesionPeak() {
        // c(w) peaks at 12 %; from there q_f falls and with it the design q_f over w +- 2 %
        BearingModel m = new BearingModel(settings, truck);
        for (double w0 = 12; w0 <= 40; w0 += 1) {
            double prev = 2;
            for (double rain = 0; rain <= 80; rain += 0.5) {
                double p = m.assess(black, new Weather("t", w0, rain, 12, 0, 0, null)).probability();
                assertThat(p).as("w0 %s rain %s", w0, rain).isLessThanOrEqualTo(prev);
                prev = p;
            }
        }
    }

    @Test
    void rainIsCappedAtSaturationAndSnowAddsNoMoisture() {
        BearingModel m = new BearingModel(settings, truck);
        // w_sat = 100 (1000 / 1300 - 1 / 2.65) = 39.19 %; after-rain: 26 + 11.54 = 37.54 %, 40 mm would be 56.8 %
        assertThat(m.saturationPct(black)).isCloseTo(39.19, within(0.01));
        assertThat(m.moisture(black, new Weather("r", 26, 15, 12, 0, 0, null))).isCloseTo(37.54, within(0.01));
        assertThat(m.moisture(black, new Weather("r", 26, 40, 12, 0, 0, null))).isCloseTo(39.19, within(0.01));
        // the same 15 mm at -3 C falls as snow
        assertThat(m.moisture(black, new Weather("s", 26, 15, -3, 0, 0, null))).isEqualTo(26);
    }

    @Test
    void heavierVehicleOnTheSameTyresNeverGetsAHigherBearingProbabilityUnderMmp() {
        // MMP grows as sqrt(W) with the membrane deflection: a 30 t truck is stopped at a lower moisture than 7.5 t
        Soil s = black;
        double cutLight = cutOff(new BearingModel(settings, withMass(7500)), s, mild, 15, 40, 0.5);
        double cutHeavy = cutOff(new BearingModel(settings, withMass(30000)), s, mild, 15, 40, 0.5);
        assertThat(cutHeavy).isLessThan(cutLight - 0.5);
        for (double w = 20; w <= 36; w += 0.5) {
            double prev = 2;
            for (double mass = 3000; mass <= 40000; mass += 500) {
                double p = new BearingModel(settings, withMass(mass)).assessAt(s, w, mild).probability();
                assertThat(p).as("w %s mass %s kg", w, mass).isLessThanOrEqualTo(prev);
                prev = p;
            }
        }
    }

    /** The radar truck with another mass spread evenly over its axles, same tyres. */
    private Vehicle withMass(double mass) {
        return new Vehicle(truck.name(), truck.kind(), mass, new double[]{mass / 3, mass / 3, mass / 3},
                truck.wheelsPerAxle(), truck.tyreRadiusM(), truck.tyreWidthM(), truck.tyrePressureKpa(),
                truck.trackContactLengthM(), truck.trackBeltWidthM(), truck.pressureModel(), truck.widthM(),
                truck.trackWidthM(), truck.heightM(), truck.comHeightM(), truck.lengthM(), truck.topSpeedKmh(),
                truck.offRoadSpeedKmh(), truck.landClassFactors(), truck.tyreDeflectionM(),
                truck.roadWheelsPerTrack(), truck.trackPitchM(), truck.roadWheelDiameterM(),
                truck.vehicleConeIndexKpa(), truck.roadRules());
    }

    @Test
    void heavierTrackedVehicleNeverGetsAHigherBearingProbability() {
        for (double w = 26; w <= 36; w += 0.25) {
            double prev = 2;
            for (double mass = 5000; mass <= 80000; mass += 1000) {
                ContactPressure c = WheelPressure.mmpTracked(mass * Vehicle.G / 1000, 5, 0.38, 0.152, 0.61, 1.26);
                double p = new BearingModel(settings, c).assessAt(black, w, mild).probability();
                assertThat(p).isLessThanOrEqualTo(prev);
                prev = p;
            }
        }
    }

    @Test
    void pcaPressureIsTheTyrePressureWhateverTheLoad() {
        // PCA: p = P / (n * 0.8712 L * 0.6 L) = P_t: the load only widens the print (B grows as sqrt(load)). This is
        // why PCA is an option and not the default: it is load-blind.
        ContactPressure light = WheelPressure.pca(3000 * Vehicle.G, 2, 350);
        ContactPressure heavy = WheelPressure.pca(9000 * Vehicle.G, 2, 350);
        assertThat(light.pressureKpa()).isCloseTo(heavy.pressureKpa(), within(1e-9));
        assertThat(light.pressureKpa()).isCloseTo(350, within(0.02));
        assertThat(heavy.widthM()).isCloseTo(light.widthM() * Math.sqrt(3), within(1e-9));
    }

    @Test
    void frostDeeperThanTheBearingDepthCarriesEvenSaturatedGround() {
        BearingModel m = new BearingModel(settings, truck);
        Weather frozen = new Weather("f", 25, 0, -8, 10, 0, null);
        // F = 10 days * 8 C = 80 C days: z = 4 cm * sqrt(80) = 35.8 cm, deeper than the 0.3 m bearing depth
        assertThat(m.frostDepthM(black, frozen)).isCloseTo(0.3578, within(1e-4));
        // saturated (39 %) black soil has no cohesion left (q_f 48 kPa) and stayed closed under the study's factor;
        // frozen it carries with the 3000 kPa frozen strength: P = Phi(ln(3000 / 1119.25) / 0.29356) = 0.99961
        BearingAssessment f = m.assessAt(black, 39, frozen);
        assertThat(f.frozen()).isTrue();
        assertThat(f.probability()).isCloseTo(0.99961, within(1e-5));
        assertThat(m.assessAt(black, 39, mild).probability()).isLessThan(1e-9);
    }

    @Test
    void shallowFrostDoesNotHelpAndAThawWeakens() {
        BearingModel m = new BearingModel(settings, truck);
        // 3 days at -2 C: F = 6, z = 9.8 cm, above the bearing depth: the wheel load reaches the unfrozen soil
        Weather shallow = new Weather("s", 25, 0, -2, 3, 0, null);
        BearingAssessment a = m.assessAt(black, 27, shallow);
        assertThat(a.frozen()).isFalse();
        assertThat(a.probability()).isEqualTo(m.assessAt(black, 27, mild).probability());
        // thaw: +3 C with a freezing index of 80 C days left in the ground halves q_f
        Weather thaw = new Weather("t", 25, 0, 3, 0, 0, null, 80);
        BearingAssessment t = m.assessAt(black, 27, thaw);
        assertThat(t.thawing()).isTrue();
        assertThat(t.designQfKpa()).isCloseTo(0.5 * m.assessAt(black, 27, mild).designQfKpa(), within(1e-6));
        assertThat(t.probability()).isLessThan(m.assessAt(black, 27, mild).probability());
    }

    @Test
    void gypseousSoilIsStrongestInTheMiddleOfItsMoistureRange() {
        // a soil weak when too dry and when too wet: P rises to the 12 % peak and falls after it
        BearingModel m = new BearingModel(settings, truck);
        Soil g = settings.soils().soil("gypseous-soil");
        double peak = m.assessAt(g, 12, mild).probability();
        assertThat(m.assessAt(g, 3, mild).probability()).isLessThan(peak / 100);
        assertThat(m.assessAt(g, 25, mild).probability()).isLessThan(peak / 100);
        // the lighter tracked carrier (MMP 131 kPa) is carried at the peak
        BearingModel tracked = new BearingModel(settings, VehicleLoader.load(TestConfig.source(), "tracked-carrier"));
        assertThat(tracked.assessAt(g, 12, mild).probability()).isGreaterThan(0.99);
    }

    @Test
    void coneIndexCriterionComparesTheRatingConeIndexWithTheVehicleConeIndex() {
        BearingModel m = new BearingModel(settings, truck, org.robustroute.robustness.model.BearingCriterion.CONE_INDEX);
        // black soil at 30 %: design RCI = RCI(32 %) = 380 - 0.5 * 190 = 285 kPa against the truck's VCI1 310 kPa:
        // P = Phi(ln(285 / 310) / sqrt(ln 1.09)) = Phi(-0.2863) = 0.3873
        BearingAssessment a = m.assessAt(black, 30, mild);
        assertThat(a.coneIndex()).isTrue();
        assertThat(a.designQfKpa()).isCloseTo(285, within(1e-9));
        assertThat(a.pressureKpa()).isEqualTo(310);
        assertThat(a.probability()).isCloseTo(0.3873, within(1e-4));
        assertThat(a.reason()).contains("design RCI 285 kPa").contains("vs VCI 310 kPa");
        // the edge closes where RCI(w + 2) falls to 310 exp(-1.645 * 0.29356) = 191.6 kPa: w = 31.97 %
        assertThat(cutOff(m, black, mild, 20, 40, settings.minEdgeProbability())).isCloseTo(31.97, within(0.02));
        // the lighter tracked carrier (VCI1 180 kPa) goes on to wetter ground
        BearingModel t = new BearingModel(settings, VehicleLoader.load(TestConfig.source(), "tracked-carrier"),
                org.robustroute.robustness.model.BearingCriterion.CONE_INDEX);
        assertThat(cutOff(t, black, mild, 20, 40, settings.minEdgeProbability())).isGreaterThan(34);
    }

    @Test
    void redSoilCarriesLongerThanBlackSoil() {
        BearingModel m = new BearingModel(settings, truck);
        Soil red = settings.soils().soil("red-soil");
        double minP = settings.minEdgeProbability();
        assertThat(cutOff(m, red, mild, 20, 60, minP)).isGreaterThan(cutOff(m, black, mild, 20, 60, minP));
    }
}
