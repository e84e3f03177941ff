package org.robustroute.app.cli;

import java.io.PrintStream;
import java.util.Locale;
import org.robustroute.graph.Progress;

/**
 * Progress on standard error: one line per stage, rewritten in place at most five times a second, with percent
 * and time left when the total is known.
 */
public final class ConsoleProgress implements Progress {
    private static final long MIN_INTERVAL_NS = 200_000_000L;
    private final PrintStream out;
    private String stage;
    private long stageStart;
    private long lastPrint;
    private boolean open;

    public ConsoleProgress(PrintStream out) {
        this.out = out;
    }

    @Override
    public synchronized void update(String newStage, long done, long total) {
        long now = System.nanoTime();
        if (!newStage.equals(stage)) {
            finishLine();
            stage = newStage;
            stageStart = now;
            lastPrint = 0;
        }
        boolean last = total > 0 && done >= total;
        if (!last && now - lastPrint < MIN_INTERVAL_NS) {
            return;
        }
        lastPrint = now;
        StringBuilder sb = new StringBuilder("\r").append(stage).append(": ");
        if (total > 0) {
            double share = Math.min(1, (double) done / total);
            sb.append(String.format(Locale.ROOT, "%d/%d (%.0f %%)", done, total, 100 * share));
            double elapsed = (now - stageStart) / 1e9;
            if (share > 0.02 && share < 1) {
                sb.append(String.format(Locale.ROOT, ", %s left", formatSeconds(elapsed * (1 - share) / share)));
            }
        } else {
            sb.append(done);
        }
        sb.append("   ");
        out.print(sb);
        out.flush();
        open = true;
        if (last) {
            finishLine();
            stage = null;
        }
    }

    /** Ends the current progress line. */
    public synchronized void finishLine() {
        if (open) {
            out.println();
            open = false;
        }
    }

    static String formatSeconds(double s) {
        if (s < 60) {
            return String.format(Locale.ROOT, "%.0f s", s);
        }
        return String.format(Locale.ROOT, "%d min %02d s", (long) s / 60, (long) s % 60);
    }
}
