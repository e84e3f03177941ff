package org.robustroute.robustness;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.graph.ConfigSource;
import org.robustroute.robustness.config.ModelSettings;
import org.robustroute.robustness.config.VehicleLoader;
import org.robustroute.robustness.model.FrictionSurface;
import org.robustroute.robustness.model.GoldIce;
import org.robustroute.robustness.model.ProbabilityForm;
import org.robustroute.robustness.model.SlopeLimits;
import org.robustroute.robustness.model.Soil;

/**
 * The study's reference figures with the study's forms selected in config ({@code probability_form: study},
 * {@code frost.form: study}, {@code pressure_model: pca}): Table 4.1, the black-soil cut-off and Gold's 65.5 cm.
 */
class StudyReferenceTest {

    @Test
    void blackSoilCutOffBetween28And36PercentWithTheStudysForms(@TempDir Path dir) {
        ConfigSource cs = TestConfig.studyForms(dir);
        ModelSettings s = ModelSettings.load(cs);
        assertThat(s.probabilityForm()).isEqualTo(ProbabilityForm.STUDY);
        Vehicle truck = VehicleLoader.load(cs, "radar-truck");
        BearingModel m = new BearingModel(s, truck);
        Soil black = s.soils().soil("black-soil");
        Weather mild = new Weather("t", 20, 0, 12, 0, 0, null);
        // corrected PCA: the tyre's 350 kPa over b = 0.6 L = 0.2196 m. At 30 %: c = 31.713 kPa, phi 28.608 deg ->
        // q_f = 31.713 * 33.18 + 0.5 * 0.2196 * 18 * 16.07 = 1084.0 kPa; sigma = |q_f(28) - q_f(30)| = 629.5 kPa;
        // P = erf((1084.0 - 350.0) / (629.5 sqrt 2)) = 0.7564
        BearingAssessment a = m.assessAt(black, 30, mild);
        assertThat(a.pressureKpa()).isCloseTo(349.99, within(0.01));
        assertThat(a.qfKpa()).isCloseTo(1084.0, within(0.1));
        assertThat(a.sigmaKpa()).isCloseTo(629.5, within(0.1));
        assertThat(a.probability()).isCloseTo(0.7564, within(0.0005));
        // the study's cut-off "at about 30 %": P reaches 0 where q_f falls to the tyre pressure
        double cut = BearingModelTest.cutOff(m, black, mild, 20, 40, 1e-12);
        assertThat(cut).isBetween(28.0, 36.0);
        assertThat(cut).isCloseTo(32.7, within(0.05));
    }

    @Test
    void studyFrostMultipliesTheCohesion(@TempDir Path dir) {
        ConfigSource cs = TestConfig.studyForms(dir);
        ModelSettings s = ModelSettings.load(cs);
        BearingModel m = new BearingModel(s, VehicleLoader.load(cs, "radar-truck"));
        Soil black = s.soils().soil("black-soil");
        Weather frozen = new Weather("f", 40, 0, -8, 10, 0, null);
        // c(33 %) = 908.95 - 257.92 ln 33 = 7.13 kPa, times 10 = 71.3 kPa
        BearingAssessment f = m.assessAt(black, 33, frozen);
        assertThat(f.frozen()).isTrue();
        assertThat(f.cohesionKpa()).isCloseTo(71.3, within(0.1));
        assertThat(f.qfKpa()).isGreaterThan(2000);
        // one day below zero is not yet frozen ground (3 days needed)
        assertThat(m.assessAt(black, 33, new Weather("c", 33, 0, -8, 1, 0, null)).frozen()).isFalse();
        // saturated ground keeps no cohesion to multiply: the study's form leaves it closed (why it is not default)
        assertThat(m.assessAt(black, 39, frozen).probability()).isZero();
    }

    @Test
    void table41SlopeLimitsOfTheStudy() {
        // Table 4.1: atan(mu) per surface dry / wet, degrees
        ModelSettings s = TestConfig.settings();
        assertThat(deg(s, FrictionSurface.ASPHALT, false)).isCloseTo(36.87, within(0.01));
        assertThat(deg(s, FrictionSurface.ASPHALT, true)).isCloseTo(24.23, within(0.01));
        assertThat(deg(s, FrictionSurface.CONCRETE, true)).isCloseTo(34.99, within(0.01));
        assertThat(deg(s, FrictionSurface.GRAVEL, false)).isCloseTo(28.81, within(0.01));
        assertThat(deg(s, FrictionSurface.OFFROAD, false)).isCloseTo(33.02, within(0.01));
        assertThat(deg(s, FrictionSurface.OFFROAD, true)).isCloseTo(21.80, within(0.01));
        assertThat(deg(s, FrictionSurface.SNOW, false)).isCloseTo(8.53, within(0.01));
        assertThat(deg(s, FrictionSurface.ICE, false)).isCloseTo(4.00, within(0.01));
    }

    private static double deg(ModelSettings s, FrictionSurface f, boolean wet) {
        return Math.toDegrees(SlopeLimits.climbAngle(wet ? s.friction().wet(f) : s.friction().dry(f)));
    }

    @Test
    void goldsFormulaNeeds65Point5CmForTheRadarTruck() {
        Vehicle truck = VehicleLoader.load(TestConfig.source(), "radar-truck");
        // h = sqrt(15000 kg / 3.5 kg/cm2) = 65.47 cm
        assertThat(GoldIce.requiredThicknessCm(truck.massKg(), TestConfig.settings().goldAKgPerCm2()))
                .isCloseTo(65.47, within(0.01));
    }
}
