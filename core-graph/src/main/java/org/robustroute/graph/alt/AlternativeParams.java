package org.robustroute.graph.alt;

/**
 * Tuning values of {@link AlternativeRoutes}. The defaults follow Abraham, Delling, Goldberg and Werneck,
 * "Alternative routes in road networks" (ACM JEA 18, 2013): limited sharing gamma, local optimality alpha and
 * bounded stretch; GraphHopper's {@code AlternativeRoute} uses max_weight_factor 1.25 and max_share_factor 0.6
 * ({@link #graphHopper()}).
 *
 * @param maxStretch             c: an alternative may cost at most c times the best route (1.4; the study used 2)
 * @param maxShare               gamma: an alternative may repeat at most this fraction of the length of every
 *                               route accepted before it (0.6)
 * @param localOptimality        alpha: the stretch of length alpha * d(s,t) (in cost units) centred on the via node
 *                               must itself be a shortest path, the T-test (0.25); 0 switches the test off
 * @param maxRoutes              k: routes returned at most, the best one included (3, GraphHopper's max_paths)
 * @param corridorCellM          side of the grid cells that compare off-road stretches, metres (40): an off-road
 *                               piece counts as shared when it lies in a cell the other route touches or in one
 *                               of the 8 cells around it, so routes through one field tens of metres apart are one
 * @param ranking                order in which candidates are checked
 * @param maxCandidateChecks     candidates that get the full check (path, loops, sharing, T-test) per query at
 *                               most (500); a cheap pre-filter on cost and sharing comes first, so this bounds
 *                               the query time on huge search spaces without ever admitting a bad route
 * @param requireLocalOptimality true to reject candidates failing the T-test; false only flags them (true)
 * @param maxLocalSearches       point-to-point searches the T-tests may run per query (40); a candidate whose
 *                               T-test would need a search beyond this is not accepted. On roads a query needs
 *                               about one; on terrain grids, whose many small detours fail the test, this bounds the
 *                               query time at the price of fewer alternatives
 */
