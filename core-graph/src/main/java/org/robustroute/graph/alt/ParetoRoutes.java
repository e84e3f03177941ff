package org.robustroute.graph.alt;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import org.robustroute.graph.RiskWeighting;
import org.robustroute.graph.routing.AlgorithmKind;
import org.robustroute.graph.routing.EdgePath;
import org.robustroute.graph.routing.Router;
import org.robustroute.graph.routing.Snap;

/**
 * The supported Pareto front of travel time against robustness. Risk is -ln P per edge, so a route's risk is a sum
 * and its success probability a product. Routes minimising time + lambda * risk are exactly the supported
 * (convex hull) points of the front; they are found by the dichotomic search of Aneja and Nair (1979, "Bicriteria
 * transportation problem"): start from the fastest and the most robust route; for two neighbours A (faster) and B
 * (more robust) take lambda = (t_B - t_A) / (r_A - r_B), the weight at which both cost the same; the route
 * minimising time + lambda * risk is either on the segment A-B (then no supported point lies between them) or
 * strictly below it, a new point that splits the segment. Each step is one point-to-point search. Ties are
 * broken lexicographically (the fastest minimises time, then risk; the most robust risk, then time), so no route
 * returned is dominated by another. With {@link ParetoGaps}, routes closer to a faster one than the gaps (in
 * both time and success probability) are not offered, and segments between such routes are not split further.
 * Not thread-safe (it counts its searches); use one per thread.
 */
public final class ParetoRoutes {
    /** Default most routes returned, fastest and most robust included. */
    public static final int DEFAULT_MAX_ROUTES = 8;
    /** Tie-break factor of the secondary objective (dimensionless, tiny against any real difference). */
    private static final double TIE = 1e-9;

    private final RiskWeighting weighting;
    private final int maxRoutes;
    private final ParetoGaps gaps;
    private int searches;

    /** With at most {@link #DEFAULT_MAX_ROUTES} routes and every supported point offered. */
    public ParetoRoutes(RiskWeighting weighting) {
        this(weighting, DEFAULT_MAX_ROUTES);
    }

    /** With at most {@link #DEFAULT_MAX_ROUTES} routes, no two closer than the gaps. */
    public ParetoRoutes(RiskWeighting weighting, ParetoGaps gaps) {
        this(weighting, DEFAULT_MAX_ROUTES, gaps);
    }

    /**
     * @param weighting time (weight, seconds) and risk (-ln P) per edge
     * @param maxRoutes routes returned at most, at least 2 (fastest and most robust); when the front has more
     *                  supported points the dichotomic search stops after this many, splitting the widest gaps first
     */
    public ParetoRoutes(RiskWeighting weighting, int maxRoutes) {
        this(weighting, maxRoutes, ParetoGaps.NONE);
    }

    /**
     * @param weighting time (weight, seconds) and risk (-ln P) per edge
     * @param maxRoutes routes returned at most, at least 2
     * @param gaps      how far apart two offered routes must be at least
     */
    public ParetoRoutes(RiskWeighting weighting, int maxRoutes, ParetoGaps gaps) {
        if (gaps == null) {
            throw new IllegalArgumentException("gaps must not be null (ParetoGaps.NONE for none)");
        }
        if (weighting == null) {
            throw new IllegalArgumentException("weighting must not be null");
        }
        if (maxRoutes < 2) {
            throw new IllegalArgumentException("max routes must be at least 2 (fastest and most robust), got "
                    + maxRoutes);
        }
        this.weighting = weighting;
        this.maxRoutes = maxRoutes;
        this.gaps = gaps;
    }

    /** @return point-to-point searches run by the last query */
    public int searches() {
        return searches;
    }

