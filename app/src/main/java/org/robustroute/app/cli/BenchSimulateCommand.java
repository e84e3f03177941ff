package org.robustroute.app.cli;

import org.robustroute.graph.routing.EdgePath;
import java.util.List;
import java.util.concurrent.Callable;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Progress;
import org.robustroute.graph.index.LocationIndex;
import org.robustroute.graph.routing.Router;
import org.robustroute.graph.routing.Snap;
import org.robustroute.robustness.sim.BlockVerdict;
import org.robustroute.robustness.sim.DetourMethod;
import org.robustroute.robustness.sim.EdgeLocator;
import org.robustroute.robustness.sim.RoadblockSimulator;
import org.robustroute.robustness.sim.RouteSimulation;
import org.robustroute.robustness.sim.SimulationConfig;
import org.robustroute.robustness.sim.SimulationSettings;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/**
 * {@code robustroute bench simulate}: the exact fast method against one full Dijkstra per sample point on one
 * route (default: across the North Bayreuth study area, over the Roter Main), with a check that every penalty
 * agrees to the millisecond, then the fast method on 1 and 2 threads. One JSON line per figure. Every point is
 * searched (no merging of equal blocks), so the two methods do the same number of searches.
 */
@Command(name = "simulate", mixinStandardHelpOptions = true,
        description = "Benchmark the roadblock simulation: fast exact method vs one Dijkstra per point; threads.")
public final class BenchSimulateCommand implements Callable<Integer> {
    private static final String BENCH = "simulate";
    private static final int WARM_UP_RUNS = 3;

    @Mixin
    GraphOption graph;

    @Option(names = "--from", defaultValue = "50.0400,11.6000",
            description = "start LAT,LON (default ${DEFAULT-VALUE})")
    String from;

    @Option(names = "--to", defaultValue = "49.9750,11.4900", description = "destination LAT,LON (default "
            + "${DEFAULT-VALUE})")
    String to;

    /** Metres between points when {@code --spacing} is not given: denser than the simulation's default. */
    static final double DEFAULT_SPACING_M = 25;

    @Mixin
    RoadblockOptions roadblocks;

    @Mixin
    ConditionsOptions conditions;

    @Range(min = 1, max = 100)
    @Option(names = "--repeat", defaultValue = "3", description = "timed runs per figure, the best is reported "
            + "(1 .. 100; default ${DEFAULT-VALUE})")
    int repeat;

    @Mixin
    ConfigOption config;

