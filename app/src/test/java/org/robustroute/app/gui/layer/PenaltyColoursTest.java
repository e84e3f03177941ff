package org.robustroute.app.gui.layer;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Color;
import org.junit.jupiter.api.Test;

class PenaltyColoursTest {
    @Test
    void cutIsMagentaAndPenaltiesRunFromGreenThroughYellowToRed() {
        assertThat(PenaltyColours.of(Double.POSITIVE_INFINITY)).isEqualTo(PenaltyColours.CUT);
        Color zero = PenaltyColours.of(0);
        Color yellow = PenaltyColours.of(PenaltyColours.YELLOW_S);
        Color red = PenaltyColours.of(PenaltyColours.RED_S * 3);
        assertThat(zero.getGreen()).isGreaterThan(zero.getRed());
        assertThat(yellow.getRed()).isGreaterThan(200);
        assertThat(yellow.getGreen()).isGreaterThan(180);
        assertThat(red.getRed()).isGreaterThan(red.getGreen() * 3);
        assertThat(PenaltyColours.of(PenaltyColours.RED_S)).isEqualTo(red);
    }
}
