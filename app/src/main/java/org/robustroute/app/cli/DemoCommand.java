package org.robustroute.app.cli;

import java.io.IOException;
import org.robustroute.graph.routing.EdgePath;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.Graph;
import org.robustroute.graph.RoadSpeeds;
import org.robustroute.graph.index.LocationIndex;
import org.robustroute.graph.osm.RoadConfig;
import org.robustroute.graph.routing.EdgePath.Segment;
import org.robustroute.graph.alt.Alternative;
import org.robustroute.graph.alt.AlternativeConfig;
import org.robustroute.graph.alt.AlternativeRoutes;
import org.robustroute.graph.alt.AlternativeSet;
import org.robustroute.app.report.PenaltyHistogramChart;
import org.robustroute.app.report.SimulatedRoute;
import org.robustroute.app.report.SimulationGeoJson;
import org.robustroute.app.report.SimulationReport;
import org.robustroute.app.gui.map.LatLon;
import org.robustroute.graph.alt.ParetoGaps;
import org.robustroute.graph.alt.ParetoRoute;
import org.robustroute.graph.alt.ParetoRoutes;
import org.robustroute.robustness.Conditions;
import org.robustroute.robustness.ConditionsWeighting;
import org.robustroute.robustness.index.RobustEnoughRoute;
import org.robustroute.robustness.index.RobustnessIndex;
import org.robustroute.robustness.index.RouteRobustness;
import org.robustroute.robustness.sim.RouteSimulation;
import org.robustroute.robustness.sim.EdgeLocator;
import org.robustroute.robustness.sim.RoadblockSimulator;
import org.robustroute.robustness.sim.RouteStatistics;
import org.robustroute.robustness.sim.SimulationConfig;
import org.robustroute.robustness.sim.SimulationRun;
import org.robustroute.robustness.sim.SimulationSettings;
import org.robustroute.graph.routing.RoutingConfig;
import org.robustroute.graph.routing.Snap;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/**
 * {@code robustroute demo}: builds (or reuses) the North Bayreuth graph and plans across the Roter Main, from a
 * start north-east of the river to a destination south-west of it, writing its results to an output folder.
 */
@Command(name = "demo", mixinStandardHelpOptions = true,
        description = "Plan across the Roter Main on the North Bayreuth data and write the results.")
public final class DemoCommand implements Callable<Integer> {
    /** Start north-east of the river (Bindlach area), degrees. */
    static final String START = "50.0300,11.5700";
    /** Destination south-west of the river (Heinersreuth area), degrees. */
    static final String DESTINATION = "49.9820,11.5000";

    /** The vehicle of the demo (config/vehicles). */
    static final String VEHICLE = "radar-truck";
    /** The weathers the demo compares (config/weather): dry ground, then wet ground that closes fields. */
    static final List<String> WEATHERS = List.of("dry-summer", "after-rain");

    @Option(names = "--data", description = "folder with the North Bayreuth files (default: $ROBUSTROUTE_DATA, "
            + "else ../shared/data beside the project)")
    Path data;

    @Option(names = "--out", defaultValue = "demo-output", description = "output folder (default: ${DEFAULT-VALUE})")
    Path out;

    @Mixin
    ConfigOption config;

    @Option(names = "--gui", description = "open the desktop application on the demo graph when done")
    boolean gui;

    @Override
    public Integer call() throws IOException, InterruptedException {
        Path dir = DataLocator.locate(data);
        Files.createDirectories(out);
        ConfigSource cs = config.source();
        RoadSpeeds speeds = RoadConfig.load(cs);
        RoutingConfig rc = RoutingConfig.load(cs);
        ConsoleProgress progress = new ConsoleProgress(System.err);

        Path graphFile = out.resolve("north-bayreuth.rrg");
        Graph g = DemoGraph.loadOrBuild(dir, graphFile, speeds, cs, progress);
        System.out.println("graph " + graphFile + ":");
        System.out.print(GraphInfo.describe(g));

        LocationIndex index = new LocationIndex(g);
        SimulationSettings settings = SimulationConfig.load(cs);
        ConditionsWeighting dry = null;
        for (String weather : WEATHERS) {
            Conditions conditions = Conditions.load(cs, VEHICLE, weather, null);
            ConditionsWeighting w = new ConditionsWeighting(g, speeds, conditions);
            dry = dry == null ? w : dry;
            planAndSimulate(w, new SimulateCommand.Setup(w, rc, true), cs, index, settings, weather, progress);
        }
        paretoFront(dry, index, rc, ParetoGaps.load(cs));
        if (gui) {
            // the window lists the demo's routes: the same alternatives between the same points
            GuiCommand.openAndWait(graphFile, dir.resolve(DataLocator.DEM), dir.resolve(DataLocator.CLASSES), cs,
                    LatLon.parse(START), LatLon.parse(DESTINATION));
        }
        return 0;
    }

