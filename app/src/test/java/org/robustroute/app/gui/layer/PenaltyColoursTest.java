package org.robustroute.app.gui.layer;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Color;
import org.junit.jupiter.api.Test;

class PenaltyColoursTest {
    private static final double WORST = 600;

    @Test
    void scaleRunsFromGreenThroughYellowToRedAtTheWorstFinitePenaltyAndMagentaWhenCut() {
        assertThat(PenaltyColours.of(Double.POSITIVE_INFINITY, WORST)).isEqualTo(PenaltyColours.CUT);
        Color zero = PenaltyColours.of(0, WORST);
        Color half = PenaltyColours.of(WORST / 2, WORST);
        Color worst = PenaltyColours.of(WORST, WORST);
        assertThat(zero.getGreen()).isGreaterThan(zero.getRed());
        assertThat(half.getRed()).isGreaterThan(200);
        assertThat(half.getGreen()).isGreaterThan(180);
        assertThat(worst.getRed()).isGreaterThan(worst.getGreen() * 3);
    }

    @Test
    void colourDependsOnThePenaltyRelativeToTheWorstOfTheRoutesShown() {
        // eq. 2.11: the same 60 s block is red when it is the worst of the run and green when the worst is 1 h
        assertThat(PenaltyColours.of(60, 60)).isEqualTo(PenaltyColours.of(600, 600));
        assertThat(PenaltyColours.of(60, 3600)).isNotEqualTo(PenaltyColours.of(60, 60));
        assertThat(PenaltyColours.of(60, 3600).getGreen()).isGreaterThan(PenaltyColours.of(60, 3600).getRed());
    }

    @Test
    void withoutAnyFinitePenaltyEverythingFiniteIsGreen() {
        assertThat(PenaltyColours.of(0, 0)).isEqualTo(PenaltyColours.of(0, WORST));
    }
}
