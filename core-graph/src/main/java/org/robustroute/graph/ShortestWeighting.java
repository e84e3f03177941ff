package org.robustroute.graph;

/** Cost = length in metres; {@link #time} still reports travel time from the wrapped time weighting. */
public final class ShortestWeighting implements Weighting {
    private final Weighting timeWeighting;

    /** @param timeWeighting gives travel times and feasibility (an infeasible edge stays infeasible) */
    public ShortestWeighting(Weighting timeWeighting) {
        this.timeWeighting = timeWeighting;
    }

    /** @return the wrapped weighting that gives travel times and feasibility */
    public Weighting timeWeighting() {
        return timeWeighting;
    }

    @Override
    public Graph graph() {
        return timeWeighting.graph();
    }

    @Override
    public double weight(int edge) {
        double t = timeWeighting.time(edge);
        return Double.isInfinite(t) ? t : graph().length(edge);
    }

    @Override
    public double time(int edge) {
        return timeWeighting.time(edge);
    }

    @Override
    public double minWeightPerMetre() {
        return 1;
    }

    @Override
    public String name() {
        return "shortest";
    }

    /** @return as the wrapped weighting: the cost is the length where its time is finite */
    @Override
    public boolean gridCostByClass() {
        return timeWeighting.gridCostByClass();
    }
}
