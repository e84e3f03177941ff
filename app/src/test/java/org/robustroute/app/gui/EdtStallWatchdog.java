package org.robustroute.app.gui;

import java.util.Locale;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import javax.swing.SwingUtilities;

/**
 * Measures how long the event thread keeps a tiny task waiting: every {@link #PERIOD_MS} a daemon thread posts a
 * no-op and records the time until it ran. The longest wait is the longest stall of the window (a frozen UI), with
 * the phase (test step) it happened in and what the event thread was doing then (its stack, sampled once the
 * wait passed {@link #SAMPLE_AFTER_MS} and again just before it ended, so that a stall of two parts shows both).
 * The longest stall of each phase is kept too. A stall in which the event thread runs AssertJ Swing's own work
 * (formatting the component tree, finding components) belongs to the test, not to the application: it is
 * reported apart. It only reports; a test does not fail on timing.
 */
final class EdtStallWatchdog {
    /** Milliseconds between probes. */
    static final int PERIOD_MS = 20;
    /** A wait this long has the event thread's stack sampled, milliseconds. */
    static final int SAMPLE_AFTER_MS = 60;

    private final Thread thread;
    private volatile boolean running = true;
    private volatile String phase = "start-up";
    private volatile Thread edt;
    /** The longest stall of the application and the longest of the test's own work on the event thread. */
    private final Longest application = new Longest();
    private final Longest harness = new Longest();
    private final java.util.Map<String, Long> longestByPhase = new java.util.LinkedHashMap<>();

    /** A longest stall with its step and the event thread's stack early in it and just before it ended. */
    private static final class Longest {
        long ns;
        String phase = "";
        StackTraceElement[] first = new StackTraceElement[0];
        StackTraceElement[] last = new StackTraceElement[0];

        void offer(long waited, String at, StackTraceElement[] f, StackTraceElement[] l) {
            if (waited > ns) {
                ns = waited;
                phase = at;
                first = f == null ? new StackTraceElement[0] : f;
                last = l == null ? new StackTraceElement[0] : l;
            }
        }

        void describe(StringBuilder sb) {
            sb.append(String.format(Locale.ROOT, "%.0f ms (during %s)", ns / 1e6, phase));
            for (int i = 0; i < Math.min(14, first.length); i++) {
                sb.append("\n    at ").append(first[i]);
            }
            if (last.length > 0) {
                sb.append("\n  and just before it ended:");
                for (int i = 0; i < Math.min(14, last.length); i++) {
                    sb.append("\n    at ").append(last[i]);
                }
            }
        }
    }

    /** @return true when a stack shows AssertJ Swing working on the event thread (not just running a task) */
    static boolean isHarness(StackTraceElement[] stack) {
        if (stack != null) {
            for (StackTraceElement e : stack) {
                String c = e.getClassName();
                if (c.startsWith("org.assertj.swing.") && !c.startsWith("org.assertj.swing.edt.")) {
                    return true;
                }
            }
        }
        return false;
    }

    EdtStallWatchdog() {
        thread = new Thread(this::run, "edt-stall-watchdog");
        thread.setDaemon(true);
    }

    /** Starts probing. */
    EdtStallWatchdog start() {
        thread.start();
        return this;
    }

    /** Names what runs now, so that the longest stall can be traced to a step. */
    void phase(String name) {
        phase = name;
    }

    private void run() {
        try {
            while (running) {
                String at = phase;
                CountDownLatch ran = new CountDownLatch(1);
                long t0 = System.nanoTime();
                SwingUtilities.invokeLater(() -> {
                    edt = Thread.currentThread();
                    ran.countDown();
                });
                StackTraceElement[] stack = null;
                StackTraceElement[] last = null;
                if (!ran.await(SAMPLE_AFTER_MS, TimeUnit.MILLISECONDS)) {
                    Thread e = edt;
                    stack = e == null ? null : e.getStackTrace();
                    while (e != null && !ran.await(PERIOD_MS, TimeUnit.MILLISECONDS)) {
                        last = e.getStackTrace();
                    }
                    ran.await();
                }
                long waited = System.nanoTime() - t0;
                synchronized (this) {
                    if (isHarness(stack) || isHarness(last)) {
                        harness.offer(waited, at, stack, last);
                    } else {
                        longestByPhase.merge(at, waited, Math::max);
                        application.offer(waited, at, stack, last);
                    }
                }
                Thread.sleep(PERIOD_MS);
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    /** @return the longest stall of the application so far, milliseconds */
    synchronized double longestMs() {
        return application.ns / 1e6;
    }

    /** Stops probing and returns the longest stall, its step and the event thread's stack during it. */
    synchronized String stopAndReport() {
        running = false;
        thread.interrupt();
        StringBuilder sb = new StringBuilder("longest event-thread stall: ");
        application.describe(sb);
        sb.append("\n  longest stall of the test's own work on the event thread (AssertJ Swing), not counted: ");
        harness.describe(sb);
        sb.append("\n  longest stall per step, longest first:");
        longestByPhase.entrySet().stream().sorted((a, b) -> Long.compare(b.getValue(), a.getValue())).limit(8)
                .forEach(e -> sb.append(String.format(Locale.ROOT, "\n    %6.0f ms  %s", e.getValue() / 1e6,
                        e.getKey())));
        return sb.toString();
    }
}