    /**
     * @return the fastest route, the distinct supported trade-offs by increasing time, and the most robust route;
     * one route when the fastest is also the most robust; empty when the destination cannot be reached
     */
    public List<ParetoRoute> front(Snap from, Snap to) {
        searches = 0;
        Point fastest = solve(from, to, 1, TIE, 0);
        if (fastest == null) {
            return List.of();
        }
        Point robust = solve(from, to, TIE, 1, Double.POSITIVE_INFINITY);
        List<Point> front = new ArrayList<>();
        front.add(fastest);
        if (robust != null && robust.risk < fastest.risk - tol(fastest.risk) && robust.time > fastest.time) {
            front.add(robust);
            // split the segment with the largest time gap first, so that a cap keeps the front evenly covered
            List<Point[]> open = new ArrayList<>();
            open.add(new Point[]{fastest, robust});
            while (!open.isEmpty() && front.size() < maxRoutes) {
                open.sort(Comparator.comparingDouble(s -> -(s[1].time - s[0].time)));
                Point[] seg = open.remove(0);
                Point a = seg[0];
                Point b = seg[1];
                if (tooClose(a, b)) {
                    continue;           // a point between them would be too close to both
                }
                double lambda = (b.time - a.time) / (a.risk - b.risk);
                Point c = solve(from, to, 1, lambda, lambda);
                double onSegment = a.time + lambda * a.risk;
                if (c == null || c.time + lambda * c.risk >= onSegment - tol(onSegment)
                        || !(c.time > a.time && c.risk < a.risk && c.time < b.time && c.risk > b.risk)) {
                    continue;
                }
                front.add(c);
                open.add(new Point[]{a, c});
                open.add(new Point[]{c, b});
            }
        }
        front.sort(Comparator.comparingDouble((Point p) -> p.time).thenComparingDouble(p -> p.risk));
        List<Point> offered = new ArrayList<>();
        for (int i = 0; i < front.size(); i++) {
            Point p = front.get(i);
            boolean dominated = false;
            for (Point q : front) {
                if (q != p && q.time <= p.time && q.risk <= p.risk && (q.time < p.time || q.risk < p.risk)) {
                    dominated = true;
                }
            }
            if (dominated) {
                continue;
            }
            // by increasing time the probability increases too, so comparing with the last offered route suffices
            Point last = offered.isEmpty() ? null : offered.get(offered.size() - 1);
            if (last != null && tooClose(last, p)) {
                boolean mostRobust = i == front.size() - 1;
                if (!mostRobust || offered.size() == 1) {
                    continue;           // the faster stays; the fastest is never replaced
                }
                offered.remove(offered.size() - 1);       // the most robust replaces the trade-off next to it
            }
            offered.add(p);
        }
        List<ParetoRoute> out = new ArrayList<>();
        for (int i = 0; i < offered.size(); i++) {
            Point p = offered.get(i);
            ParetoRoute.Kind kind = i == 0 ? ParetoRoute.Kind.FASTEST
                    : i == offered.size() - 1 ? ParetoRoute.Kind.MOST_ROBUST : ParetoRoute.Kind.TRADE_OFF;
            out.add(new ParetoRoute(p.path, kind, p.time, p.risk, p.lambda));
        }
        return out;
    }

    private boolean tooClose(Point a, Point b) {
        return gaps.tooClose(a.time, Math.exp(-a.risk), b.time, Math.exp(-b.risk));
    }

    private static double tol(double x) {
        return 1e-9 * Math.max(1, Math.abs(x));
    }

    private record Point(EdgePath path, double time, double risk, double lambda) {
    }

    private Point solve(Snap from, Snap to, double timeFactor, double riskFactor, double lambda) {
        searches++;
        TradeOffWeighting w = new TradeOffWeighting(weighting, timeFactor, riskFactor);
        // landmarks where they admit the trade-off (time weighted at least fully); bidirectional Dijkstra else
        EdgePath p = new Router(w, AlgorithmKind.BIALT).route(from, to);
        if (p == null) {
            return null;
        }
        EdgePath timed = EdgePath.of(weighting, p.segments(), p.visitedNodes());
        double risk = 0;
        for (EdgePath.Segment s : p.segments()) {
            risk += s.share() * weighting.risk(s.edge());
        }
        return new Point(timed, timed.weight(), risk, lambda);
    }
}