    /** Alternatives under one weather, their robustness, a roadblock simulation, and the files of it all. */
    private void planAndSimulate(ConditionsWeighting w, SimulateCommand.Setup setup, ConfigSource cs,
                                 LocationIndex index, SimulationSettings settings, String weather,
                                 ConsoleProgress progress) throws IOException {
        Snap from = RouteCommand.snap(index, w, "start", START, setup.routing);
        Snap to = RouteCommand.snap(index, w, "destination", DESTINATION, setup.routing);
        // placed with every destination-only road open; planned with them open only around the ends
        w = w.withDestinationsAt(from.edge(), to.edge());
        setup = setup.withEnds(from, to);
        AlternativeSet set = new AlternativeRoutes(w, AlternativeConfig.load(cs)).find(from, to);
        if (!set.found()) {
            throw new org.robustroute.graph.DataException("demo: no route across the Roter Main for the "
                    + VEHICLE + " in " + weather + " weather; check config/ or delete the graph file to rebuild it");
        }
        System.out.printf(Locale.ROOT, "%n=== %s, weather %s: routes from %s (north-east of the Roter Main) to %s "
                + "(south-west) ===%n", VEHICLE, weather, START, DESTINATION);
        List<EdgePath> paths = new ArrayList<>();
        List<String> labels = new ArrayList<>();
        // the default route of `route --weather`: the fastest whose success probability reaches the target
        RobustEnoughRoute.Choice choice = RobustEnoughRoute.choose(w, from, to);
        System.out.println("default route: " + choice.message());
        // the default route is among the routes below unless it is another one, which is then added after them
        boolean defaultListed = set.routes().stream().anyMatch(r -> java.util.Arrays.equals(r.path().edges(),
                choice.chosen().path().edges()));
        for (int i = 0; i < set.routes().size(); i++) {
            Alternative alt = set.routes().get(i);
            String label = i == 0 ? "fastest" : "alternative " + i;
            System.out.printf(Locale.ROOT, "%n%s: %s, %s, stretch %.3f, sharing with fastest %.0f %%, off-road %s%n",
                    label, CliSupport.formatLength(alt.lengthM()), CliSupport.formatDuration(alt.timeS()),
                    alt.stretch(), 100 * alt.sharingWithBest(), CliSupport.formatLength(offRoadM(alt.path())));
            System.out.print(RouteDescription.format(alt.path()));
            System.out.println("    crosses the river on: " + bridges(alt.path()));
            List<String> rules = w.roadRules() == null ? List.of()
                    : org.robustroute.graph.rules.RouteRules.describe(w.roadRules(), alt.path());
            System.out.println("    road rules: " + (rules.isEmpty() ? "no limit, barrier or restriction on the route"
                    : String.join("; ", rules)));
            paths.add(alt.path());
            labels.add(label);
        }
        if (!defaultListed) {
            EdgePath d = choice.chosen().path();
            System.out.printf(Locale.ROOT, "%ndefault (robust enough): %s, %s, off-road %s%n",
                    CliSupport.formatLength(d.lengthM()), CliSupport.formatDuration(d.timeS()),
                    CliSupport.formatLength(offRoadM(d)));
            System.out.print(RouteDescription.format(d));
            System.out.println("    crosses the river on: " + bridges(d));
            paths.add(d);
            labels.add("default");
        }
        SimulationRun run = new RoadblockSimulator(w, new EdgeLocator(index), settings).simulate(paths, progress);
        progress.finishLine();
        List<SimulatedRoute> routes = new ArrayList<>();
        List<Map<String, Object>> figures = new ArrayList<>();
        System.out.printf(Locale.ROOT, "%nrobustness and roadblocks (%s model, a %.0f m block every %.0f m):%n",
                settings.model().cliName(), settings.radiusM(), settings.spacingM());
        for (int i = 0; i < paths.size(); i++) {
            RouteSimulation sim = run.routes().get(i);
            RobustnessIndex ri = SimulateCommand.index(setup, cs, sim);
            routes.add(new SimulatedRoute(labels.get(i), sim, ri));
            RouteStatistics st = sim.statistics();
            System.out.printf(Locale.ROOT, "    %-14s success probability %.3f, index %.3f (%s); %d blocks: mean %s,"
                            + " P90 %s, worst %s, cut %.1f %% of the length%n", labels.get(i),
                    ri.successProbability(), ri.value(), factors(ri), st.points(),
                    CliSupport.formatDuration(st.mean()), st.p90() == Double.POSITIVE_INFINITY ? "cut"
                            : CliSupport.formatDuration(st.p90()), CliSupport.formatDuration(st.maxFinite()),
                    100 * st.cutShare());
            if (ri.weakest() != null && ri.weakest().value() < 1) {
                System.out.println("        weakest: " + ri.weakest().name() + " - " + ri.weakest().reason());
            }
            Map<String, Object> f = new LinkedHashMap<>();
            f.put("success_probability", ri.successProbability());
            f.put("robustness_index", ri.value());
            f.put("penalty_mean_s", st.mean());
            f.put("penalty_p90_s", st.p90());
            f.put("penalty_max_s", st.maxFinite());
            f.put("cut_share", st.cutShare());
            f.put("reroutability", st.reroutability());
            figures.add(f);
        }
        Path dir = out.resolve(weather);
        Files.createDirectories(dir);
        Map<String, String> about = new LinkedHashMap<>();
        about.put("graph", out.resolve("north-bayreuth.rrg").toString());
        about.put("from", START);
        about.put("to", DESTINATION);
        about.put("vehicle", VEHICLE);
        about.put("weather", weather);
        about.put("default_route", choice.message());
        about.put("penalty_unit", "s");
        RouteExports.write(RouteExports.of(paths, labels, figures), dir.resolve("routes.geojson"),
                dir.resolve("routes.gpx"));
        SimulationReport.write(dir.resolve("report.json"), about, routes, run);
        SimulationGeoJson.write(dir.resolve("penalties.geojson"), routes, run);
        PenaltyHistogramChart.write(dir.resolve("histogram.png"), routes, settings.histogramBins());
        System.out.println("wrote " + dir + "/{routes.geojson, routes.gpx, report.json, penalties.geojson, "
                + "histogram.png}");
    }

