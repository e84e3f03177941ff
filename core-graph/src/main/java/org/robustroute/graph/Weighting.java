package org.robustroute.graph;

/**
 * The cost of traversing edges, bound to one graph. Costs are in seconds for time-based weightings (metres for
 * {@link ShortestWeighting}); {@code +Infinity} marks an edge that must not be used. Implementations are
 * immutable and safe to share between threads; vehicle, weather and roadblocks wrap or replace a weighting, the
 * graph never changes.
 */
public interface Weighting {

    /** @return the graph this weighting is bound to */
    Graph graph();

    /** @return the cost of the directed edge, non-negative, or +Infinity when infeasible */
    double weight(int edge);

    /**
     * @return the travel time of the directed edge, seconds, or +Infinity when infeasible. Equal to
     * {@link #weight} for time weightings.
     */
    default double time(int edge) {
        return weight(edge);
    }

    /**
     * @return a lower bound of {@code weight(e) / length(e)} over every edge (cost per metre), used to turn a
     * distance into an admissible A* heuristic; 0 is always safe
     */
    double minWeightPerMetre();

    /** @return a short name for reports, for example {@code fastest} */
    String name();

    /**
     * @return true when the weight and time of every terrain grid edge are functions of its length, land class and
     * water flag alone (grid edges that agree in these cost the same), so that a check over every grid edge may
     * test one per combination ({@link GridEdgeClasses}); false, the safe default, when they may depend on
     * anything else (grade, cross-slope, position, closures of single edges)
     */
    default boolean gridCostByClass() {
        return false;
    }

    /**
     * @return a weighting of the same graph under which no edge costs more than under this one (this one only adds
     * to its costs or closes edges), so that a lower bound of it bounds this one too; null, the safe default, when
     * there is none
     */
    default Weighting atLeast() {
        return null;
    }
}
