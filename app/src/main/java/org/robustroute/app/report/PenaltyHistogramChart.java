package org.robustroute.app.report;

import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import org.jfree.chart.ChartFactory;
import org.jfree.chart.ChartUtils;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.plot.PlotOrientation;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.XYBarRenderer;
import org.jfree.data.statistics.HistogramDataset;
import org.jfree.data.statistics.HistogramType;
import org.robustroute.graph.util.AtomicFiles;
import org.robustroute.robustness.sim.SampleResult;

/**
 * The penalty histogram of the simulated routes (the study's Fig. 3.10 lower left), drawn with JFreeChart: one
 * series per route over the finite penalties, in minutes, on common bins from 0 to the run's worst finite penalty;
 * the cut points are counted in the series name, since they have no place on a time axis. Renders headless.
 */
public final class PenaltyHistogramChart {
    /** Image size, pixels. */
    private static final int WIDTH = 900;
    private static final int HEIGHT = 500;

    private PenaltyHistogramChart() {
    }

    /** @return the chart */
    public static JFreeChart chart(List<SimulatedRoute> routes, int bins) {
        HistogramDataset data = new HistogramDataset();
        data.setType(HistogramType.FREQUENCY);
        double max = 0;
        for (SimulatedRoute r : routes) {
            max = Math.max(max, r.simulation().statistics().maxFinite() / 60);
        }
        double upper = max > 0 ? max : 1;
        for (SimulatedRoute r : routes) {
            double[] values = r.simulation().samples().stream().filter(s -> !s.verdict().cut())
                    .mapToDouble(s -> s.verdict().penalty() / 60).toArray();
            int cut = (int) r.simulation().samples().stream().map(SampleResult::verdict).filter(v -> v.cut()).count();
            String key = String.format(Locale.ROOT, "%s (%d points, %d cut)", r.label(),
                    r.simulation().samples().size(), cut);
            if (values.length > 0) {
                data.addSeries(key, values, bins, 0, upper);
            }
        }
        JFreeChart chart = ChartFactory.createHistogram("Roadblock penalties", "penalty (min)", "sample points",
                data, PlotOrientation.VERTICAL, true, false, false);
        XYPlot plot = chart.getXYPlot();
        plot.setForegroundAlpha(0.7f);
        if (plot.getRenderer() instanceof XYBarRenderer bar) {
            bar.setShadowVisible(false);
            bar.setDrawBarOutline(true);
        }
        return chart;
    }

    /** Writes the chart as PNG atomically. */
    public static void write(Path out, List<SimulatedRoute> routes, int bins) {
        JFreeChart chart = chart(routes, bins);
        AtomicFiles.write(out, "histogram image", o -> ChartUtils.writeChartAsPNG(o, chart, WIDTH, HEIGHT));
    }
}
