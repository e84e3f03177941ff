package org.robustroute.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Frame;
import java.util.Arrays;
import java.util.List;
import java.util.Set;
import java.util.concurrent.atomic.AtomicReference;
import javax.swing.SwingUtilities;
import org.robustroute.app.gui.MainFrame;

/**
 * Runs a command that opens the desktop application ({@code gui}, {@code demo --gui}) on a thread of its own, as a
 * user's shell would, and hands the test the window it opened; closing the window ends the command.
 */
final class OpenedWindow {
    private final Thread thread;
    private final AtomicReference<CliRun.Run> result = new AtomicReference<>();
    private final Set<Frame> before;

    private OpenedWindow(String... args) {
        before = Set.of(Frame.getFrames());
        thread = new Thread(() -> result.set(CliRun.run(args)), "command " + args[0]);
        thread.setDaemon(true);
        thread.start();
    }

    /** Starts {@code robustroute ARGS}. */
    static OpenedWindow start(String... args) {
        return new OpenedWindow(args);
    }

    /**
     * @return the main window the command opened, once it shows and has loaded its conditions model (in the
     * background), failing after the timeout, seconds
     */
    MainFrame awaitWindow(int timeoutS) throws Exception {
        long end = System.nanoTime() + timeoutS * 1_000_000_000L;
        while (System.nanoTime() < end) {
            List<MainFrame> opened = Arrays.stream(Frame.getFrames()).filter(f -> !before.contains(f))
                    .filter(f -> f instanceof MainFrame && f.isShowing()).map(f -> (MainFrame) f).toList();
            java.util.concurrent.atomic.AtomicBoolean loaded = new java.util.concurrent.atomic.AtomicBoolean();
            if (!opened.isEmpty()) {
                SwingUtilities.invokeAndWait(() -> loaded.set(opened.get(0).conditionsLoaded()));
            }
            if (loaded.get()) {
                return opened.get(0);
            }
            assertThat(thread.isAlive() || result.get() == null).as("the command ended without a window: %s",
                    result.get()).isTrue();
            Thread.sleep(100);
        }
        throw new AssertionError("no window within " + timeoutS + " s");
    }

    /** Closes the window as the user would and returns what the command printed and its exit code. */
    CliRun.Run close(MainFrame frame, int timeoutS) throws Exception {
        SwingUtilities.invokeAndWait(frame::dispose);
        thread.join(timeoutS * 1000L);
        assertThat(thread.isAlive()).as("the command still runs after its window closed").isFalse();
        return result.get();
    }
}
