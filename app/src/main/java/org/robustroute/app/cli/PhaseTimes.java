package org.robustroute.app.cli;

import java.lang.management.ManagementFactory;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import org.robustroute.graph.Progress;

/**
 * A {@link Progress} that passes everything on and times the phases of the work by its stage names: a phase runs
 * from the first update of its stage to the first update of another stage (or {@link #finish}); what comes before
 * the first stage is the phase {@code setup}. A stage seen again later adds to its phase. Besides the wall time it
 * keeps the CPU time the whole process used in each phase (all threads, the garbage collector's too), which tells
 * how busy the two cores were and is less disturbed than the wall time by other programs on the machine.
 * Thread-safe.
 */
final class PhaseTimes implements Progress {
    private final Progress delegate;
    private final Map<String, Long> nanos = new LinkedHashMap<>();
    private final Map<String, Long> cpuNanos = new LinkedHashMap<>();
    private String current = "setup";
    private long since;
    private long cpuSince;

    /** Starts timing, in the phase {@code setup}. */
    PhaseTimes(Progress delegate) {
        this.delegate = delegate;
        this.since = System.nanoTime();
        this.cpuSince = processCpuNanos();
    }

    /** @return CPU time of the process so far, ns; -1 where the platform does not tell */
    private static long processCpuNanos() {
        if (ManagementFactory.getOperatingSystemMXBean() instanceof com.sun.management.OperatingSystemMXBean os) {
            return os.getProcessCpuTime();
        }
        return -1;
    }

    @Override
    public void update(String stage, long done, long total) {
        synchronized (this) {
            if (!stage.equals(current)) {
                switchTo(stage);
            }
        }
        delegate.update(stage, done, total);
    }

    @Override
    public boolean isCancelled() {
        return delegate.isCancelled();
    }

    /** Ends the running phase; later updates start new ones. */
    synchronized void finish() {
        switchTo(null);
    }

    private void switchTo(String stage) {
        long now = System.nanoTime();
        long cpu = processCpuNanos();
        if (current != null) {
            nanos.merge(current, now - since, Long::sum);
            cpuNanos.merge(current, cpu - cpuSince, Long::sum);
        }
        current = stage;
        since = now;
        cpuSince = cpu;
    }

    /** @return seconds per phase, in the order the phases began (the running one up to now) */
    synchronized Map<String, Double> seconds() {
        Map<String, Double> out = new LinkedHashMap<>();
        nanos.forEach((k, v) -> out.put(k, v / 1e9));
        if (current != null) {
            out.merge(current, (System.nanoTime() - since) / 1e9, Double::sum);
        }
        return out;
    }

    /**
     * @return CPU seconds of the process per phase, in the order the phases began (the running one up to now); empty
     * where the platform does not tell the process's CPU time
     */
    synchronized Map<String, Double> cpuSeconds() {
        Map<String, Double> out = new LinkedHashMap<>();
        if (cpuSince < 0) {
            return out;
        }
        cpuNanos.forEach((k, v) -> out.put(k, v / 1e9));
        if (current != null) {
            out.merge(current, (processCpuNanos() - cpuSince) / 1e9, Double::sum);
        }
        return out;
    }

    /** @return the JSON field name of a phase's CPU time: {@code phase_<stage>_cpu_s} */
    static String cpuField(String phase) {
        String f = field(phase);
        return f.substring(0, f.length() - 2) + "_cpu_s";
    }

    /** @return the JSON field name of a phase: {@code phase_<stage, spaces as underscores>_s} */
    static String field(String phase) {
        return "phase_" + phase.trim().replaceAll("[^A-Za-z0-9]+", "_").toLowerCase(Locale.ROOT) + "_s";
    }

    /** @return the phases as {@code name 1.2 s, name 3.4 s (CPU 0.3 s, 6.1 s)} */
    String summary() {
        StringBuilder sb = new StringBuilder();
        seconds().forEach((k, v) -> sb.append(sb.length() == 0 ? "" : ", ")
                .append(String.format(Locale.ROOT, "%s %.1f s", k, v)));
        StringBuilder cpu = new StringBuilder();
        cpuSeconds().forEach((k, v) -> cpu.append(cpu.length() == 0 ? " (CPU " : ", ")
                .append(String.format(Locale.ROOT, "%.1f s", v)));
        return sb + (cpu.length() == 0 ? "" : cpu + ")");
    }
}
