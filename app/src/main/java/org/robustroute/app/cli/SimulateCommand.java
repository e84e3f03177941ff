package org.robustroute.app.cli;

import java.nio.file.Path;
import org.robustroute.graph.routing.EdgePath;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import org.robustroute.app.report.PenaltyHistogramChart;
import org.robustroute.app.report.SimulatedRoute;
import org.robustroute.app.report.SimulationGeoJson;
import org.robustroute.app.report.SimulationReport;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.graph.FastestWeighting;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.alt.Alternative;
import org.robustroute.graph.alt.AlternativeConfig;
import org.robustroute.graph.alt.AlternativeRoutes;
import org.robustroute.graph.alt.AlternativeSet;
import org.robustroute.graph.index.LocationIndex;
import org.robustroute.graph.osm.RoadConfig;
import org.robustroute.graph.routing.Router;
import org.robustroute.graph.routing.RoutingConfig;
import org.robustroute.graph.routing.Snap;
import org.robustroute.robustness.Conditions;
import org.robustroute.robustness.ConditionsWeighting;
import org.robustroute.robustness.config.ModelSettings;
import org.robustroute.robustness.index.RobustnessIndex;
import org.robustroute.robustness.index.RouteRobustness;
import org.robustroute.robustness.sim.DetourMethod;
import org.robustroute.robustness.sim.EdgeLocator;
import org.robustroute.robustness.sim.RoadblockSimulator;
import org.robustroute.robustness.sim.RouteSimulation;
import org.robustroute.robustness.sim.RouteStatistics;
import org.robustroute.robustness.sim.SimulationConfig;
import org.robustroute.robustness.sim.SimulationRun;
import org.robustroute.robustness.sim.SimulationSettings;
import picocli.CommandLine.ArgGroup;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.Spec;

/**
 * {@code robustroute simulate}: roadblocks along the route (and its alternatives), the detour penalty of each, the
 * statistics and re-routability of every route; a JSON report, and optionally GeoJSON and a histogram PNG.
 */
@Command(name = "simulate", mixinStandardHelpOptions = true,
        description = "Simulate roadblocks along a route and its alternatives; write a JSON report "
                + "(and GeoJSON, histogram PNG).")
public final class SimulateCommand implements Callable<Integer> {
    @Mixin
    GraphOption graph;

    @Mixin
    EndpointOptions endpoints;

    @Range(min = 0, max = 10)
    @Option(names = "--alternatives", defaultValue = "0",
            description = "also simulate up to K admissible alternatives (0 .. 10; default ${DEFAULT-VALUE})")
    int alternatives;

    /** --spacing, --radius, --model. */
    @Mixin
    RoadblockOptions roadblocks;

    /** Random sampling instead of equidistant points; exclusive with --spacing. */
    @ArgGroup(exclusive = false)
    RandomSampling random;

    static final class RandomSampling {
        @Range(min = 1, max = 1_000_000)
        @Option(names = "--random", required = true, description = "N random (Monte Carlo) sample points per route "
                + "instead of a point every --spacing metres (1 .. 1000000)")
        int points;

        @Option(names = "--seed", defaultValue = "1",
                description = "seed of the random points (default ${DEFAULT-VALUE})")
        long seed;
    }

    @Option(names = "--method", defaultValue = "fast",
            description = "fast (exact A* method) or naive (one full Dijkstra per block; for checking)")
    String method;

    @Mixin
    ConditionsOptions conditions;

    @Range(min = 0, max = 100_000)
    @Option(names = "--threads", description = "worker threads (0 .. 100000, of which at most one per processor"
            + " runs; default: config/simulation.yaml, 0 = one per processor)")
    Integer threads;

    @Option(names = "--out", required = true, description = "JSON report to write")
    Path out;

    @Option(names = "--geojson", description = "write the penalty stretches and detours as GeoJSON")
    Path geojson;

    @Option(names = "--histogram", description = "write the penalty histogram as PNG")
    Path histogram;