    /** The supported Pareto front of time against robustness. */
    private static void paretoFront(ConditionsWeighting w, LocationIndex index, RoutingConfig rc, ParetoGaps gaps) {
        Snap from = RouteCommand.snap(index, w, "start", START, rc);
        Snap to = RouteCommand.snap(index, w, "destination", DESTINATION, rc);
        w = w.withDestinationsAt(from.edge(), to.edge());
        List<ParetoRoute> front = new ParetoRoutes(w, gaps).front(from, to);
        System.out.printf(Locale.ROOT, "%n=== time against robustness (%s, %s): %d route(s) on the front ===%n",
                VEHICLE, WEATHERS.get(0), front.size());
        for (ParetoRoute r : front) {
            // the exact figure (ground units), not the search's edge-additive estimate
            System.out.printf(Locale.ROOT, "    %-12s %7.1f s, success probability %.4f (lambda %.1f s)%n",
                    r.kind().name().toLowerCase(Locale.ROOT).replace('_', '-'), r.timeS(),
                    RouteRobustness.evaluate(r.path(), w).successProbability(), r.lambda());
        }
    }

    private static String factors(RobustnessIndex ri) {
        StringBuilder sb = new StringBuilder();
        for (org.robustroute.robustness.index.Factor f : ri.factors()) {
            if (sb.length() > 0) {
                sb.append(", ");
            }
            sb.append(f.name()).append(' ').append(String.format(Locale.ROOT, "%.3f", f.value()));
        }
        return sb.toString();
    }

    private static double offRoadM(EdgePath p) {
        double m = 0;
        for (Segment s : p.segments()) {
            if (p.graph().edgeKind(s.edge()).isOffRoad()) {
                m += s.share() * p.graph().length(s.edge());
            }
        }
        return m;
    }

    /** Names of the bridges the route takes, with their OSM way ids. */
    static String bridges(EdgePath p) {
        java.util.LinkedHashSet<String> names = new java.util.LinkedHashSet<>();
        for (Segment s : p.segments()) {
            if (p.graph().hasFlag(s.edge(), org.robustroute.graph.EdgeFlags.BRIDGE)) {
                String n = p.graph().name(s.edge());
                names.add((n != null ? n : p.graph().roadClass(s.edge()).osmValue()) + " (way "
                        + p.graph().osmWayId(s.edge()) + ")");
            }
        }
        return names.isEmpty() ? "no bridge" : String.join(", ", names);
    }
}
