package org.robustroute.app.gui;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Dimension;
import java.util.Locale;
import javax.swing.JPanel;
import org.jfree.chart.ChartFactory;
import org.jfree.chart.ChartPanel;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.plot.PlotOrientation;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.XYBarRenderer;
import org.jfree.chart.title.TextTitle;
import org.jfree.data.statistics.HistogramDataset;

/** The histogram (JFreeChart) of the selected route's roadblock penalties, in minutes. */
public final class HistogramPanel extends JPanel {
    private static final long serialVersionUID = 1L;
    /** Number of bins of the histogram. */
    public static final int BINS = 20;
    private final ChartPanel chartPanel;
    private transient JFreeChart chart;
    private transient HistogramDataset dataset;
    private String routeLabel;

    public HistogramPanel() {
        super(new BorderLayout());
        setName("histogramPanel");
        chart = build(null, null);
        chartPanel = new ChartPanel(chart);
        chartPanel.setName("histogramChart");
        chartPanel.setPreferredSize(new Dimension(340, 230));
        chartPanel.setMouseWheelEnabled(false);
        add(chartPanel, BorderLayout.CENTER);
    }

    /** Shows the route's penalties, or an empty chart for a route without a simulation. */
    public void show(PlannedRoute r) {
        chart = build(r == null ? null : r.label(), r == null ? null : r);
        chartPanel.setChart(chart);
    }

    private JFreeChart build(String label, PlannedRoute r) {
        routeLabel = label;
        dataset = new HistogramDataset();
        SimulationView sim = r == null ? null : r.simulation();
        String title;
        if (sim == null) {
            title = r == null ? "Penalty histogram" : "Route " + label + ": not simulated";
        } else {
            double[] minutes = java.util.Arrays.stream(sim.finitePenalties()).map(s -> s / 60).toArray();
            if (minutes.length > 0) {
                double max = java.util.Arrays.stream(minutes).max().orElse(1);
                dataset.addSeries("blocks", minutes, BINS, 0, Math.max(max, 1e-3));
            }
            title = "Route " + label + (r.stale() ? " (stale)" : "");
        }
        JFreeChart c = ChartFactory.createHistogram(title, "Penalty (min)", "Roadblocks", dataset,
                PlotOrientation.VERTICAL, false, true, false);
        if (sim != null) {
            double[] p = sim.finitePenalties();
            java.util.Arrays.sort(p);
            c.addSubtitle(new TextTitle(String.format(Locale.ROOT, "%d blocks, %d cut, median +%.1f min, max +%.1f min",
                    sim.samples().size(), sim.cutCount(), p.length == 0 ? 0 : p[p.length / 2] / 60,
                    p.length == 0 ? 0 : p[p.length - 1] / 60)));
        }
        XYPlot plot = c.getXYPlot();
        plot.setBackgroundPaint(Color.WHITE);
        plot.setRangeGridlinePaint(new Color(0xDDDDDD));
        XYBarRenderer rr = (XYBarRenderer) plot.getRenderer();
        rr.setDefaultToolTipGenerator((data, series, item) -> tooltip(data.getY(series, item).intValue(),
                ((HistogramDataset) data).getStartXValue(series, item), ((HistogramDataset) data).getEndXValue(series,
                item)));
        rr.setShadowVisible(false);
        rr.setBarPainter(new org.jfree.chart.renderer.xy.StandardXYBarPainter());
        rr.setSeriesPaint(0, r == null ? Color.GRAY : r.colour());
        c.setBackgroundPaint(getBackground());
        return c;
    }

    /** @return the chart's data (tests read it) */
    public HistogramDataset dataset() {
        return dataset;
    }

    /** @return the label of the route shown, or null */
    public String routeLabel() {
        return routeLabel;
    }

    /** @return the chart title text */
    public String title() {
        return chart.getTitle() == null ? "" : chart.getTitle().getText();
    }

    /** @return the chart drawn at the size, pixels (call on the event thread: the chart is the panel's) */
    public java.awt.image.BufferedImage image(int width, int height) {
        return chart.createBufferedImage(width, height);
    }

    /** @return a bar's tooltip: how many roadblocks cost how long a detour, in words */
    static String tooltip(int blocks, double fromMin, double toMin) {
        return String.format(Locale.ROOT, "%d roadblock%s with a detour of +%.1f to +%.1f min", blocks,
                blocks == 1 ? "" : "s", fromMin, toMin);
    }
}
