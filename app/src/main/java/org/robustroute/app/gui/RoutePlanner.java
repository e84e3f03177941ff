package org.robustroute.app.gui;

import org.robustroute.graph.index.LocationIndex;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.robustroute.app.gui.map.LatLon;
import org.robustroute.graph.DataException;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Progress;
import org.robustroute.graph.RiskWeighting;
import org.robustroute.graph.alt.ParetoRoute;
import org.robustroute.graph.alt.ParetoRoutes;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.alt.Alternative;
import org.robustroute.robustness.ConditionsWeighting;
import org.robustroute.robustness.index.RobustEnoughRoute;
import org.robustroute.robustness.index.RobustnessIndex;
import org.robustroute.robustness.index.RouteRobustness;
import org.robustroute.graph.alt.AlternativeParams;
import org.robustroute.graph.alt.AlternativeRoutes;
import org.robustroute.graph.alt.AlternativeSet;
import org.robustroute.graph.routing.AlgorithmKind;
import org.robustroute.graph.routing.EdgePath;
import org.robustroute.graph.routing.Landmarks;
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
    private AlternativeParams alternativeParams = AlternativeParams.defaults();
    private int activeLandmarks = Landmarks.MAX_COUNT;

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

    /**
     * @param count how many landmarks a landmark search evaluates per query ({@code routing.yaml}
     *              {@code landmarks_active}); all of them unless set
     * @return this planner
     */
    public RoutePlanner withActiveLandmarks(int count) {
        activeLandmarks = count;
        return this;
    }

    /** @return this planner with other alternative-route parameters */
    public RoutePlanner withAlternativeParams(AlternativeParams p) {
        alternativeParams = p;
        return this;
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
    public EdgePath route(List<LatLon> checkpoints) {
        if (checkpoints.size() < 2) {
            throw new DataException("a route needs at least a start and a destination; place both first");
        }
        List<Snap> snaps = new ArrayList<>();
        for (int i = 0; i < checkpoints.size(); i++) {
            String role = i == 0 ? "start" : i == checkpoints.size() - 1 ? "destination" : "checkpoint " + (i + 1);
            snaps.add(snap(checkpoints.get(i), role));
        }
        Weighting w = at(snaps.toArray(new Snap[0]));
        Router router = new Router(w, algorithm, activeLandmarks);
        List<EdgePath> legs = router.routeLegs(snaps);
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
        return EdgePath.concat(w, legs);
    }

    /**
     * @return the weighting for searches about these routes (the simulator's detours): destination-only roads open
     * only around the routes' first and last edges
     */
    public Weighting forRoutes(List<EdgePath> paths) {
        List<Snap> ends = new ArrayList<>();
        for (EdgePath p : paths) {
            int[] edges = p.edges();
            if (edges.length > 0) {
                ends.add(Snap.atSource(graph, edges[0]));
                ends.add(Snap.atSource(graph, edges[edges.length - 1]));
            }
        }
        return at(ends.toArray(new Snap[0]));
    }

    /**
     * @return the weighting for a route through these snapped points: destination-only roads open only in the
     * zones around them (as {@code route} and the demo have it); the points themselves are snapped with every
     * destination-only road open
     */
    private Weighting at(Snap... ends) {
        int[] edges = java.util.Arrays.stream(ends).mapToInt(Snap::edge).toArray();
        if (weighting instanceof ConditionsWeighting cw) {
            return cw.withDestinationsAt(edges);
        }
        if (weighting instanceof org.robustroute.graph.rules.RulesWeighting rw) {
            return rw.withEnds(edges);
        }
        return weighting;
    }

    /** @return the robustness index of the path under the planner's conditions, or null for plain weightings */
    public RobustnessView robustness(EdgePath path) {
        if (weighting instanceof ConditionsWeighting cw) {
            RobustnessIndex ri = RouteRobustness.evaluate(path, cw);
            return RobustnessView.of(ri, RouteFindings.of(ri, cw));
        }
        return null;
    }

    /**
     * What Generate lists: the alternatives and, under conditions, the default route.
     *
     * @param routes       the listed routes, labelled A, B, ... (fastest first; the default route added last when
     *                     it is none of the alternatives)
     * @param defaultIndex index of the default route in {@code routes}, -1 without conditions (plain fastest
     *                     routing: route A)
     * @param choice       the choice of the default route, with its target and candidates; null without conditions
     */
    public record Generated(List<PlannedRoute> routes, int defaultIndex, RobustEnoughRoute.Choice choice) {
        public Generated {
            routes = List.copyOf(routes);
        }

        /** @return which route is the default and why, in words; null without conditions */
        public String defaultReason() {
            if (choice == null) {
                return null;
            }
            String label = routes.get(defaultIndex).label();
            double p = choice.chosen().successProbability();
            if (!choice.reachesTarget()) {
                return String.format(Locale.ROOT, "Default route %s: no route reaches the target success "
                        + "probability %.2f, so the most robust is shown (%.3f).", label, choice.target(), p);
            }
            return choice.chosen() == choice.candidates().get(0)
                    ? String.format(Locale.ROOT, "Default route %s: the fastest route, and its success probability "
                            + "%.3f reaches the target %.2f.", label, p, choice.target())
                    : String.format(Locale.ROOT, "Default route %s: the fastest route with success probability "
                            + "\u2265 %.2f (%.3f); the faster routes are less likely to arrive.", label,
                            choice.target(), p);
        }
    }

    /**
     * Generates the routes listed for start and destination. Under conditions the default route is chosen by the
     * rule of {@code route --weather} ({@link RobustEnoughRoute#choose}: the fastest route whose success probability
     * reaches {@code default_route.min_success_probability} of {@code config/robustness.yaml}, else the most
     * robust); it is added to the list when it is none of the alternatives.
     */
    public Generated generate(LatLon start, LatLon destination, Progress progress) {
        progress.update("searching the fastest route and its alternatives", -1, -1);
        Snap s = snap(start, "start");
        Snap d = snap(destination, "destination");
        Weighting w = at(s, d);
        AlternativeSet set = new AlternativeRoutes(w, alternativeParams).find(s, d);
        progress.checkCancelled();
        if (!set.found()) {
            throw new DataException("no route from the start " + start.format() + " to the destination "
                    + destination.format() + " under the current conditions: move a point or relax the conditions");
        }
        List<PlannedRoute> out = new ArrayList<>();
        for (Alternative a : set.routes()) {
            int i = out.size();
            // an alternative runs through its via node: that node is its middle checkpoint, so that editing it and
            // saving without changes gives the same route back
            List<LatLon> cps = a.viaNode() >= 0 && i > 0
                    ? List.of(start, new LatLon(graph.lat(a.viaNode()), graph.lon(a.viaNode())), destination)
                    : List.of(start, destination);
            out.add(new PlannedRoute(RouteColours.label(i), RouteColours.colour(i), cps, a.path(),
                    robustness(a.path()), null, false));
        }
        if (!(w instanceof ConditionsWeighting cw)) {
            return new Generated(out, -1, null);
        }
        progress.update("choosing the default route: robust enough, else the most robust", -1, -1);
        RobustEnoughRoute.Choice choice = RobustEnoughRoute.choose(cw, s, d);
        progress.checkCancelled();
        if (choice == null) {
            return new Generated(out, -1, null);
        }
        EdgePath chosen = choice.chosen().path();
        for (int k = 0; k < out.size(); k++) {
            if (java.util.Arrays.equals(out.get(k).path().edges(), chosen.edges())) {
                return new Generated(out, k, choice);
            }
        }
        int i = out.size();
        RobustnessIndex ri = choice.chosen().index();
        out.add(new PlannedRoute(RouteColours.label(i), RouteColours.colour(i), followingCheckpoints(start, chosen,
                destination), chosen, RobustnessView.of(ri, RouteFindings.of(ri, cw)), null, false));
        return new Generated(out, i, choice);
    }

    /** @return start, three nodes along the path and destination: re-planning through them follows the path */
    private List<LatLon> followingCheckpoints(LatLon start, EdgePath path, LatLon destination) {
        int[] nodes = path.nodes();
        List<LatLon> cps = new ArrayList<>();
        cps.add(start);
        for (int q = 1; q <= 3 && nodes.length > 4; q++) {
            int n = nodes[nodes.length * q / 4];
            cps.add(new LatLon(graph.lat(n), graph.lon(n)));
        }
        cps.add(destination);
        return cps;
    }

    /**
     * A route of the time-against-robustness front with what listing it needs.
     *
     * @param route       the front's route
     * @param checkpoints start, three nodes along the route and destination, so that re-planning through them
     *                    follows it
     * @param robustness  its robustness index
     */
    public record FrontRoute(ParetoRoute route, List<LatLon> checkpoints, RobustnessView robustness) {
        /** @return where it sits on the front, in words */
        public String kind() {
            return switch (route.kind()) {
                case FASTEST -> "fastest";
                case MOST_ROBUST -> "most robust";
                default -> "trade-off";
            };
        }
    }

    /**
     * @return the supported front of time against success probability between the points, fastest first; empty
     * when the weighting has no risk (plain fastest routing)
     */
    public List<FrontRoute> front(LatLon start, LatLon destination) {
        if (!(weighting instanceof RiskWeighting)) {
            return List.of();
        }
        List<FrontRoute> out = new ArrayList<>();
        Snap s = snap(start, "start");
        Snap d = snap(destination, "destination");
        for (ParetoRoute p : new ParetoRoutes((RiskWeighting) at(s, d)).front(s, d)) {
            out.add(new FrontRoute(p, followingCheckpoints(start, p.path(), destination), robustness(p.path())));
        }
        return out;
    }
}
