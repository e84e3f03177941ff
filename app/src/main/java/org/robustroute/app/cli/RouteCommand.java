package org.robustroute.app.cli;

import java.nio.file.Path;
import org.robustroute.graph.routing.EdgePath;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.graph.FastestWeighting;
import org.robustroute.graph.Graph;
import org.robustroute.graph.ShortestWeighting;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.rules.RouteRules;
import org.robustroute.graph.rules.RuleVerdicts;
import org.robustroute.graph.rules.RulesWeighting;
import org.robustroute.graph.alt.Alternative;
import org.robustroute.graph.alt.AlternativeConfig;
import org.robustroute.graph.alt.AlternativeParams;
import org.robustroute.graph.alt.AlternativeRoutes;
import org.robustroute.graph.alt.AlternativeSet;
import org.robustroute.graph.alt.ParetoGaps;
import org.robustroute.graph.alt.ParetoRoute;
import org.robustroute.graph.alt.ParetoRoutes;
import org.robustroute.graph.index.LocationIndex;
import org.robustroute.graph.routing.AlgorithmKind;
import org.robustroute.graph.routing.Router;
import org.robustroute.graph.routing.RoutingConfig;
import org.robustroute.graph.routing.Snap;
import org.robustroute.robustness.index.RobustEnoughRoute;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/** {@code robustroute route}: the fastest (or shortest) route between two points, optionally via others. */
@Command(name = "route", mixinStandardHelpOptions = true,
        description = "Route between two points on a graph file and print length, time and the roads taken.")
public final class RouteCommand implements Callable<Integer> {
    @Mixin
    GraphOption graph;

    @Mixin
    EndpointOptions endpoints;

    @Option(names = "--via", description = "via point as LAT,LON; repeat for several, in order")
    List<String> via = new ArrayList<>();

    @Option(names = "--algorithm", description = "dijkstra, bidijkstra, astar, biastar, alt or bialt (landmarks; default:"
            + " config/routing.yaml)")
    String algorithm;

    @Option(names = "--weighting", defaultValue = "fastest", description = "fastest or shortest (default: ${DEFAULT-VALUE})")
    String weighting;

    @Option(names = "--geojson", description = "write the route as GeoJSON to this file")
    Path geojson;

    @Option(names = "--gpx", description = "write the route as GPX to this file")
    Path gpx;

    @Mixin
    ConfigOption config;

    @Range(min = 0, max = 10)
    @Option(names = "--alternatives", defaultValue = "0",
            description = "also find up to K admissible alternatives to the best route (0 .. 10; default"
                    + " ${DEFAULT-VALUE})")
    int alternatives;

    @Range(min = 1, max = 10)
    @Option(names = "--max-stretch", description = "alternatives cost at most C times the best (1 .. 10; default 1.4)")
    Double maxStretch;

    @Range(min = 0, max = 1)
    @Option(names = "--max-share", description = "alternatives share at most G of their length with each other "
            + "(0 .. 1; default 0.6)")
    Double maxShare;

    /** With any of them, routes use the conditions and print their robustness index. */
    @Mixin
    ConditionsOptions conditionOptions;

    @Range(min = 0, max = 1)
    @Option(names = "--min-success", paramLabel = "P", description = "with the vehicle model: the success probability"
            + " (slope x bearing x exposure) the default route must reach, 0 .. 1; the fastest route reaching it is"
            + " taken, else the most robust (default: default_route.min_success_probability of"
            + " config/robustness.yaml)")
    Double minSuccess;

    @Option(names = "--pareto", description = "print the supported Pareto front of time against robustness: the "
            + "fastest, the most robust and the distinct trade-offs, no two closer than the gaps of "
            + "config/pareto.yaml (needs the vehicle and weather model; without --vehicle/--weather the defaults "
            + "radar-truck and dry-summer are used)")
    boolean pareto;

    /** The conditions weighting when --vehicle, --weather or --threats is given, else null. */
    private org.robustroute.robustness.ConditionsWeighting conditions;

    /** The road rules decided for the vehicle. */
    private RuleVerdicts verdicts;

