package org.robustroute.robustness;

import static org.assertj.core.api.Assertions.assertThat;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import org.robustroute.robustness.config.ModelSettings;
import org.robustroute.robustness.model.ContactPressure;
import org.robustroute.robustness.model.Soil;
import org.robustroute.robustness.model.WheelPressure;

/** Monotonicity of the bearing probability (MODELS.md sections 1, 3, 5). */
class BearingPropertiesTest {
    private static final ModelSettings SETTINGS = TestConfig.settings();
    private static final Soil BLACK = SETTINGS.soils().soil("black-soil");
    private static final Weather MILD = new Weather("t", 20, 0, 12, 0, 0, null);

    @Property(tries = 300)
    void moreLoadNeverRaisesTheBearingProbability(@ForAll @DoubleRange(min = 500, max = 60000) double massKg,
                                                  @ForAll @DoubleRange(min = 1, max = 20000) double moreKg,
                                                  @ForAll @DoubleRange(min = 0, max = 45) double moisture) {
        // MMP of a 6-wheeled vehicle on the radar truck's tyres, deflection from the load (Larminie)
        double p = probability(mmp(massKg), moisture);
        double heavier = probability(mmp(massKg + moreKg), moisture);
        assertThat(heavier).isLessThanOrEqualTo(p);
        // and the tracked MMP (Rowland)
        double t = probability(WheelPressure.mmpTracked(massKg * Vehicle.G / 1000, 5, 0.38, 0.152, 0.61, 1.26),
                moisture);
        double th = probability(WheelPressure.mmpTracked((massKg + moreKg) * Vehicle.G / 1000, 5, 0.38, 0.152, 0.61,
                1.26), moisture);
        assertThat(th).isLessThanOrEqualTo(t);
    }

    private static ContactPressure mmp(double massKg) {
        double delta = WheelPressure.membraneDeflectionM(massKg * Vehicle.G / 6, 350, 0.37, 1.1);
        return WheelPressure.mmpWheeled(massKg * Vehicle.G / 1000, 6, 0.37, 1.1, delta, 3.90);
    }

    private static double probability(ContactPressure c, double moisture) {
        return new BearingModel(SETTINGS, c).assessAt(BLACK, moisture, MILD).probability();
    }

    @Property(tries = 300)
    void moreRainNeverRaisesTheProbabilityAboveTheCohesionPeak(
            @ForAll @DoubleRange(min = 12, max = 45) double seasonMoisture,
            @ForAll @DoubleRange(min = 0, max = 100) double rainMm,
            @ForAll @DoubleRange(min = 0, max = 100) double moreRainMm,
            @ForAll @DoubleRange(min = 30, max = 3000) double pressureKpa) {
        BearingModel m = new BearingModel(SETTINGS, new ContactPressure(pressureKpa, 0.37));
        double p = m.assess(BLACK, new Weather("a", seasonMoisture, rainMm, 12, 0, 0, null)).probability();
        double wetter = m.assess(BLACK, new Weather("b", seasonMoisture, rainMm + moreRainMm, 12, 0, 0, null))
                .probability();
        assertThat(wetter).isLessThanOrEqualTo(p);
    }
}
