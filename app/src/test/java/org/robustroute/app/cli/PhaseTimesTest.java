package org.robustroute.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.Progress;

class PhaseTimesTest {
    @Test
    void phasesFollowTheStagesInOrderAndARepeatedStageAddsToItsPhase() throws Exception {
        List<String> passed = new ArrayList<>();
        PhaseTimes t = new PhaseTimes((stage, done, total) -> passed.add(stage + " " + done + "/" + total));
        Thread.sleep(20);
        t.update("terrain rows", 1, 2);
        t.update("terrain rows", 2, 2);
        Thread.sleep(30);
        t.update("links", 0, 5);
        t.update("terrain rows", 1, 1);
        Thread.sleep(10);
        t.finish();
        Map<String, Double> s = t.seconds();
        assertThat(s.keySet()).containsExactly("setup", "terrain rows", "links");
        assertThat(s.get("setup")).isGreaterThanOrEqualTo(0.02);
        assertThat(s.get("terrain rows")).isGreaterThanOrEqualTo(0.04);
        assertThat(passed).containsExactly("terrain rows 1/2", "terrain rows 2/2", "links 0/5", "terrain rows 1/1");
        // nothing runs after finish: the figures stay
        Thread.sleep(5);
        assertThat(t.seconds()).isEqualTo(s);
        assertThat(t.summary()).matches("setup \\d+\\.\\d s, terrain rows \\d+\\.\\d s, links \\d+\\.\\d s"
                + " \\(CPU \\d+\\.\\d s, \\d+\\.\\d s, \\d+\\.\\d s\\)");
        assertThat(t.cpuSeconds().keySet()).containsExactly("setup", "terrain rows", "links");
        assertThat(t.cpuSeconds()).isEqualTo(t.cpuSeconds());
    }

    @Test
    void aPhaseThatComputesHasTheCpuTimeItUsed() {
        PhaseTimes t = new PhaseTimes(Progress.NONE);
        t.update("busy", 0, 1);
        java.lang.management.ThreadMXBean threads = java.lang.management.ManagementFactory.getThreadMXBean();
        long start = threads.getCurrentThreadCpuTime();
        long x = 0;
        while (threads.getCurrentThreadCpuTime() - start < 60_000_000L) {
            x += Long.numberOfTrailingZeros(x + start);
        }
        t.update("idle", 0, 1);
        t.finish();
        assertThat(x).isNotNegative();
        assertThat(t.cpuSeconds().get("busy")).isGreaterThanOrEqualTo(0.06);
        assertThat(t.seconds().get("busy")).isGreaterThanOrEqualTo(0.06);
    }

    @Test
    void fieldNamesAreLowerCaseWithUnderscores() {
        assertThat(PhaseTimes.field("writing graph file")).isEqualTo("phase_writing_graph_file_s");
        assertThat(PhaseTimes.field("Landmark metric")).isEqualTo("phase_landmark_metric_s");
        assertThat(PhaseTimes.cpuField("writing graph file")).isEqualTo("phase_writing_graph_file_cpu_s");
    }

    @Test
    void cancellingIsAskedOfTheWrappedProgress() {
        Progress cancelled = new Progress() {
            @Override
            public void update(String stage, long done, long total) {
            }

            @Override
            public boolean isCancelled() {
                return true;
            }
        };
        assertThat(new PhaseTimes(cancelled).isCancelled()).isTrue();
        assertThat(new PhaseTimes(Progress.NONE).isCancelled()).isFalse();
    }
}
