package org.robustroute.terrain;

import java.util.concurrent.ScheduledFuture;
import java.util.concurrent.ScheduledThreadPoolExecutor;
import java.util.concurrent.TimeUnit;

/**
 * Ends a pixel read that Apache SIS 1.6 would never finish. With the horizontal predictor (TIFF Predictor=2), its
 * decoder ignores the end of a strip or tile that decompresses to fewer bytes than the image needs: the channel
 * above then reports zero bytes read, again and again, and {@code ChannelData.onEmptyTransfer} sleeps 200 ms and
 * lets it retry, without end. A local file never legitimately transfers zero bytes over and over, so a reading
 * thread found in {@code onEmptyTransfer} at several checks in a row is stalled: the watchdog interrupts it, the
 * sleep throws, and SIS fails the read, which the caller then reports as a damaged file.
 * <p>
 * Opened around one read on the reading thread; {@link #close()} ends the watch.
 */
final class StallWatchdog implements AutoCloseable {
    /** Where SIS waits after a read of zero bytes. */
    static final String STALL_CLASS = "org.apache.sis.io.stream.ChannelData";
    static final String STALL_METHOD = "onEmptyTransfer";
    /** Time between two looks at the reading thread, ms. */
    private static final long CHECK_MS = 250;
    /** Looks in a row that must find the thread waiting on an empty transfer before it counts as stalled. */
    private static final int CHECKS = 6;

    private static final ScheduledThreadPoolExecutor TIMER = timer();

    private final Thread reader;
    private final ScheduledFuture<?> task;
    private int seen;
    private boolean stalled;
    private boolean done;

    private static ScheduledThreadPoolExecutor timer() {
        ScheduledThreadPoolExecutor t = new ScheduledThreadPoolExecutor(1, r -> {
            Thread d = new Thread(r, "robustroute-tiff-watchdog");
            d.setDaemon(true);
            return d;
        });
        // nearly every read ends before its first check: its cancelled task must not wait in the queue
        t.setRemoveOnCancelPolicy(true);
        return t;
    }

    private StallWatchdog() {
        this.reader = Thread.currentThread();
        this.task = TIMER.scheduleWithFixedDelay(this::check, CHECK_MS, CHECK_MS, TimeUnit.MILLISECONDS);
    }

    /** @return a watchdog over the current thread until {@link #close()} */
    static StallWatchdog watch() {
        return new StallWatchdog();
    }

    private synchronized void check() {
        if (done || stalled) {
            return;
        }
        seen = waitingOnEmptyTransfer(reader.getStackTrace()) ? seen + 1 : 0;
        if (seen >= CHECKS) {
            stalled = true;
            reader.interrupt();
        }
    }

    static boolean waitingOnEmptyTransfer(StackTraceElement[] stack) {
        for (StackTraceElement e : stack) {
            if (e.getClassName().equals(STALL_CLASS) && e.getMethodName().equals(STALL_METHOD)) {
                return true;
            }
        }
        return false;
    }

    /** @return true when the watched read was found stalled and interrupted */
    synchronized boolean stalled() {
        return stalled;
    }

    @Override
    public void close() {
        boolean interrupted;
        synchronized (this) {
            done = true;
            interrupted = stalled;
        }
        task.cancel(false);
        if (interrupted) {
            // the interrupt was ours, not the caller's: later reads must not see it
            Thread.interrupted();
        }
    }
}
