package org.robustroute.graph;

/**
 * Travel time on roads: the edge's legal speed, else the class's typical speed, capped by the vehicle's top
 * speed. Terrain and link edges are driven at the vehicle's off-road speed (no slope or soil model: that is the
 * conditions weighting's job).
 */
public final class FastestWeighting implements Weighting {
    private final Graph graph;
    private final RoadSpeeds speeds;
    private final double topSpeedMs;
    private final double offRoadSpeedMs;
    private final double maxSpeedMs;

    /**
     * @param topSpeedKmh     vehicle top speed on roads, km/h
     * @param offRoadSpeedKmh vehicle speed on terrain and link edges, km/h
     */
    public FastestWeighting(Graph graph, RoadSpeeds speeds, double topSpeedKmh, double offRoadSpeedKmh) {
        if (!(topSpeedKmh > 0) || !(offRoadSpeedKmh > 0)) {
            throw new IllegalArgumentException("speeds must be positive, got top " + topSpeedKmh + " km/h, off-road "
                    + offRoadSpeedKmh + " km/h");
        }
        this.graph = graph;
        this.speeds = speeds;
        this.topSpeedMs = topSpeedKmh / 3.6;
        this.offRoadSpeedMs = offRoadSpeedKmh / 3.6;
        this.maxSpeedMs = Math.max(topSpeedMs, offRoadSpeedMs);
    }

    @Override
    public Graph graph() {
        return graph;
    }

    /** @return flat speed of the edge for this vehicle, m/s (0 when the class is not drivable) */
    public double speedMs(int edge) {
        if (graph.edgeKind(edge) != EdgeKind.ROAD) {
            return offRoadSpeedMs;
        }
        double kmh = graph.speedKmh(edge);
        if (Float.isNaN((float) kmh)) {
            kmh = speeds.speedKmh(graph.roadClass(edge));
        }
        if (!(kmh > 0)) {
            return 0;
        }
        return Math.min(kmh / 3.6, topSpeedMs);
    }

    @Override
    public double weight(int edge) {
        double v = speedMs(edge);
        return v > 0 ? graph.length(edge) / v : Double.POSITIVE_INFINITY;
    }

    @Override
    public double minWeightPerMetre() {
        return 1 / maxSpeedMs;
    }

    @Override
    public String name() {
        return "fastest";
    }

    /** @return true: a grid edge (terrain) is driven at the off-road speed, so it costs its length over that */
    @Override
    public boolean gridCostByClass() {
        return true;
    }
}