public record AlternativeParams(double maxStretch, double maxShare, double localOptimality, int maxRoutes,
                                double corridorCellM, Ranking ranking, int maxCandidateChecks,
                                boolean requireLocalOptimality, int maxLocalSearches) {

    /** Default c, dimensionless. */
    public static final double DEFAULT_MAX_STRETCH = 1.4;
    /** Default gamma, dimensionless. */
    public static final double DEFAULT_MAX_SHARE = 0.6;
    /** Default alpha, dimensionless. */
    public static final double DEFAULT_LOCAL_OPTIMALITY = 0.25;
    /** Default k. */
    public static final int DEFAULT_MAX_ROUTES = 3;
    /** Default corridor cell side, metres. */
    public static final double DEFAULT_CORRIDOR_CELL_M = 40;
    /** Default number of fully checked candidates per query. */
    public static final int DEFAULT_MAX_CANDIDATE_CHECKS = 500;
    /** Default number of T-test searches per query. */
    public static final int DEFAULT_MAX_LOCAL_SEARCHES = 40;

    /** The order in which candidate via nodes are checked. */
    public enum Ranking {
        /** Increasing cost d(s,v) + d(v,t), as the design and the study specify. */
        COST,
        /**
         * Abraham et al.'s plateau ranking 2 l(v) + sigma(v) - pl(v): cost, plus the length shared with the best
         * route (as cost), minus the plateau through v (the stretch both search trees agree on), so that
         * candidates with long locally optimal middles and little overlap come first.
         */
        PLATEAU
    }

    public AlternativeParams {
        if (!(maxStretch >= 1) || Double.isInfinite(maxStretch)) {
            throw new IllegalArgumentException("max stretch must be a finite number >= 1 (1.4 = at most 40 % "
                    + "slower than the best route), got " + maxStretch);
        }
        if (!(maxShare >= 0 && maxShare <= 1)) {
            throw new IllegalArgumentException("max share must be between 0 and 1 (0.6 = at most 60 % of a route's "
                    + "length in common), got " + maxShare);
        }
        if (!(localOptimality >= 0 && localOptimality <= 1)) {
            throw new IllegalArgumentException("local optimality alpha must be between 0 and 1 (0.25 = a quarter "
                    + "of the best route around the via node must be a shortest path), got " + localOptimality);
        }
        if (maxRoutes < 1) {
            throw new IllegalArgumentException("max routes must be at least 1 (the best route), got " + maxRoutes);
        }
        if (!(corridorCellM > 0) || Double.isInfinite(corridorCellM)) {
            throw new IllegalArgumentException("corridor cell size must be a positive number of metres, got "
                    + corridorCellM);
        }
        if (ranking == null) {
            throw new IllegalArgumentException("ranking must be COST or PLATEAU, got null");
        }
        if (maxCandidateChecks < 1) {
            throw new IllegalArgumentException("max candidate checks must be at least 1, got " + maxCandidateChecks);
        }
        if (maxLocalSearches < 0) {
            throw new IllegalArgumentException("max local searches must be at least 0, got " + maxLocalSearches);
        }
    }

    /** The parameters without a T-test search cap of their own ({@link #DEFAULT_MAX_LOCAL_SEARCHES}). */
    public AlternativeParams(double maxStretch, double maxShare, double localOptimality, int maxRoutes,
                             double corridorCellM, Ranking ranking, int maxCandidateChecks,
                             boolean requireLocalOptimality) {
        this(maxStretch, maxShare, localOptimality, maxRoutes, corridorCellM, ranking, maxCandidateChecks,
                requireLocalOptimality, DEFAULT_MAX_LOCAL_SEARCHES);
    }

    /** @return the documented defaults */
    public static AlternativeParams defaults() {
        return new AlternativeParams(DEFAULT_MAX_STRETCH, DEFAULT_MAX_SHARE, DEFAULT_LOCAL_OPTIMALITY,
                DEFAULT_MAX_ROUTES, DEFAULT_CORRIDOR_CELL_M, Ranking.PLATEAU, DEFAULT_MAX_CANDIDATE_CHECKS, true,
                DEFAULT_MAX_LOCAL_SEARCHES);
    }

    /** @return the defaults with GraphHopper's limits: stretch 1.25, share 0.6, 3 paths */
    public static AlternativeParams graphHopper() {
        return defaults().withMaxStretch(1.25).withMaxShare(0.6);
    }

    public AlternativeParams withMaxStretch(double c) {
        return new AlternativeParams(c, maxShare, localOptimality, maxRoutes, corridorCellM, ranking,
                maxCandidateChecks, requireLocalOptimality, maxLocalSearches);
    }

    public AlternativeParams withMaxShare(double gamma) {
        return new AlternativeParams(maxStretch, gamma, localOptimality, maxRoutes, corridorCellM, ranking,
                maxCandidateChecks, requireLocalOptimality, maxLocalSearches);
    }

    public AlternativeParams withLocalOptimality(double alpha) {
        return new AlternativeParams(maxStretch, maxShare, alpha, maxRoutes, corridorCellM, ranking,
                maxCandidateChecks, requireLocalOptimality, maxLocalSearches);
    }

    public AlternativeParams withMaxRoutes(int k) {
        return new AlternativeParams(maxStretch, maxShare, localOptimality, k, corridorCellM, ranking,
                maxCandidateChecks, requireLocalOptimality, maxLocalSearches);
    }

    public AlternativeParams withCorridorCellM(double metres) {
        return new AlternativeParams(maxStretch, maxShare, localOptimality, maxRoutes, metres, ranking,
                maxCandidateChecks, requireLocalOptimality, maxLocalSearches);
    }

    public AlternativeParams withRanking(Ranking r) {
        return new AlternativeParams(maxStretch, maxShare, localOptimality, maxRoutes, corridorCellM, r,
                maxCandidateChecks, requireLocalOptimality, maxLocalSearches);
    }

    public AlternativeParams withMaxCandidateChecks(int n) {
        return new AlternativeParams(maxStretch, maxShare, localOptimality, maxRoutes, corridorCellM, ranking, n,
                requireLocalOptimality, maxLocalSearches);
    }

    public AlternativeParams withRequireLocalOptimality(boolean required) {
        return new AlternativeParams(maxStretch, maxShare, localOptimality, maxRoutes, corridorCellM, ranking,
                maxCandidateChecks, required, maxLocalSearches);
    }

    public AlternativeParams withMaxLocalSearches(int n) {
        return new AlternativeParams(maxStretch, maxShare, localOptimality, maxRoutes, corridorCellM, ranking,
                maxCandidateChecks, requireLocalOptimality, n);
    }
}
