package org.robustroute.app.gui;

import java.awt.Component;
import java.util.concurrent.ExecutionException;
import java.util.function.Consumer;
import javax.swing.SwingWorker;
import org.robustroute.graph.Progress;

/**
 * Runs long work off the event thread (a {@link SwingWorker}) with progress and cancel in the {@link TaskPanel};
 * the result is handed to a callback on the event thread, an error goes to {@link ErrorDialogs}.
 *
 * @param <T> the result type
 */
public final class BackgroundTask<T> extends SwingWorker<T, Void> {
    /** The work; it reports to the progress and stops when it is cancelled. */
    @FunctionalInterface
    public interface Job<T> {
        T run(Progress progress) throws Exception;
    }

    private final String what;
    private final Job<T> job;
    private final Consumer<T> onDone;
    private final Runnable onFinally;
    private final Component parent;
    private final TaskPanel panel;
    private final Progress progress;

    private BackgroundTask(String what, Job<T> job, Consumer<T> onDone, Runnable onFinally, Component parent,
                           TaskPanel panel) {
        this.what = what;
        this.job = job;
        this.onDone = onDone;
        this.onFinally = onFinally;
        this.parent = parent;
        this.panel = panel;
        this.progress = panel.begin(what);
    }

    /**
     * Starts the work. Call on the event thread.
     *
     * @param onFinally run on the event thread after success, failure or cancel (may be null)
     */
    public static <T> BackgroundTask<T> start(String what, Job<T> job, Consumer<T> onDone, Runnable onFinally,
                                              Component parent, TaskPanel panel) {
        BackgroundTask<T> t = new BackgroundTask<>(what, job, onDone, onFinally, parent, panel);
        t.execute();
        return t;
    }

    @Override
    protected T doInBackground() throws Exception {
        return job.run(progress);
    }

    @Override
    protected void done() {
        String message = what + ": done";
        try {
            T result = get();
            if (progress.isCancelled()) {
                message = what + ": cancelled";
            } else {
                onDone.accept(result);
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            message = what + ": interrupted";
        } catch (ExecutionException e) {
            Throwable cause = ErrorDialogs.unwrap(e);
            if (cause instanceof Progress.CancelledException || progress.isCancelled()) {
                message = what + ": cancelled";
            } else {
                message = what + ": failed";
                ErrorDialogs.show(parent, what, cause);
            }
        } catch (RuntimeException e) {
            message = what + ": failed";
            ErrorDialogs.show(parent, what, e);
        } finally {
            panel.end(message);
            if (onFinally != null) {
                onFinally.run();
            }
        }
    }
}
