package org.robustroute.robustness.index;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Locale;
import org.robustroute.graph.alt.ParetoRoute;
import org.robustroute.graph.alt.ParetoRoutes;
import org.robustroute.graph.routing.EdgePath;
import org.robustroute.graph.routing.Snap;
import org.robustroute.robustness.ConditionsWeighting;

/**
 * The default route under conditions (MODELS.md section 2): the fastest route whose success probability (slope x
 * bearing x exposure) reaches a target, taken from the supported time-against-robustness front
 * ({@link ParetoRoutes}); where none does, the most robust of them, with a message saying so.
 * <p>
 * The front is searched with the edge-additive cost of {@link ConditionsWeighting#risk}; every candidate is then
 * scored exactly by {@link RouteRobustness} (ground units), and the choice is made on that exact figure, which is
 * what is reported. Only the front's supported routes are candidates: a route inside the front's convex hull that
 * reaches the target a little faster is not found. The fastest route is always a candidate, so where it reaches
 * the target the default route is the plain fastest route.
 */
public final class RobustEnoughRoute {
    private RobustEnoughRoute() {
    }

    /**
     * One candidate of the front, scored exactly.
     *
     * @param path  the route
     * @param index its robustness index (slope, bearing, exposure) under the weighting's conditions
     */
    public record Candidate(EdgePath path, RobustnessIndex index) {
        /** @return the route's success probability, the product of its slope, bearing and exposure factors */
        public double successProbability() {
            return index.successProbability();
        }

        /** @return the travel time, seconds */
        public double timeS() {
            return path.timeS();
        }
    }

    /**
     * @param chosen        the default route
     * @param reachesTarget true when its success probability reaches the target
     * @param target        the target success probability
     * @param candidates    every candidate scored, by increasing time
     */
    public record Choice(Candidate chosen, boolean reachesTarget, double target, List<Candidate> candidates) {
        public Choice {
            candidates = Collections.unmodifiableList(new ArrayList<>(candidates));
        }

        /** @return one line for people: which route was taken and why */
        public String message() {
            if (reachesTarget) {
                boolean fastest = chosen == candidates.get(0);
                return String.format(Locale.ROOT, "%s: success probability %.3f reaches the target %.2f (%d"
                                + " candidate(s) on the time vs robustness front)",
                        fastest ? "the fastest route" : "the fastest route robust enough",
                        chosen.successProbability(), target, candidates.size());
            }
            return String.format(Locale.ROOT, "no route reaches the target success probability %.2f; the most"
                            + " robust of %d candidate(s) is taken: success probability %.3f",
                    target, candidates.size(), chosen.successProbability());
        }
    }

    /**
     * @param w         the conditions weighting
     * @param target    the success probability to reach, 0 .. 1
     * @param maxRoutes candidates taken from the front at most, at least 2
     * @return the choice, or null when the destination cannot be reached
     */
    public static Choice choose(ConditionsWeighting w, Snap from, Snap to, double target, int maxRoutes) {
        if (!(target >= 0 && target <= 1)) {
            throw new IllegalArgumentException("target success probability must lie in 0 .. 1, got " + target);
        }
        List<ParetoRoute> front = new ParetoRoutes(w, maxRoutes).front(from, to);
        if (front.isEmpty()) {
            return null;
        }
        List<Candidate> candidates = new ArrayList<>();
        for (ParetoRoute r : front) {
            candidates.add(new Candidate(r.path(), RouteRobustness.evaluate(r.path(), w)));
        }
        candidates.sort((a, b) -> Double.compare(a.timeS(), b.timeS()));
        for (Candidate c : candidates) {
            if (c.successProbability() >= target) {
                return new Choice(c, true, target, candidates);
            }
        }
        Candidate best = candidates.get(0);
        for (Candidate c : candidates) {
            if (c.successProbability() > best.successProbability()) {
                best = c;
            }
        }
        return new Choice(best, false, target, candidates);
    }

    /** @return {@link #choose} with the target and candidate count of {@code config/robustness.yaml} */
    public static Choice choose(ConditionsWeighting w, Snap from, Snap to) {
        var s = w.conditions().settings();
        return choose(w, from, to, s.defaultRouteMinSuccess(), s.defaultRouteCandidates());
    }
}
