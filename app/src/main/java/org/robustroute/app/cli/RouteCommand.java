package org.robustroute.app.cli;

import java.nio.file.Path;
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
import org.robustroute.graph.index.LocationIndex;
import org.robustroute.graph.osm.RoadConfig;
import org.robustroute.graph.routing.AlgorithmKind;
import org.robustroute.graph.routing.Path.Segment;
import org.robustroute.graph.routing.Router;
import org.robustroute.graph.routing.RoutingConfig;
import org.robustroute.graph.routing.Snap;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/** {@code robustroute route}: the fastest (or shortest) route between two points, optionally via others. */
@Command(name = "route", mixinStandardHelpOptions = true,
        description = "Route between two points on a graph file and print length, time and the roads taken.")
public final class RouteCommand implements Callable<Integer> {
    @Option(names = "--graph", required = true, description = "graph file (.rrg)")
    Path graph;

    @Option(names = "--from", required = true, description = "start as LAT,LON (degrees)")
    String from;

    @Option(names = "--to", required = true, description = "destination as LAT,LON (degrees)")
    String to;

    @Option(names = "--via", description = "via point as LAT,LON; repeat for several, in order")
    List<String> via = new ArrayList<>();

    @Option(names = "--algorithm", description = "dijkstra, bidijkstra or astar (default: config/routing.yaml)")
    String algorithm;

    @Option(names = "--weighting", defaultValue = "fastest", description = "fastest or shortest (default: ${DEFAULT-VALUE})")
    String weighting;

    @Option(names = "--geojson", description = "write the route as GeoJSON to this file")
    Path geojson;

    @Option(names = "--gpx", description = "write the route as GPX to this file")
    Path gpx;

    @Option(names = "--config", description = "directory overriding the packaged config/ defaults")
    Path config;

    @Override
    public Integer call() {
        Graph g = CliSupport.loadGraph(graph);
        ConfigSource cs = config != null ? new ConfigSource(config) : ConfigSource.defaults();
        RoutingConfig rc = RoutingConfig.load(cs);
        Weighting w = weighting(g, cs, rc);
        AlgorithmKind kind = algorithm != null ? AlgorithmKind.parse(algorithm) : rc.algorithm();
        LocationIndex index = new LocationIndex(g);
        List<Snap> points = new ArrayList<>();
        points.add(snap(index, w, "--from", from, rc));
        for (String v : via) {
            points.add(snap(index, w, "--via", v, rc));
        }
        points.add(snap(index, w, "--to", to, rc));
        Router router = new Router(w, kind);
        org.robustroute.graph.routing.Path p = router.routeVia(points);
        if (p == null) {
            throw new DataException("no route from " + from + " to " + to + (via.isEmpty() ? "" : " via " + via)
                    + " in " + graph + ": the points lie in parts of the graph that do not connect");
        }
        System.out.printf(Locale.ROOT, "route (%s, %s): %s, %s, %d nodes settled%n", w.name(), kind.cliName(),
                CliSupport.formatLength(p.lengthM()), CliSupport.formatDuration(p.timeS()), p.visitedNodes());
        System.out.print(RouteDescription.format(p));
        RouteExports.write(List.of(p), List.of("route"), geojson, gpx);
        return 0;
    }

    private Weighting weighting(Graph g, ConfigSource cs, RoutingConfig rc) {
        Weighting time = new FastestWeighting(g, RoadConfig.load(cs), rc.topSpeedKmh(), rc.offRoadSpeedKmh());
        return switch (weighting.toLowerCase(Locale.ROOT)) {
            case "fastest" -> time;
            case "shortest" -> new ShortestWeighting(time);
            default -> throw new DataException("--weighting '" + weighting + "': use fastest or shortest");
        };
    }

    static Snap snap(LocationIndex index, Weighting w, String option, String text, RoutingConfig rc) {
        double[] ll = CliSupport.parseLatLon(option, text);
        Snap s = index.snap(ll[0], ll[1], rc.snapMaxDistanceM(),
                e -> w.weight(e) < Double.POSITIVE_INFINITY);
        if (s == null) {
            throw new DataException(option + " " + text + " is farther than " + (long) rc.snapMaxDistanceM()
                    + " m from every usable edge of the graph; pick a point nearer a road (graph box "
                    + w.graph().bounds() + ")");
        }
        return s;
    }

    static boolean usesBridge(org.robustroute.graph.routing.Path p) {
        for (Segment s : p.segments()) {
            if (p.graph().hasFlag(s.edge(), org.robustroute.graph.EdgeFlags.BRIDGE)) {
                return true;
            }
        }
        return false;
    }
}
