package org.robustroute.app.gui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.List;
import org.jfree.chart.axis.AxisState;
import org.jfree.chart.axis.ValueAxis;
import org.jfree.chart.axis.ValueTick;
import org.jfree.chart.ui.RectangleEdge;
import org.jfree.data.Range;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.alt.ParetoRoute;

/** The trade-off chart's probability axis never reads past 0 or 1. */
class TradeOffPanelTest {
    private static final double ROOM = TradeOffPanel.ProbabilityAxis.HEADROOM;

    private static RoutePlanner.FrontRoute point(double timeS, double probability, ParetoRoute.Kind kind) {
        return new RoutePlanner.FrontRoute(new ParetoRoute(null, kind, timeS, -Math.log(probability), 0), List.of(),
                null);
    }

    /** The axis range and the tick values drawn, for the front shown. */
    private record Shown(Range range, List<Double> ticks) {
    }

    private static Shown shown(List<RoutePlanner.FrontRoute> front) throws Exception {
        Shown[] out = new Shown[1];
        javax.swing.SwingUtilities.invokeAndWait(() -> {
            TradeOffPanel p = new TradeOffPanel(f -> { });
            p.show(front);
            ValueAxis axis = p.chartPanel().getChart().getXYPlot().getRangeAxis();
            java.awt.Graphics2D g = new java.awt.image.BufferedImage(10, 10,
                    java.awt.image.BufferedImage.TYPE_INT_RGB).createGraphics();
            List<Double> ticks = new ArrayList<>();
            for (Object t : axis.refreshTicks(g, new AxisState(), new java.awt.Rectangle(0, 0, 300, 160),
                    RectangleEdge.LEFT)) {
                ticks.add(((ValueTick) t).getValue());
            }
            g.dispose();
            out[0] = new Shown(axis.getRange(), ticks);
        });
        return out[0];
    }

    @Test
    void aFrontReachingProbabilityOneHasNoTickAboveOne() throws Exception {
        // auto-ranging adds a margin above the highest point: 1.0 would be drawn under a tick of 1.02
        Shown s = shown(List.of(point(600, 0.48, ParetoRoute.Kind.FASTEST), point(840, 1.0,
                ParetoRoute.Kind.MOST_ROBUST)));
        assertThat(s.ticks()).isNotEmpty().allMatch(t -> t >= 0 && t <= 1 + 1e-9).contains(1.0);
        assertThat(s.range().getUpperBound()).as("room above 1 for the point's shape only")
                .isGreaterThan(1.0).isLessThanOrEqualTo(1 + ROOM + 1e-9);
        assertThat(s.range().getLowerBound()).isGreaterThanOrEqualTo(0.0).isLessThanOrEqualTo(0.48);
    }

    @Test
    void aSinglePointAtOneGetsTheMinimumRangeBelowOne() throws Exception {
        Shown s = shown(List.of(point(600, 1.0, ParetoRoute.Kind.FASTEST)));
        assertThat(s.range().getLowerBound()).isCloseTo(0.9, within(1e-9));
        assertThat(s.range().getUpperBound()).isCloseTo(1 + ROOM * 0.1, within(1e-9));
        assertThat(s.ticks()).allMatch(t -> t >= 0.9 - 1e-9 && t <= 1 + 1e-9);
    }

    @Test
    void aPointNearZeroHasNoTickBelowZero() throws Exception {
        Shown s = shown(List.of(point(600, 0.001, ParetoRoute.Kind.FASTEST), point(700, 0.02,
                ParetoRoute.Kind.MOST_ROBUST)));
        assertThat(s.range().getLowerBound()).isLessThan(0.0).isGreaterThanOrEqualTo(-ROOM * 0.11);
        assertThat(s.range().getUpperBound()).isBetween(0.1, 0.11);
        assertThat(s.ticks()).isNotEmpty().allMatch(t -> t >= -1e-9).contains(0.0);
    }

    @Test
    void clippingKeepsARangeInsideZeroToOneUnchanged() {
        TradeOffPanel.ProbabilityAxis a = new TradeOffPanel.ProbabilityAxis("p");
        a.setAutoRangeMinimumSize(0.1);
        assertThat(a.clip(new Range(0.3, 0.7))).isEqualTo(new Range(0.3, 0.7));
        assertThat(a.clip(new Range(-0.5, 1.5))).isEqualTo(new Range(-ROOM, 1 + ROOM));
    }
}
