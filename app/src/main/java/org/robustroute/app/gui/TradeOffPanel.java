package org.robustroute.app.gui;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Dimension;
import java.util.List;
import java.util.Locale;
import javax.swing.JPanel;
import org.jfree.chart.ChartFactory;
import org.jfree.chart.ChartMouseEvent;
import org.jfree.chart.ChartMouseListener;
import org.jfree.chart.ChartPanel;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.entity.XYItemEntity;
import org.jfree.chart.plot.PlotOrientation;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.XYLineAndShapeRenderer;
import org.jfree.data.xy.XYSeries;
import org.jfree.data.xy.XYSeriesCollection;

/**
 * The trade-off between time and success probability: the supported Pareto front of the last Generate as a
 * scatter (JFreeChart), fastest on the left. Clicking a point hands its index to the listener, which shows that
 * route (adding it to the list when it is not listed yet). Event thread only.
 */
final class TradeOffPanel extends JPanel {
    private static final long serialVersionUID = 1L;

    /** One point of the front. */
    record Point(double timeS, double probability, String kind) {
    }

    private final ChartPanel chartPanel;
    private final XYSeries series = new XYSeries("front", false);
    private transient List<Point> points = List.of();
    private transient List<RoutePlanner.FrontRoute> front = List.of();

    /** @param onPick gets the route of a clicked point */
    TradeOffPanel(java.util.function.Consumer<RoutePlanner.FrontRoute> onPick) {
        super(new BorderLayout());
        setName("tradeOffPanel");
        JFreeChart chart = ChartFactory.createScatterPlot("Time against success probability", "Time (min)",
                "Success probability", new XYSeriesCollection(series), PlotOrientation.VERTICAL, false, true, false);
        XYPlot plot = chart.getXYPlot();
        plot.setBackgroundPaint(Color.WHITE);
        plot.setRangeGridlinePaint(new Color(0xDDDDDD));
        plot.setDomainGridlinePaint(new Color(0xDDDDDD));
        // a front of one point must not give an axis a zero range (JFreeChart then labels it 1E0)
        NumberAxis time = (NumberAxis) plot.getDomainAxis();
        time.setNumberFormatOverride(new java.text.DecimalFormat("0.0"));
        time.setAutoRangeMinimumSize(1.0);
        time.setAutoRangeIncludesZero(false);
        // a probability: the axis never runs past 0 or 1, whatever margin auto-ranging would add
        NumberAxis chance = new ProbabilityAxis("Success probability");
        chance.setNumberFormatOverride(new java.text.DecimalFormat("0.00"));
        chance.setAutoRangeMinimumSize(0.1);
        chance.setAutoRangeIncludesZero(false);
        plot.setRangeAxis(chance);
        XYLineAndShapeRenderer r = new XYLineAndShapeRenderer(true, true);
        r.setSeriesPaint(0, new Color(0x1565C0));
        r.setDefaultToolTipGenerator((data, s, i) -> tooltip(points.get(i)));
        plot.setRenderer(r);
        chart.setBackgroundPaint(getBackground());
        chart.getTitle().setFont(chart.getTitle().getFont().deriveFont(12f));
        chartPanel = new ChartPanel(chart);
        chartPanel.setName("tradeOffChart");
        chartPanel.setPreferredSize(new Dimension(340, 190));
        chartPanel.setMouseWheelEnabled(false);
        chartPanel.setDomainZoomable(false);
        chartPanel.setRangeZoomable(false);
        chartPanel.addChartMouseListener(new ChartMouseListener() {
            @Override
            public void chartMouseClicked(ChartMouseEvent e) {
                if (e.getEntity() instanceof XYItemEntity item && item.getItem() < points.size()) {
                    onPick.accept(front.get(item.getItem()));
                }
            }

            @Override
            public void chartMouseMoved(ChartMouseEvent e) {
            }
        });
        add(chartPanel, BorderLayout.CENTER);
    }

    /** Shows the front, fastest first. */
    void show(List<RoutePlanner.FrontRoute> routes) {
        front = List.copyOf(routes);
        // the exact success probability (ground units), as the route list shows it, not the search's estimate
        points = front.stream().map(f -> new Point(f.route().timeS(), f.robustness() == null
                ? f.route().probability() : f.robustness().successProbability(), f.kind())).toList();
        series.clear();
        for (Point p : points) {
            series.add(p.timeS() / 60, p.probability());
        }
    }

    /** @return the routes of the front shown */
    List<RoutePlanner.FrontRoute> front() {
        return front;
    }

    /** @return the points shown (tests read them) */
    List<Point> points() {
        return points;
    }

    /** @return the chart panel (tests click it) */
    ChartPanel chartPanel() {
        return chartPanel;
    }

    /**
     * A number axis for a probability: its range, automatic or set, is clipped to [0, 1] but for a headroom of
     * {@link #HEADROOM} of its length, so that a point at 0 or 1 is drawn whole; no tick lies outside [0, 1].
     */
    static final class ProbabilityAxis extends NumberAxis {
        private static final long serialVersionUID = 1L;
        /** Room beyond 0 and 1 for the points' shapes, a share of the axis length. */
        static final double HEADROOM = 0.03;

        ProbabilityAxis(String label) {
            super(label);
        }

        @Override
        public void setRange(org.jfree.data.Range range, boolean turnOffAutoRange, boolean notify) {
            super.setRange(clip(range), turnOffAutoRange, notify);
        }

        /** @return the range within [0, 1] (plus the headroom), at least {@link #getAutoRangeMinimumSize()} wide */
        org.jfree.data.Range clip(org.jfree.data.Range r) {
            double width = Math.min(1, Math.max(r.getLength(), getAutoRangeMinimumSize()));
            double lo = Math.max(0, r.getLowerBound());
            double hi = Math.min(1, r.getUpperBound());
            if (hi - lo < width) {  // widen inside [0, 1]: downwards at the top, upwards at the bottom
                lo = Math.max(0, hi - width);
                hi = Math.min(1, lo + width);
            }
            double room = HEADROOM * (hi - lo);
            return new org.jfree.data.Range(lo == 0 ? -room : lo, hi == 1 ? 1 + room : hi);
        }

        @Override
        public java.util.List refreshTicks(java.awt.Graphics2D g2, org.jfree.chart.axis.AxisState state,
                                           java.awt.geom.Rectangle2D dataArea,
                                           org.jfree.chart.ui.RectangleEdge edge) {
            java.util.List<?> all = super.refreshTicks(g2, state, dataArea, edge);
            java.util.List<Object> in = new java.util.ArrayList<>();
            for (Object t : all) {
                double v = ((org.jfree.chart.axis.ValueTick) t).getValue();
                if (v >= -1e-9 && v <= 1 + 1e-9) {
                    in.add(t);
                }
            }
            return in;
        }
    }

    static String tooltip(Point p) {
        return String.format(Locale.ROOT, "%s: %.1f min, success probability %.1f %%; click to show it", p.kind(),
                p.timeS() / 60, 100 * p.probability());
    }
}
