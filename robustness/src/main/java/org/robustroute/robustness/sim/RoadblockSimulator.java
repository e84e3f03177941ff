package org.robustroute.robustness.sim;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicLong;
import org.robustroute.graph.Progress;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.routing.EdgePath;
import org.robustroute.graph.util.TaskFailures;

/**
 * Places roadblocks along routes and measures what each costs (DESIGN.md, section Simulation): sample points
 * equidistant or random, a circle of closed edges around each, the penalty under the {@code discovered} or
 * {@code known} model, found by the exact fast method (or the naive reference), on a thread pool over the shared
 * immutable graph.
 * <p>
 * Results do not depend on the number of threads: every block is evaluated by the same deterministic code and
 * stored at its own index. Progress reports sample points done out of all points of the run, in one stage, so the
 * listener's rate gives the time left (the console and the GUI show it); a cancel is noticed between blocks and
 * inside long searches, and ends the call with {@link Progress.CancelledException}.
 * <p>
 * The simulation uses whatever weighting it is given, so with a conditions-aware weighting (vehicle, weather) the
 * detours obey the same conditions as the routing. Routes must have been planned on the same graph; their cost is
 * re-evaluated under this weighting.
 */
public final class RoadblockSimulator {
    private final Weighting weighting;
    private final EdgeLocator locator;
    private final SimulationSettings settings;

    /**
     * @param weighting the open graph's weighting (vehicle and weather included)
     * @param locator   the spatial index of the same graph
     * @param settings  sampling, block size, model, threads, method
     */
    public RoadblockSimulator(Weighting weighting, EdgeLocator locator, SimulationSettings settings) {
        if (locator.graph() != weighting.graph()) {
            throw new IllegalArgumentException("the edge locator indexes another graph than the weighting's");
        }
        this.weighting = weighting;
        this.locator = locator;
        this.settings = settings;
    }

    /** @return the settings */
    public SimulationSettings settings() {
        return settings;
    }

    /** Simulates one route; its colour values are normalised by its own worst finite penalty. */
    public RouteSimulation simulate(EdgePath route, Progress progress) {
        return simulate(List.of(route), progress).routes().get(0);
    }

    /**
     * Simulates every route and puts them on one colour scale.
     *
     * @throws Progress.CancelledException when the progress was cancelled
     * @throws IllegalArgumentException    for an empty route or one the weighting cannot drive
     */
    public SimulationRun simulate(List<EdgePath> routes, Progress progress) {
        int threads = settings.effectiveThreads();
        ExecutorService pool = Executors.newFixedThreadPool(threads, r -> {
            Thread t = new Thread(r, "roadblock-simulation");
            t.setDaemon(true);
            return t;
        });
        try {
            progress.update("preparing routes", 0, routes.size());
            // each route's backward tree is one full search: one route per thread
            RouteContext[] contexts = new RouteContext[routes.size()];
            AtomicInteger prepared = new AtomicInteger();
            parallelFor(pool, threads, routes.size(), (worker, i) -> {
                contexts[i] = new RouteContext(routes.get(i), weighting, settings.method() == DetourMethod.FAST);
                progress.update("preparing routes", prepared.incrementAndGet(),
                        routes.size());
            }, progress);
            List<List<SamplePoint>> samples = new ArrayList<>();
            long total = 0;
            for (RouteContext ctx : contexts) {
                List<SamplePoint> pts = settings.isRandom()
                        ? Sampler.random(ctx, settings.randomPoints(), settings.seed())
                        : Sampler.equidistant(ctx, settings.spacingM());
                samples.add(pts);
                total += pts.size();
            }
            // no more workers than sample points: each holds search arrays the size of the graph
            DetourSolver[] solvers = new DetourSolver[(int) Math.max(1, Math.min(threads, total))];
            for (int w = 0; w < solvers.length; w++) {
                solvers[w] = newSolver(progress);
            }
            Counter counter = new Counter(total);
            // one stage over all routes, so a listener's rate and time-left estimate span the whole run
            String stage = "simulating roadblocks" + (contexts.length > 1 ? " on " + contexts.length + " routes" : "");
            List<RouteSimulation> out = new ArrayList<>();
            for (int i = 0; i < contexts.length; i++) {
                out.add(simulateRoute(contexts[i], samples.get(i), pool, solvers, stage, counter, progress));
            }
            progress.update("roadblock simulation done", total, total);
            return new SimulationRun(out);
        } finally {
            pool.shutdownNow();
        }
    }

    /**
     * Evaluates one block on one route (a click on the map, a polygon block) with the configured model and method.
     */
    public BlockVerdict evaluate(EdgePath route, Roadblock block) {
        RouteContext ctx = new RouteContext(route, weighting, settings.method() == DetourMethod.FAST);
        return BlockEvaluator.evaluate(ctx, block, locator.closedEdges(block), settings.model(),
                newSolver(Progress.NONE));
    }

    private DetourSolver newSolver(Progress progress) {
        return settings.method() == DetourMethod.FAST
                ? new FastDetourSolver(weighting.graph(), progress)
                : new NaiveDetourSolver(weighting, progress);
    }