    @Override
    public Integer call() {
        new OutputCheck().input("--graph", graph.file()).input("--threats", conditionOptions.threats())
                .output("--geojson", geojson).output("--gpx", gpx).check();
        RouteSettings.Ahead ahead = RouteSettings.Ahead.readAhead(config, conditionOptions, conditionsWanted());
        Graph g = graph.load();
        RouteSettings settings = ahead.get();
        ConfigSource cs = settings.source();
        RoutingConfig rc = settings.routing();
        RulesWeighting rules = new RulesWeighting(weighting(g, settings), roadRules(g, settings));
        AlgorithmKind kind = algorithm != null ? AlgorithmKind.parse(algorithm) : rc.algorithm();
        // only the given points are snapped: an index of their neighbourhood, not of every edge of a large graph
        List<String> texts = new ArrayList<>();
        texts.add(endpoints.from());
        texts.addAll(via);
        texts.add(endpoints.to());
        double[] latLon = new double[2 * texts.size()];
        for (int i = 0; i < texts.size(); i++) {
            double[] ll = CliSupport.parseLatLon(i == 0 ? "--from" : i == texts.size() - 1 ? "--to" : "--via",
                    texts.get(i));
            latLon[2 * i] = ll[0];
            latLon[2 * i + 1] = ll[1];
        }
        LocationIndex index = LocationIndex.forSnaps(g, rc.snapMaxDistanceM(), latLon);
        List<Snap> points = new ArrayList<>();
        // a route may start or end on a destination-only street: the ends are placed with those open
        Weighting placing = rules.withAllDestinationsOpen();
        points.add(snap(index, placing, "--from", endpoints.from(), rc));
        for (String v : via) {
            points.add(snap(index, placing, "--via", v, rc));
        }
        points.add(snap(index, placing, "--to", endpoints.to(), rc));
        Weighting w = rules.withEnds(points.stream().mapToInt(Snap::edge).toArray());
        if (pareto) {
            if (!via.isEmpty() || alternatives > 0) {
                throw new DataException("--pareto cannot be combined with --via or --alternatives: the front is "
                        + "searched between a start and a destination");
            }
            printPareto(points.get(0), points.get(1), ParetoGaps.load(cs));
            return 0;
        }
        if (alternatives > 0) {
            if (!via.isEmpty()) {
                throw new DataException("--alternatives and --via cannot be combined: alternatives are searched "
                        + "between a start and a destination");
            }
            printAlternatives(w, cs, points.get(0), points.get(1));
            return 0;
        }
        if (conditions != null && via.isEmpty() && weighting.equalsIgnoreCase("fastest")) {
            printRobustEnough(points.get(0), points.get(1));
            return 0;
        }
        Router router = new Router(w, kind, rc.activeLandmarks());
        EdgePath p = router.routeVia(points);
        if (p == null) {
            throw new DataException("no route from " + endpoints.from() + " to " + endpoints.to()
                    + (via.isEmpty() ? "" : " via " + via)
                    + " in " + graph.file() + ": the points lie in parts of the graph that do not connect");
        }
        System.out.printf(Locale.ROOT, "route (%s, %s): %s, %s, %d nodes settled%n", w.name(), kind.cliName(),
                CliSupport.formatLength(p.lengthM()), CliSupport.formatDuration(p.timeS()), p.visitedNodes());
        System.out.print(RouteDescription.format(p));
        System.out.print(RouteConditions.describe(conditions, p));
        System.out.print(rulesOf(p));
        RouteExports.write(List.of(p), List.of("route"), geojson, gpx);
        return 0;
    }

