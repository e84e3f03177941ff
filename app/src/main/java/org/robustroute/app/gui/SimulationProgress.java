package org.robustroute.app.gui;

import java.awt.BorderLayout;
import java.awt.GridLayout;
import java.util.ArrayList;
import java.util.List;
import javax.swing.BorderFactory;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JProgressBar;
import javax.swing.SwingUtilities;
import org.robustroute.graph.Progress;

/**
 * One progress row per route while the roadblock simulation runs: the route's label, its progress bar and the
 * time left for that route. {@link #progressFor} gives the {@link Progress} a route's simulation reports to.
 */
public final class SimulationProgress extends JPanel {
    private static final long serialVersionUID = 1L;
    private final JPanel rows = new JPanel(new GridLayout(0, 1, 0, 2));
    private final List<JProgressBar> bars = new ArrayList<>();
    private final List<JLabel> lefts = new ArrayList<>();
    private final List<String> names = new ArrayList<>();
    /** Counts the runs: an update queued by an earlier run's worker must not paint a later run's rows. */
    private final java.util.concurrent.atomic.AtomicInteger runs = new java.util.concurrent.atomic.AtomicInteger();

    public SimulationProgress() {
        super(new BorderLayout());
        setName("simulationProgress");
        setBorder(BorderFactory.createEmptyBorder(2, 0, 2, 0));
        add(rows, BorderLayout.CENTER);
    }

    /** Makes one row per route label. Call on the event thread. */
    public void begin(List<String> labels) {
        rows.removeAll();
        bars.clear();
        lefts.clear();
        names.clear();
        names.addAll(labels);
        for (int i = 0; i < labels.size(); i++) {
            JPanel row = new JPanel(new BorderLayout(6, 0));
            JLabel name = new JLabel("Route " + labels.get(i));
            JProgressBar bar = new JProgressBar(0, 1000);
            bar.setName("simProgress" + i);
            bar.setStringPainted(true);
            bar.setString("waiting");
            JLabel left = new JLabel("", JLabel.RIGHT);
            left.setName("simLeft" + i);
            left.setPreferredSize(new java.awt.Dimension(92, 16));
            row.add(name, BorderLayout.WEST);
            row.add(bar, BorderLayout.CENTER);
            row.add(left, BorderLayout.EAST);
            rows.add(row);
            bars.add(bar);
            lefts.add(left);
        }
        revalidate();
        repaint();
    }

    /** @return the text of route i's time-left label (tests read it) */
    public String timeLeftText(int i) {
        return lefts.get(i).getText();
    }

    /** @return route i's progress bar text */
    public String progressText(int i) {
        return bars.get(i).getString();
    }

    /**
     * The progress of one simulation run over all routes, which the simulator reports as sample points done out of
     * all points of the run, route after route. Each row shows its route's share: the run's points are split in
     * proportion to the expected point count of each route (route length over the sample spacing), and a row's
     * time left is the time until the run reaches the end of that route at the rate so far.
     *
     * @param expectedPoints expected sample points per route, in run order
     * @param outer          the task's progress: it gets every update and its cancel flag stops the run
     * @return the progress to hand to the simulator; safe to call from worker threads
     */
    public Progress runProgress(double[] expectedPoints, Progress outer) {
        double sum = 0;
        double[] cum = new double[expectedPoints.length + 1];
        for (int i = 0; i < expectedPoints.length; i++) {
            sum += Math.max(1, expectedPoints[i]);
            cum[i + 1] = sum;
        }
        double total = sum;
        long start = System.nanoTime();
        int run = runs.incrementAndGet();
        return new Progress() {
            volatile long last;

            @Override
            public void update(String stage, long done, long all) {
                outer.update(stage, done, all);
                long now = System.nanoTime();
                if (all <= 0 || stage.startsWith("preparing")) {
                    return;  // preparing routes counts routes, not points: the rows wait (even when it is complete)
                }
                if (now - last < 50_000_000L && done < all) {
                    return;
                }
                last = now;
                double elapsed = (now - start) / 1e9;
                double rate = done / Math.max(1e-9, elapsed);
                SwingUtilities.invokeLater(() -> {
                    // a worker's last update can arrive after the task ended: after a cancel it must not turn
                    // "cancelled" back into a percentage (the race that made the cancel test flaky)
                    if (outer.isCancelled() || run != runs.get()) {
                        return;
                    }
                    for (int i = 0; i < bars.size() && i + 1 < cum.length; i++) {
                        double from = cum[i] / total * all;
                        double to = cum[i + 1] / total * all;
                        double local = Math.max(0, Math.min(to - from, done - from)) / Math.max(1e-9, to - from);
                        boolean finished = done >= all || done >= to;
                        bars.get(i).setValue((int) Math.round(1000 * (finished ? 1 : local)));
                        bars.get(i).setString(finished ? "done" : String.format(java.util.Locale.ROOT, "%.0f %%",
                                100 * local));
                        lefts.get(i).setText(finished ? "ready" : done > 0
                                ? TaskPanel.formatDuration((to - done) / rate) + " left" : "");
                    }
                });
            }

            @Override
            public boolean isCancelled() {
                return outer.isCancelled();
            }
        };
    }

    /**
     * Says on each finished row whose route changed since (edited, or re-planned under other conditions) that its
     * result is gone or stale. Call on the event thread.
     *
     * @param routes the listed routes; a row belongs to the route of the same index and label
     */
    public void routesChanged(List<PlannedRoute> routes) {
        for (int i = 0; i < bars.size() && i < routes.size(); i++) {
            PlannedRoute r = routes.get(i);
            if (!names.get(i).equals(r.label()) || "waiting".equals(bars.get(i).getString())) {
                continue;
            }
            String text = r.simulation() == null ? "edited: not simulated" : r.stale() ? "stale" : null;
            if (text != null && !text.equals(bars.get(i).getString())) {
                bars.get(i).setString(text);
                bars.get(i).setValue(0);
                lefts.get(i).setText("");
            }
        }
    }

    /** Marks the rows of routes not finished as cancelled. Call on the event thread. */
    public void cancelled() {
        for (int i = 0; i < bars.size(); i++) {
            if (!"done".equals(bars.get(i).getString())) {
                bars.get(i).setString("cancelled");
                lefts.get(i).setText("");
            }
        }
    }
}