    private RouteSimulation simulateRoute(RouteContext ctx, List<SamplePoint> points, ExecutorService pool,
                                          DetourSolver[] solvers, String stage, Counter counter, Progress progress) {
        int n = points.size();
        int[][] closed = new int[n][];
        parallelFor(pool, solvers.length, n, (worker, k) -> {
            SamplePoint p = points.get(k);
            closed[k] = locator.closedEdges(new CircleBlock(p.lat(), p.lon(), settings.radiusM()));
        }, progress);
        List<int[]> units = units(ctx, closed);
        BlockVerdict[] verdicts = new BlockVerdict[units.size()];
        parallelFor(pool, solvers.length, units.size(), (worker, u) -> {
            int first = units.get(u)[0];
            SamplePoint p = points.get(first);
            Roadblock block = new CircleBlock(p.lat(), p.lon(), settings.radiusM());
            verdicts[u] = BlockEvaluator.evaluate(ctx, block, closed[first], settings.model(), solvers[worker]);
            counter.report(stage, units.get(u)[1] - first + 1, progress);
        }, progress);
        List<SampleResult> results = new ArrayList<>(n);
        for (int u = 0; u < units.size(); u++) {
            for (int k = units.get(u)[0]; k <= units.get(u)[1]; k++) {
                BlockVerdict v = verdicts[u];
                if (k != units.get(u)[0]) {
                    v = new BlockVerdict(closed[k], v.affected(), v.penalty(), v.cut(), v.rerouteAlongM(), v.detour(),
                            0);
                }
                results.add(new SampleResult(points.get(k), v));
            }
        }
        RouteStatistics stats = RouteStatistics.of(results, settings.toleranceS(), settings.histogramBins(),
                settings.isRandom() ? settings.confidenceZ() : Double.NaN);
        return new RouteSimulation(ctx, results, stretches(results), stats, settings);
    }

    /** A task over an index, told which worker (0 .. threads-1) runs it so it can use that worker's solver. */
    @FunctionalInterface
    private interface IndexTask {
        void run(int worker, int index);
    }

    /**
     * Runs the task for every index 0 .. n-1 on the pool, each worker pulling the next index, and waits. Results go
     * to the index's own slot, so they do not depend on the number of threads or on scheduling. A cancel is checked
     * before every index; the first failure stops the other workers and is rethrown.
     */
    private static void parallelFor(ExecutorService pool, int threads, int n, IndexTask task, Progress progress) {
        AtomicInteger next = new AtomicInteger();
        AtomicBoolean stop = new AtomicBoolean();
        List<Future<?>> futures = new ArrayList<>();
        for (int w = 0; w < Math.min(threads, Math.max(1, n)); w++) {
            int worker = w;
            futures.add(pool.submit(() -> {
                try {
                    while (!stop.get()) {
                        progress.checkCancelled();
                        int i = next.getAndIncrement();
                        if (i >= n) {
                            return;
                        }
                        task.run(worker, i);
                    }
                } catch (RuntimeException | Error e) {
                    stop.set(true);
                    throw e;
                }
            }));
        }
        for (Future<?> f : futures) {
            try {
                f.get();
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                stop.set(true);
                throw new Progress.CancelledException();
            } catch (ExecutionException e) {
                stop.set(true);
                throw TaskFailures.unwrap(e);
            }
        }
    }

    /**
     * Groups consecutive points into units searched once: with merging on, points closing exactly the same edges
     * share a verdict, except on the route's first and last segment and on partial segments (via points), where
     * the block's exact position still matters (whether it holds the start or the destination, which piece of a
     * split edge it touches) and every point is its own unit.
     */
    private List<int[]> units(RouteContext ctx, int[][] closed) {
        int last = ctx.segments.size() - 1;
        int[] partial = java.util.stream.IntStream.rangeClosed(0, last)
                .filter(i -> i == 0 || i == last || ctx.segments.get(i).from() > 0 || ctx.segments.get(i).to() < 1)
                .map(i -> ctx.segments.get(i).edge()).sorted().distinct().toArray();
        List<int[]> units = new ArrayList<>();
        int n = closed.length;
        int k = 0;
        while (k < n) {
            int end = k;
            if (settings.mergeRuns() && !touchesAny(closed[k], partial)) {
                while (end + 1 < n && Arrays.equals(closed[end + 1], closed[k])) {
                    end++;
                }
            }
            units.add(new int[]{k, end});
            k = end + 1;
        }
        return units;
    }

    private static boolean touchesAny(int[] closedSorted, int[] edges) {
        for (int e : edges) {
            if (Arrays.binarySearch(closedSorted, e) >= 0) {
                return true;
            }
        }
        return false;
    }

    private static List<Stretch> stretches(List<SampleResult> results) {
        List<Stretch> out = new ArrayList<>();
        int k = 0;
        while (k < results.size()) {
            int end = k;
            BlockVerdict v = results.get(k).verdict();
            while (end + 1 < results.size() && results.get(end + 1).verdict().sameOutcome(v)) {
                end++;
            }
            out.add(new Stretch(results.get(k).point().fromM(), results.get(end).point().toM(), k, end, v));
            k = end + 1;
        }
        return out;
    }

    /** Sample points done over all routes of the run. */
    private static final class Counter {
        private final long total;
        private final AtomicLong done = new AtomicLong();

        Counter(long total) {
            this.total = total;
        }

        void report(String stage, int points, Progress progress) {
            progress.update(stage, done.addAndGet(points), total);
        }
    }
}
