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
public final class SimulationPanel extends JPanel {
    private static final long serialVersionUID = 1L;
    private final JPanel rows = new JPanel(new GridLayout(0, 1, 0, 2));
    private final List<JProgressBar> bars = new ArrayList<>();
    private final List<JLabel> lefts = new ArrayList<>();

    public SimulationPanel() {
        super(new BorderLayout());
        setName("simulationPanel");
        setBorder(BorderFactory.createEmptyBorder(2, 0, 2, 0));
        add(rows, BorderLayout.CENTER);
    }

    /** Makes one row per route label. Call on the event thread. */
    public void begin(List<String> labels) {
        rows.removeAll();
        bars.clear();
        lefts.clear();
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
     * @param outer the task's progress: its cancel flag stops this route too
     * @return the progress for route i; safe to call from the worker thread
     */
    public Progress progressFor(int i, Progress outer) {
        long start = System.nanoTime();
        return new Progress() {
            volatile long last;

            @Override
            public void update(String stage, long done, long total) {
                long now = System.nanoTime();
                if (now - last < 50_000_000L && done < total) {
                    return;
                }
                last = now;
                double elapsed = (now - start) / 1e9;
                SwingUtilities.invokeLater(() -> {
                    if (i >= bars.size()) {
                        return;
                    }
                    JProgressBar bar = bars.get(i);
                    if (total > 0) {
                        bar.setValue((int) Math.min(1000, 1000 * done / total));
                        bar.setString(done >= total ? "done" : done + " / " + total);
                        lefts.get(i).setText(done >= total ? TaskPanel.formatDuration(elapsed) + " taken"
                                : done > 0 ? TaskPanel.formatDuration(elapsed * (total - done) / done) + " left" : "");
                    } else {
                        bar.setString(stage);
                    }
                });
                outer.update("route " + (i + 1) + ": " + stage, done, total);
            }

            @Override
            public boolean isCancelled() {
                return outer.isCancelled();
            }
        };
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