    /** The default route under conditions: the fastest whose success probability reaches the target. */
    private void printRobustEnough(Snap a, Snap b) {
        var s = conditions.conditions().settings();
        double target = minSuccess != null ? minSuccess : s.defaultRouteMinSuccess();
        if (!(target >= 0 && target <= 1)) {
            throw new DataException("--min-success " + target + " is outside the allowed range 0 .. 1");
        }
        RobustEnoughRoute.Choice c = RobustEnoughRoute.choose(conditions.withDestinationsAt(a.edge(), b.edge()), a, b,
                target, s.defaultRouteCandidates());
        if (c == null) {
            throw new DataException("no route from " + endpoints.from() + " to " + endpoints.to() + " in "
                    + graph.file() + " for this vehicle and weather");
        }
        EdgePath p = c.chosen().path();
        System.out.printf(Locale.ROOT, "route (%s, robust enough): %s, %s%n", conditions.name(),
                CliSupport.formatLength(p.lengthM()), CliSupport.formatDuration(p.timeS()));
        System.out.println(c.message());
        System.out.print(RouteDescription.format(p));
        System.out.print(RouteConditions.describe(conditions, p));
        System.out.print(rulesOf(p));
        java.util.Map<String, Object> f = new java.util.LinkedHashMap<>();
        f.put("target_success_probability", target);
        f.put("reaches_target", c.reachesTarget());
        RouteConditions.addFigures(conditions, p, f);
        RouteExports.write(RouteExports.of(List.of(p), List.of("route"), List.of(f)), geojson, gpx);
    }

    private void printPareto(Snap a, Snap b, ParetoGaps gaps) {
        List<ParetoRoute> front = new ParetoRoutes(conditions.withDestinationsAt(a.edge(), b.edge()), gaps).front(a, b);
        if (front.isEmpty()) {
            throw new DataException("no route from " + endpoints.from() + " to " + endpoints.to() + " in "
                    + graph.file()
                    + " for this vehicle and weather");
        }
        List<EdgePath> paths = new ArrayList<>();
        List<String> labels = new ArrayList<>();
        List<java.util.Map<String, Object>> figures = new ArrayList<>();
        int tradeOff = 0;
        for (ParetoRoute r : front) {
            String label = switch (r.kind()) {
                case FASTEST -> "fastest";
                case MOST_ROBUST -> "most robust";
                case TRADE_OFF -> "trade-off " + (++tradeOff);
            };
            // the exact success probability (ground units), not the search's edge-additive estimate
            double success = org.robustroute.robustness.index.RouteRobustness.evaluate(r.path(), conditions)
                    .successProbability();
            System.out.printf(Locale.ROOT, "%s: %s, %s (%.1f s), success probability %.4f, lambda %.1f s%n", label,
                    CliSupport.formatLength(r.path().lengthM()), CliSupport.formatDuration(r.timeS()), r.timeS(),
                    success, r.lambda());
            System.out.print(RouteDescription.format(r.path()));
            System.out.print(RouteConditions.describe(conditions, r.path()));
            System.out.print(rulesOf(r.path()));
            paths.add(r.path());
            labels.add(label);
            java.util.Map<String, Object> f = new java.util.LinkedHashMap<>();
            f.put("lambda_s", r.lambda());
            RouteConditions.addFigures(conditions, r.path(), f);
            figures.add(f);
        }
        System.out.printf(Locale.ROOT, "%d route(s) on the time vs robustness front%n", front.size());
        RouteExports.write(RouteExports.of(paths, labels, figures), geojson, gpx);
    }

