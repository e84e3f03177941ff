package org.robustroute.app.cli;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.alt.AlternativeParams;
import org.robustroute.graph.routing.EdgePath;

/**
 * Checks a set of alternative routes against the admissibility limits from the returned edges alone, not from the
 * figures the algorithm reports about them: the stretch is the cost summed over the edges, and the sharing is
 * measured by road identity (either direction of a road, partial edges by the overlap of their fractions) against
 * every route before it. Off-road pieces count only where they run on the same edge, so this sharing is at most
 * the algorithm's corridor sharing: a route over the limit here is over it there too.
 */
final class AdmissibilityCheck {
    /** Allowance for float rounding in the comparisons, dimensionless. */
    private static final double EPS = 1e-9;

    private AdmissibilityCheck() {
    }

    /** @return the cost of the route summed over its edges (shares of partial edges), weighting units */
    static double cost(Weighting w, EdgePath p) {
        double c = 0;
        for (EdgePath.Segment s : p.segments()) {
            c += s.share() * w.weight(s.edge());
        }
        return c;
    }

    /** @return metres of {@code p} that run on the roads of {@code other}, either direction, over both routes' edges */
    static double sharedM(EdgePath p, EdgePath other) {
        Graph g = p.graph();
        Map<Integer, List<double[]>> covered = new HashMap<>();
        for (EdgePath.Segment s : other.segments()) {
            covered.computeIfAbsent(s.edge(), k -> new ArrayList<>()).add(new double[]{s.from(), s.to()});
            int r = g.reverseEdge(s.edge());
            if (r >= 0) {
                covered.computeIfAbsent(r, k -> new ArrayList<>()).add(new double[]{1 - s.to(), 1 - s.from()});
            }
        }
        double shared = 0;
        for (EdgePath.Segment s : p.segments()) {
            List<double[]> iv = covered.get(s.edge());
            if (iv == null) {
                continue;
            }
            double overlap = 0;
            for (double[] i : iv) {
                overlap += Math.max(0, Math.min(s.to(), i[1]) - Math.max(s.from(), i[0]));
            }
            shared += Math.min(overlap, s.to() - s.from()) * g.length(s.edge());
        }
        return shared;
    }

    /**
     * @param routes the best route first, then the alternatives in the order accepted
     * @return for each alternative (index 1 on) whether it breaks a limit: a repeated node (loop), a cost above
     * max stretch times the best, or a repeat of more than max share of the length of a route before it
     */
    static boolean[] inadmissible(Weighting w, List<EdgePath> routes, AlternativeParams params) {
        boolean[] bad = new boolean[routes.size()];
        double best = cost(w, routes.get(0));
        for (int k = 1; k < routes.size(); k++) {
            EdgePath p = routes.get(k);
            int[] nodes = p.nodes();
            boolean loop = Arrays.stream(nodes).distinct().count() != nodes.length;
            boolean stretch = cost(w, p) > params.maxStretch() * best * (1 + EPS);
            boolean sharing = false;
            for (int j = 0; j < k; j++) {
                double len = routes.get(j).lengthM();
                sharing |= sharedM(p, routes.get(j)) > params.maxShare() * len * (1 + EPS) + EPS;
            }
            bad[k] = loop || stretch || sharing;
        }
        return bad;
    }
}
