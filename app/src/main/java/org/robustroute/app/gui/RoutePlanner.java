package org.robustroute.app.gui;

import org.robustroute.graph.index.LocationIndex;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.robustroute.app.gui.map.LatLon;
import org.robustroute.graph.DataException;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Progress;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.routing.AlgorithmKind;
import org.robustroute.graph.routing.Path;
import org.robustroute.graph.routing.Router;
import org.robustroute.graph.routing.Snap;

/**
 * Plans routes for the GUI on the routing modules: snaps the operator's points, routes through checkpoints and
 * generates the list of alternatives. Runs off the event thread; one instance per task (routers are not
 * thread-safe).
 */
public final class RoutePlanner {
    private final Graph graph;
    private final LocationIndex lookup;
    private final Weighting weighting;
    private final double snapMaxM;
    private final AlgorithmKind algorithm;

    /**
     * @param snapMaxM a point farther than this from every edge is refused, metres
     */
    public RoutePlanner(Graph graph, LocationIndex lookup, Weighting weighting, AlgorithmKind algorithm,
                        double snapMaxM) {
        this.graph = graph;
        this.lookup = lookup;
        this.weighting = weighting;
        this.algorithm = algorithm;
        this.snapMaxM = snapMaxM;
    }

    public Weighting weighting() {
        return weighting;
    }

    public Graph graph() {
        return graph;
    }

    /**
     * @param what the point's role for the message, for example "start"
     * @throws DataException when no edge is within the snap distance
     */
    public Snap snap(LatLon p, String what) {
        Snap s = lookup.snap(p.lat(), p.lon(), snapMaxM, e -> weighting.weight(e) < Double.POSITIVE_INFINITY);
        if (s == null || s.distanceM() > snapMaxM) {
            throw new DataException(String.format(Locale.ROOT,
                    "the %s %s is %s from the nearest road or terrain edge (at most %.0f m allowed): "
                            + "pick a point on or near the network", what, p.format(),
                    s == null ? "too far" : String.format(Locale.ROOT, "%.0f m", s.distanceM()), snapMaxM));
        }
        return s;
    }

    /**
     * @return the fastest path through the checkpoints in order
     * @throws DataException when a leg has no path, naming the leg
     */
    public Path route(List<LatLon> checkpoints) {
        if (checkpoints.size() < 2) {
            throw new DataException("a route needs at least a start and a destination; place both first");
        }
        List<Snap> snaps = new ArrayList<>();
        for (int i = 0; i < checkpoints.size(); i++) {
            String role = i == 0 ? "start" : i == checkpoints.size() - 1 ? "destination" : "checkpoint " + (i + 1);
            snaps.add(snap(checkpoints.get(i), role));
        }
        Router router = new Router(weighting, algorithm);
        List<Path> legs = router.routeLegs(snaps);
        if (legs == null) {
            for (int i = 1; i < snaps.size(); i++) {
                if (router.route(snaps.get(i - 1), snaps.get(i)) == null) {
                    throw new DataException("no path from point " + i + " (" + checkpoints.get(i - 1).format()
                            + ") to point " + (i + 1) + " (" + checkpoints.get(i).format()
                            + ") under the current conditions: move a point or relax the conditions");
                }
            }
            throw new DataException("no path through the checkpoints under the current conditions");
        }
        return Path.concat(weighting, legs);
    }

    /**
     * Generates the routes listed for start and destination.
     *
     * @return routes labelled A, B, ... in the order found (fastest first)
     */
    public List<PlannedRoute> generate(LatLon start, LatLon destination, Progress progress) {
        progress.update("fastest route", 0, 1);
        Path fastest = route(List.of(start, destination));
        progress.update("fastest route", 1, 1);
        List<PlannedRoute> out = new ArrayList<>();
        out.add(new PlannedRoute(RouteColours.label(0), RouteColours.colour(0), List.of(start, destination),
                fastest, null, null, false));
        return out;
    }
}