    @Override
    public Integer call() {
        if (repeat < 1) {
            throw new org.robustroute.graph.DataException("--repeat " + repeat + ": give 1 or more");
        }
        ConfigSource cs = config.source();
        long t0 = System.nanoTime();
        Graph g = graph.load();
        BenchJson.of(BENCH, "graph").with("file", graph.file().getFileName().toString()).with("nodes", g.liveNodeCount())
                .with("edges", g.liveEdgeCount()).with("load_s", (System.nanoTime() - t0) / 1e9).print();
        SimulateCommand.Setup setup = SimulateCommand.Setup.of(g, cs, conditions);
        double spacingM = roadblocks.spacingM() != null ? roadblocks.spacingM() : DEFAULT_SPACING_M;
        LocationIndex index = new LocationIndex(g);
        Snap a = RouteCommand.snap(index, setup.weighting, "--from", from, setup.routing);
        Snap b = RouteCommand.snap(index, setup.weighting, "--to", to, setup.routing);
        EdgePath route = new Router(setup.weighting, setup.routing.algorithm(),
                setup.routing.activeLandmarks()).route(a, b);
        if (route == null || route.isEmpty()) {
            throw new org.robustroute.graph.DataException("no route from " + from + " to " + to + " in "
                    + graph.file());
        }
        SimulationSettings s = roadblocks.applyRadiusAndModel(SimulationConfig.load(cs).withSpacing(spacingM)
                .withMergeRuns(false));
        EdgeLocator locator = new EdgeLocator(index);
        BenchJson.of(BENCH, "route").with("weighting", setup.weighting.name()).with("length_m", route.lengthM())
                .with("time_s", route.timeS()).with("at_least_8km", route.lengthM() >= 8000)
                .with("model", s.model().cliName()).with("radius_m", s.radiusM()).with("spacing_m", spacingM).print();

        SimulationSettings fast1 = s.withMethod(DetourMethod.FAST).withThreads(1);
        SimulationSettings naive1 = s.withMethod(DetourMethod.NAIVE).withThreads(1);
        Timed fast = time(setup, locator, route, fast1, true);
        Timed naive = time(setup, locator, route, naive1, false);
        int points = fast.sim.samples().size();
        BenchJson.of(BENCH, "fast_s").with("value", fast.seconds).with("points", points)
                .with("ms_per_point", 1000 * fast.seconds / points)
                .with("settled_per_point", (double) fast.sim.settledNodes() / points).print();
        BenchJson.of(BENCH, "naive_s").with("value", naive.seconds).with("points", points)
                .with("ms_per_point", 1000 * naive.seconds / points)
                .with("settled_per_point", (double) naive.sim.settledNodes() / points).print();
        BenchJson.of(BENCH, "speedup").with("value", naive.seconds / fast.seconds).print();
        agreement(fast.sim, naive.sim).print();
        for (int threads : new int[]{1, 2}) {
            SimulationSettings st = s.withMethod(DetourMethod.FAST).withThreads(threads);
            Timed t = time(setup, locator, route, st, true);
            BenchJson.of(BENCH, "fast_threads_s").with("threads", threads).with("value", t.seconds)
                    .with("points", t.sim.samples().size()).print();
        }
        SimulationSettings merged = SimulationConfig.load(cs).withSpacing(spacingM).withRadius(s.radiusM())
                .withModel(s.model()).withThreads(1);
        Timed m = time(setup, locator, route, merged, true);
        BenchJson.of(BENCH, "fast_merged_runs_s").with("threads", 1).with("value", m.seconds)
                .with("stretches", m.sim.stretches().size()).print();
        return 0;
    }

    private record Timed(double seconds, RouteSimulation sim) {
    }

    /**
     * @return the best of the repeated runs, after warm-up runs when asked (the naive method runs for tens of seconds
     * and warms itself up; it gets at most two timed runs)
     */
    private Timed time(SimulateCommand.Setup setup, EdgeLocator locator, EdgePath route,
                       SimulationSettings s, boolean warmUp) {
        RoadblockSimulator sim = new RoadblockSimulator(setup.weighting, locator, s);
        if (warmUp) {
            // the fast runs take a fraction of a second: several passes before the JIT has compiled the search
            for (int i = 0; i < WARM_UP_RUNS; i++) {
                sim.simulate(List.of(route), Progress.NONE);
            }
        }
        double best = Double.POSITIVE_INFINITY;
        RouteSimulation last = null;
        int runs = warmUp ? repeat : Math.max(1, Math.min(repeat, 2));
        for (int i = 0; i < runs; i++) {
            long t0 = System.nanoTime();
            last = sim.simulate(List.of(route), Progress.NONE).routes().get(0);
            best = Math.min(best, (System.nanoTime() - t0) / 1e9);
        }
        return new Timed(best, last);
    }

    private static BenchJson agreement(RouteSimulation fast, RouteSimulation naive) {
        int mismatches = 0;
        double maxDiff = 0;
        int cut = 0;
        for (int i = 0; i < fast.samples().size(); i++) {
            BlockVerdict a = fast.samples().get(i).verdict();
            BlockVerdict b = naive.samples().get(i).verdict();
            if (a.cut() != b.cut()) {
                mismatches++;
                continue;
            }
            if (a.cut()) {
                cut++;
                continue;
            }
            double d = Math.abs(a.penalty() - b.penalty());
            maxDiff = Math.max(maxDiff, d);
            if (d > 1e-3) {
                mismatches++;
            }
        }
        return BenchJson.of(BENCH, "penalties_agree").with("value", mismatches == 0).with("mismatches", mismatches)
                .with("max_abs_diff_s", maxDiff).with("cut_points", cut).with("tolerance_s", 1e-3);
    }
}