    private void printAlternatives(Weighting w, ConfigSource configSource, Snap a, Snap b) {
        AlternativeParams params = AlternativeConfig.load(configSource).withMaxRoutes(alternatives + 1);
        if (maxStretch != null) {
            params = params.withMaxStretch(maxStretch);
        }
        if (maxShare != null) {
            params = params.withMaxShare(maxShare);
        }
        AlternativeSet set = new AlternativeRoutes(w, params).find(a, b);
        if (!set.found()) {
            throw new DataException("no route from " + endpoints.from() + " to " + endpoints.to() + " in "
                    + graph.file()
                    + ": the points lie in parts of the graph that do not connect");
        }
        List<EdgePath> paths = new ArrayList<>();
        List<String> labels = new ArrayList<>();
        List<java.util.Map<String, Object>> figures = new ArrayList<>();
        for (int i = 0; i < set.routes().size(); i++) {
            Alternative alt = set.routes().get(i);
            String label = i == 0 ? "best" : "alternative " + i;
            System.out.printf(Locale.ROOT, "%s: %s, %s, stretch %.3f, sharing with best %.0f %%, locally optimal %s%n",
                    label, CliSupport.formatLength(alt.lengthM()), CliSupport.formatDuration(alt.timeS()),
                    alt.stretch(), 100 * alt.sharingWithBest(), alt.locallyOptimal() ? "yes" : "no");
            System.out.print(RouteDescription.format(alt.path()));
            System.out.print(RouteConditions.describe(conditions, alt.path()));
            System.out.print(rulesOf(alt.path()));
            paths.add(alt.path());
            labels.add(label);
            java.util.Map<String, Object> f = new java.util.LinkedHashMap<>();
            f.put("stretch", alt.stretch());
            f.put("sharing_with_best", alt.sharingWithBest());
            f.put("locally_optimal", alt.locallyOptimal());
            RouteConditions.addFigures(conditions, alt.path(), f);
            figures.add(f);
        }
        System.out.printf(Locale.ROOT, "%d alternative(s) within stretch %.2f and sharing %.2f%n",
                set.alternativeCount(), params.maxStretch(), params.maxShare());
        RouteExports.write(RouteExports.of(paths, labels, figures), geojson, gpx);
    }

    /** @return true when the route runs with the conditions weighting (a vehicle, weather, threats or its figures) */
    private boolean conditionsWanted() {
        return pareto || conditionOptions.requested() || minSuccess != null;
    }

    private Weighting weighting(Graph g, RouteSettings s) {
        RoutingConfig rc = s.routing();
        Weighting time = new FastestWeighting(g, s.roads(), rc.topSpeedKmh(), rc.offRoadSpeedKmh());
        if (s.conditions() != null) {
            conditions = new org.robustroute.robustness.ConditionsWeighting(g, s.roads(), s.conditions());
            time = conditions;
        }
        return switch (weighting.toLowerCase(Locale.ROOT)) {
            case "fastest" -> time;
            case "shortest" -> new ShortestWeighting(time);
            default -> throw new DataException("--weighting '" + weighting + "': use fastest or shortest");
        };
    }

    /** The road rules of the vehicle (--vehicle, default radar-truck): they bind every route, with or without the model. */
    private RuleVerdicts roadRules(Graph g, RouteSettings s) {
        verdicts = new RuleVerdicts(g, s.vehicle().roadRules());
        return verdicts;
    }

    /** @return the limits the route passes with their margins, and the warnings, indented; empty when none */
    private String rulesOf(EdgePath p) {
        List<String> lines = RouteRules.describe(verdicts, p);
        StringBuilder sb = new StringBuilder();
        if (!lines.isEmpty()) {
            sb.append("  road rules on the route for ").append(verdicts.vehicle().name()).append(':')
                    .append(System.lineSeparator());
        }
        for (String l : lines) {
            sb.append("    ").append(l).append(System.lineSeparator());
        }
        return sb.toString();
    }

    static Snap snap(LocationIndex index, Weighting w, String option, String text, RoutingConfig rc) {
        double[] ll = CliSupport.parseLatLon(option, text);
        Snap s = index.snap(ll[0], ll[1], rc.snapMaxDistanceM(),
                e -> w.weight(e) < Double.POSITIVE_INFINITY);
        if (s == null) {
            Snap closed = index.snap(ll[0], ll[1], rc.snapMaxDistanceM());
            if (closed != null) {
                // the nearest road's reason is named: the advice differs for a rule, a threat and the weather
                throw new DataException(option + " " + text + ": the nearest roads (" + Math.round(closed.distanceM())
                        + " m away) are " + ClosedRoad.describe(w, closed.edge()) + ", and no open road lies within "
                        + (long) rc.snapMaxDistanceM() + " m; pick another point, vehicle or weather");
            }
            throw new DataException(option + " " + text + " is farther than " + (long) rc.snapMaxDistanceM()
                    + " m from every usable edge of the graph; pick a point nearer a road (graph box "
                    + w.graph().bounds() + ")");
        }
        return s;
    }
}