    @Mixin
    ConfigOption config;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() {
        if (random != null && roadblocks.spacingM() != null) {
            throw new ParameterException(spec.commandLine(), "Error: --spacing and --random are mutually exclusive "
                    + "(specify only one)");
        }
        new OutputCheck().input("--graph", graph.file()).input("--threats", conditions.threats())
                .output("--out", out).output("--geojson", geojson).output("--histogram", histogram).check();
        Graph g = graph.load();
        ConfigSource cs = config.source();
        Setup setup = Setup.of(g, cs, conditions);
        SimulationSettings s = settings(cs);
        LocationIndex index = new LocationIndex(g);
        Snap a = RouteCommand.snap(index, setup.weighting, "--from", endpoints.from(), setup.routing);
        Snap b = RouteCommand.snap(index, setup.weighting, "--to", endpoints.to(), setup.routing);
        // placed with every destination-only road open; routed and simulated with them open only around the ends
        setup = setup.withEnds(a, b);
        List<String> labels = new ArrayList<>();
        List<EdgePath> paths = routes(setup, cs, a, b, labels);
        ConsoleProgress progress = new ConsoleProgress(System.err);
        SimulationRun run = new RoadblockSimulator(setup.weighting, new EdgeLocator(index), s)
                .simulate(paths, progress);
        progress.finishLine();
        List<SimulatedRoute> routes = new ArrayList<>();
        for (int i = 0; i < paths.size(); i++) {
            RouteSimulation sim = run.routes().get(i);
            routes.add(new SimulatedRoute(labels.get(i), sim, index(setup, cs, sim)));
        }
        Map<String, String> about = new LinkedHashMap<>();
        about.put("graph", graph.file().toString());
        about.put("from", endpoints.from());
        about.put("to", endpoints.to());
        about.put("weighting", setup.weighting.name());
        about.put("penalty_unit", "s");
        SimulationReport.write(out, about, routes, run);
        if (geojson != null) {
            SimulationGeoJson.write(geojson, routes, run);
        }
        if (histogram != null) {
            PenaltyHistogramChart.write(histogram, routes, s.histogramBins());
        }
        print(routes, s);
        return 0;
    }

    private SimulationSettings settings(ConfigSource cs) {
        SimulationSettings s = roadblocks.applyRadiusAndModel(SimulationConfig.load(cs));
        try {
            if (roadblocks.spacingM() != null) {
                s = s.withSpacing(roadblocks.spacingM());
            }
            if (random != null) {
                if (random.points <= 0) {
                    throw new DataException("--random " + random.points + ": give a positive number of "
                            + "sample points");
                }
                s = s.withRandom(random.points, random.seed);
            }
            if (threads != null) {
                s = s.withThreads(threads);
            }
            s = s.withMethod(switch (method.toLowerCase(Locale.ROOT)) {
                case "fast" -> DetourMethod.FAST;
                case "naive" -> DetourMethod.NAIVE;
                default -> throw new DataException("--method '" + method + "': use fast or naive");
            });
        } catch (IllegalArgumentException e) {
            throw new DataException(e.getMessage());
        }
        return s;
    }

    private List<EdgePath> routes(Setup setup, ConfigSource cs, Snap a, Snap b,
                                                            List<String> labels) {
        List<EdgePath> paths = new ArrayList<>();
        if (alternatives > 0) {
            AlternativeSet set = new AlternativeRoutes(setup.weighting,
                    AlternativeConfig.load(cs).withMaxRoutes(alternatives + 1)).find(a, b);
            if (set.found()) {
                for (int i = 0; i < set.routes().size(); i++) {
                    Alternative alt = set.routes().get(i);
                    paths.add(alt.path());
                    labels.add(i == 0 ? "best" : "alternative " + i);
                }
            }
        } else {
            EdgePath p = new Router(setup.weighting, setup.routing.algorithm(),
                    setup.routing.activeLandmarks()).route(a, b);
            if (p != null) {
                paths.add(p);
                labels.add("best");
            }
        }
        if (paths.isEmpty()) {
            throw new DataException("no route from " + endpoints.from() + " to " + endpoints.to() + " in "
                    + graph.file()
                    + ": the points lie in parts of the graph that do not connect"
                    + (setup.conditions ? " under this vehicle and weather" : ""));
        }
        if (paths.get(0).isEmpty()) {
            throw new DataException("--from " + endpoints.from() + " and --to " + endpoints.to()
                    + " snap to the same point: nothing to simulate");
        }
        return paths;
    }

