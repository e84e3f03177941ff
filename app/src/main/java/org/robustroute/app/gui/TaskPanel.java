package org.robustroute.app.gui;

import java.awt.BorderLayout;
import java.awt.Dimension;
import java.util.Locale;
import java.util.concurrent.atomic.AtomicBoolean;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JProgressBar;
import javax.swing.SwingUtilities;
import org.robustroute.graph.Progress;

/**
 * The status-bar strip of the running background task: what it does, a progress bar, the time left and a
 * Cancel button. {@link #begin} returns the {@link Progress} the work reports to from its own thread.
 */
public final class TaskPanel extends JPanel {
    private static final long serialVersionUID = 1L;
    private final JLabel label = new JLabel(" ");
    private final JProgressBar bar = new JProgressBar(0, 1000);
    private final JButton cancel = new JButton("Cancel");
    private transient TaskProgress current;
    private int running;

    public TaskPanel() {
        super(new BorderLayout(6, 0));
        setBorder(BorderFactory.createEmptyBorder(2, 6, 2, 6));
        label.setName("taskLabel");
        bar.setName("taskProgress");
        cancel.setName("taskCancel");
        bar.setPreferredSize(new Dimension(220, 16));
        bar.setStringPainted(true);
        add(label, BorderLayout.CENTER);
        JPanel east = new JPanel(new BorderLayout(6, 0));
        east.add(bar, BorderLayout.CENTER);
        east.add(cancel, BorderLayout.EAST);
        add(east, BorderLayout.EAST);
        cancel.addActionListener(e -> {
            if (current != null) {
                current.cancelled.set(true);
                label.setText(current.what + ": cancelling...");
            }
        });
        idle();
    }

    /** @return true while a task runs */
    public boolean isBusy() {
        return running > 0;
    }

    /** Shows a new task and returns the progress it reports to. Call on the event thread. */
    public Progress begin(String what) {
        current = new TaskProgress(what);
        running++;
        label.setText(what + "...");
        bar.setIndeterminate(true);
        bar.setString("");
        bar.setVisible(true);
        cancel.setVisible(true);
        cancel.setEnabled(true);
        return current;
    }

    /** Hides the task and shows a closing message. Call on the event thread. */
    public void end(String message) {
        running = Math.max(0, running - 1);
        if (running == 0) {
            current = null;
            idle();
        }
        label.setText(message == null ? " " : message);
    }

    /** Shows a message without touching the running tasks. */
    public void message(String text) {
        label.setText(text);
    }

    private void idle() {
        bar.setIndeterminate(false);
        bar.setValue(0);
        bar.setVisible(false);
        cancel.setVisible(false);
    }

    /** @return "m:ss" or "h:mm:ss" */
    static String formatDuration(double seconds) {
        long s = Math.max(0, Math.round(seconds));
        return s >= 3600 ? String.format(Locale.ROOT, "%d:%02d:%02d", s / 3600, s / 60 % 60, s % 60)
                : String.format(Locale.ROOT, "%d:%02d", s / 60, s % 60);
    }

    private final class TaskProgress implements Progress {
        final String what;
        final long startNs = System.nanoTime();
        final AtomicBoolean cancelled = new AtomicBoolean();
        volatile long lastUiNs;

        TaskProgress(String what) {
            this.what = what;
        }

        @Override
        public void update(String stage, long done, long total) {
            long now = System.nanoTime();
            if (now - lastUiNs < 50_000_000L && done < total) {
                return;  // at most 20 updates a second reach the event thread
            }
            lastUiNs = now;
            double elapsed = (now - startNs) / 1e9;
            SwingUtilities.invokeLater(() -> {
                if (current != this) {
                    return;
                }
                if (total > 0) {
                    bar.setIndeterminate(false);
                    bar.setValue((int) Math.min(1000, 1000 * done / total));
                    String left = done > 0 ? ", " + formatDuration(elapsed * (total - done) / done) + " left" : "";
                    bar.setString(done + " / " + total);
                    label.setText(what + ": " + stage + left);
                } else {
                    bar.setIndeterminate(true);
                    label.setText(what + ": " + stage);
                }
            });
        }

        @Override
        public boolean isCancelled() {
            return cancelled.get();
        }
    }
}
