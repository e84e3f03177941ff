package org.robustroute.robustness.sim;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicLong;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Progress;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.index.LocationIndex;
import org.robustroute.graph.routing.EdgePath;

/** The thread pool: same results with any number of threads, progress, and a cancel that stops the work. */
class SimulationThreadsTest {

    @Test
    void oneAndFourThreadsGiveIdenticalResults() {
        Graph g = SimTestGraphs.randomGrid(77, 25, 100);
        Weighting w = SimTestGraphs.weighting(g);
        LocationIndex index = new LocationIndex(g);
        EdgePath route = longRoute(w, index);
        EdgeLocator locator = new EdgeLocator(index);
        SimulationSettings s = SimTestGraphs.settings(20, 30, PenaltyModel.DISCOVERED, DetourMethod.FAST, 1);
        RouteSimulation one = new RoadblockSimulator(w, locator, s).simulate(route, Progress.NONE);
        RouteSimulation four = new RoadblockSimulator(w, locator, s.withThreads(4)).simulate(route, Progress.NONE);
        assertThat(one.samples()).hasSizeGreaterThan(50);
        for (int i = 0; i < one.samples().size(); i++) {
            BlockVerdict a = one.samples().get(i).verdict();
            BlockVerdict b = four.samples().get(i).verdict();
            assertThat(a.sameOutcome(b)).as("point %d", i).isTrue();
            assertThat(a.penalty()).isEqualTo(b.penalty());
            assertThat(a.settledNodes()).isEqualTo(b.settledNodes());
        }
        assertThat(one.statistics()).isEqualTo(four.statistics());
        assertThat(one.stretches().size()).isEqualTo(four.stretches().size());
    }

    @Test
    void hundredThousandThreadsAreCappedAtTheProcessorsAndStillGiveTheSameResults() {
        Graph g = SimTestGraphs.randomGrid(77, 25, 100);
        Weighting w = SimTestGraphs.weighting(g);
        LocationIndex index = new LocationIndex(g);
        EdgePath route = longRoute(w, index);
        EdgeLocator locator = new EdgeLocator(index);
        SimulationSettings s = SimTestGraphs.settings(20, 30, PenaltyModel.DISCOVERED, DetourMethod.FAST, 1);
        SimulationSettings many = s.withThreads(100_000);
        assertThat(many.effectiveThreads()).isEqualTo(Runtime.getRuntime().availableProcessors());
        RouteSimulation one = new RoadblockSimulator(w, locator, s).simulate(route, Progress.NONE);
        RouteSimulation capped = new RoadblockSimulator(w, locator, many).simulate(route, Progress.NONE);
        assertThat(capped.statistics()).isEqualTo(one.statistics());
    }

    @Test
    void progressCountsEveryPointOnce() {
        Graph g = SimTestGraphs.randomGrid(5, 15, 100);
        Weighting w = SimTestGraphs.weighting(g);
        LocationIndex index = new LocationIndex(g);
        EdgePath route = longRoute(w, index);
        AtomicLong last = new AtomicLong();
        List<String> stages = new ArrayList<>();
        Progress p = (stage, done, total) -> {
            synchronized (stages) {
                stages.add(stage);
                last.set(Math.max(last.get(), done));
            }
        };
        RouteSimulation sim = new RoadblockSimulator(w, new EdgeLocator(index),
                SimTestGraphs.settings(20, 30, PenaltyModel.DISCOVERED, DetourMethod.FAST, 3)).simulate(route, p);
        assertThat(last.get()).isEqualTo(sim.samples().size());
        assertThat(stages).contains("preparing routes", "simulating roadblocks", "roadblock simulation done");
    }

    @Test
    void cancelStopsTheWorkAtTheBlocksInFlight() {
        Graph g = SimTestGraphs.randomGrid(11, 80, 60);
        Weighting w = SimTestGraphs.weighting(g);
        LocationIndex index = new LocationIndex(g);
        EdgePath route = longRoute(w, index);
        int threads = 2;
        AtomicLong cancelledAtDone = new AtomicLong(-1);
        AtomicLong maxDone = new AtomicLong();
        AtomicLong total = new AtomicLong();
        Progress p = new Progress() {
            @Override
            public synchronized void update(String stage, long done, long all) {
                if (!stage.startsWith("simulating")) {
                    return;
                }
                total.set(all);
                maxDone.set(Math.max(maxDone.get(), done));
                if (done >= 2 && cancelledAtDone.get() < 0) {
                    cancelledAtDone.set(done);
                }
            }

            @Override
            public boolean isCancelled() {
                return cancelledAtDone.get() >= 0;
            }
        };
        // one point per block (no merging), so that every block reports one point done
        RoadblockSimulator sim = new RoadblockSimulator(w, new EdgeLocator(index),
                SimTestGraphs.settings(5, 30, PenaltyModel.KNOWN, DetourMethod.FAST, threads).withMergeRuns(false));
        assertThatThrownBy(() -> sim.simulate(route, p)).isInstanceOf(Progress.CancelledException.class);
        assertThat(cancelledAtDone.get()).isGreaterThanOrEqualTo(2);
        assertThat(total.get()).as("points of the run").isGreaterThan(100);
        // no block starts after the cancel: at most the one each other worker was searching finishes
        assertThat(maxDone.get()).isLessThanOrEqualTo(cancelledAtDone.get() + threads - 1);
    }

    /** @return a route between points near opposite corners of the grid (random grids have one-way dead ends) */
    private static EdgePath longRoute(Weighting w, LocationIndex index) {
        var b = index.graph().bounds();
        double dLat = b.maxLat() - b.minLat();
        double dLon = b.maxLon() - b.minLon();
        for (int k = 0; k < 40; k++) {
            double inset = 0.02 * (k % 20);
            double flip = k < 20 ? 0 : 0.01;
            EdgePath r = SimTestGraphs.route(w, index, b.minLat() + (inset + flip) * dLat, b.minLon() + inset * dLon,
                    b.maxLat() - inset * dLat, b.maxLon() - (inset + flip) * dLon);
            if (r != null && r.lengthM() > 0.8 * Math.max(dLat * 111_000, dLon * 71_000)) {
                return r;
            }
        }
        throw new AssertionError("no long route in the test grid");
    }
}