    static RobustnessIndex index(Setup setup, ConfigSource cs, RouteSimulation sim) {
        if (setup.weighting instanceof ConditionsWeighting cw) {
            return RouteRobustness.evaluate(sim.route(), cw).with(sim.rerouteFactor());
        }
        // without a vehicle model only the re-routability factor is known
        return RobustnessIndex.combine(List.of(sim.rerouteFactor()), ModelSettings.load(cs).combination());
    }

    private static void print(List<SimulatedRoute> routes, SimulationSettings s) {
        System.out.printf(Locale.ROOT, "roadblock simulation: %s model, radius %.0f m, %s%n", s.model().cliName(),
                s.radiusM(), s.isRandom() ? s.randomPoints() + " random points per route (seed " + s.seed() + ")"
                        : "a point every " + CliSupport.formatLength(s.spacingM()));
        for (SimulatedRoute r : routes) {
            RouteStatistics st = r.simulation().statistics();
            System.out.printf(Locale.ROOT, "%s: %s, %s; %d points, mean penalty %s, P90 %s, max %s, cut at %d points;"
                            + " re-routable within %.0f min: %.1f %% of the length; success probability %s,"
                            + " robustness index %.3f%n",
                    r.label(), CliSupport.formatLength(r.simulation().lengthM()),
                    CliSupport.formatDuration(r.simulation().routeCost()), st.points(),
                    CliSupport.formatDuration(st.mean()), st.p90() == Double.POSITIVE_INFINITY ? "cut"
                            : CliSupport.formatDuration(st.p90()), CliSupport.formatDuration(st.maxFinite()),
                    st.cutPoints(), s.toleranceS() / 60, 100 * st.reroutability(),
                    r.index() == null || r.index().factor("bearing") == null ? "n/a (no vehicle model)"
                            : String.format(Locale.ROOT, "%.3f", r.index().successProbability()),
                    r.index() == null ? Double.NaN : r.index().value());
            if (!Double.isNaN(st.ciLow())) {
                System.out.printf(Locale.ROOT, "  mean penalty 95 %% CI: %.1f .. %.1f s%n", st.ciLow(), st.ciHigh());
            }
        }
    }

    /** The weighting and routing defaults of a simulation run; shared with {@code bench simulate}. */
    static final class Setup {
        final Weighting weighting;
        final RoutingConfig routing;
        final boolean conditions;

        Setup(Weighting weighting, RoutingConfig routing, boolean conditions) {
            this.weighting = weighting;
            this.routing = routing;
            this.conditions = conditions;
        }

        /**
         * @return this setup for a route between the snapped points: destination-only roads open only in the zones
         * around them (GraphHopper's and OSRM's rule)
         */
        Setup withEnds(Snap... ends) {
            int[] edges = java.util.Arrays.stream(ends).mapToInt(Snap::edge).toArray();
            if (weighting instanceof ConditionsWeighting c) {
                return new Setup(c.withDestinationsAt(edges), routing, conditions);
            }
            if (weighting instanceof org.robustroute.graph.rules.RulesWeighting r) {
                return new Setup(r.withEnds(edges), routing, conditions);
            }
            return this;
        }

        /** Plain fastest routing, or the vehicle + weather model (and threats) when any of them is named. */
        static Setup of(Graph g, ConfigSource cs, ConditionsOptions options) {
            RoutingConfig rc = RoutingConfig.load(cs);
            if (options.requested()) {
                Conditions c = options.load(cs);
                return new Setup(new ConditionsWeighting(g, RoadConfig.load(cs), c), rc, true);
            }
            // the default vehicle's road rules bind plain routing too (limits, access, barriers, turn bans)
            org.robustroute.graph.rules.VehicleProfile rules = org.robustroute.robustness.config.VehicleLoader
                    .load(cs, org.robustroute.robustness.config.VehicleLoader.DEFAULT).roadRules();
            return new Setup(new org.robustroute.graph.rules.RulesWeighting(new FastestWeighting(g, RoadConfig.load(cs),
                    rc.topSpeedKmh(), rc.offRoadSpeedKmh()), new org.robustroute.graph.rules.RuleVerdicts(g, rules)),
                    rc, false);
        }
    }
}
