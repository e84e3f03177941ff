package org.robustroute.app.report;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Color;
import org.junit.jupiter.api.Test;

/** The map layer and the exported files colour a penalty alike: one scale, {@link PenaltyColours}. */
class PenaltyColoursTest {
    @Test
    void mapLayerAndExportGiveTheSameColourForTheSamePenaltyAndWorst() {
        double[] worsts = {0, 45, 600, 3600};
        double[] penalties = {0, 1, 30, 45, 299.5, 300, 450, 600, 1000, 3600, Double.POSITIVE_INFINITY};
        for (double worst : worsts) {
            for (double p : penalties) {
                Color layer = org.robustroute.app.gui.layer.PenaltyColours.of(p, worst);
                // the exporters write hex(SimulationRun.colourValue(v)): p / worst, NaN for a cut, 0 without a worst
                double value = p == Double.POSITIVE_INFINITY ? Double.NaN : worst > 0 ? p / worst : 0;
                assertThat(PenaltyColours.hex(value)).as("penalty %s s of worst %s s", p, worst)
                        .isEqualTo(PenaltyColours.hex(layer));
            }
        }
    }

    @Test
    void scaleEndsAreGreenYellowRedAndMagentaForACut() {
        assertThat(PenaltyColours.hex(0.0)).isEqualTo("#2ea043");
        assertThat(PenaltyColours.hex(0.5)).isEqualTo("#f2c91f");
        assertThat(PenaltyColours.hex(1.0)).isEqualTo("#d32f2f");
        assertThat(PenaltyColours.hex(Double.NaN)).isEqualTo("#e000e0");
        // halfway between green and yellow, each channel rounded
        assertThat(PenaltyColours.hex(0.25)).isEqualTo("#90b531");
        // beyond the worst (another run's worst) is clamped to red
        assertThat(PenaltyColours.of(900, 600)).isEqualTo(PenaltyColours.of(600, 600));
    }
}
