package org.robustroute.app.gui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import org.jfree.data.Range;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.alt.ParetoRoute;

class TradeOffPanelTest {
    private static RoutePlanner.FrontRoute point(double timeS, double probability, ParetoRoute.Kind kind) {
        return new RoutePlanner.FrontRoute(new ParetoRoute(null, kind, timeS, -Math.log(probability), 0), List.of(),
                null);
    }

    private static Range shown(List<RoutePlanner.FrontRoute> front) throws Exception {
        Range[] r = new Range[1];
        javax.swing.SwingUtilities.invokeAndWait(() -> {
            TradeOffPanel p = new TradeOffPanel(f -> { });
            p.show(front);
            r[0] = p.chartPanel().getChart().getXYPlot().getRangeAxis().getRange();
        });
        return r[0];
    }

    @Test
    void aFrontReachingProbabilityOneKeepsTheAxisAtOrBelowOne() throws Exception {
        // auto-ranging adds a margin above the highest point: 1.0 would show as 1.02
        Range r = shown(List.of(point(600, 0.48, ParetoRoute.Kind.FASTEST), point(840, 1.0,
                ParetoRoute.Kind.MOST_ROBUST)));
        assertThat(r.getUpperBound()).isEqualTo(1.0);
        assertThat(r.getLowerBound()).isGreaterThanOrEqualTo(0.0).isLessThanOrEqualTo(0.48);
    }

    @Test
    void aSinglePointAtOneGetsTheMinimumRangeBelowOne() throws Exception {
        Range r = shown(List.of(point(600, 1.0, ParetoRoute.Kind.FASTEST)));
        assertThat(r.getUpperBound()).isEqualTo(1.0);
        assertThat(r.getLowerBound()).isCloseTo(0.9, within(1e-9));
    }

    @Test
    void aPointNearZeroKeepsTheAxisAtOrAboveZero() throws Exception {
        Range r = shown(List.of(point(600, 0.001, ParetoRoute.Kind.FASTEST), point(700, 0.02,
                ParetoRoute.Kind.MOST_ROBUST)));
        assertThat(r.getLowerBound()).isEqualTo(0.0);
        // the minimum range of 0.1 plus the auto-range margin, shifted up to start at 0
        assertThat(r.getUpperBound()).isBetween(0.1, 0.11);
    }

    @Test
    void clippingKeepsARangeInsideZeroToOneUnchanged() {
        TradeOffPanel.ProbabilityAxis a = new TradeOffPanel.ProbabilityAxis("p");
        a.setAutoRangeMinimumSize(0.1);
        assertThat(a.clip(new Range(0.3, 0.7))).isEqualTo(new Range(0.3, 0.7));
        assertThat(a.clip(new Range(-0.5, 1.5))).isEqualTo(new Range(0.0, 1.0));
    }
}
