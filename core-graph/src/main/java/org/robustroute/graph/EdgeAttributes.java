package org.robustroute.graph;

/**
 * The static attributes of one edge, filled by a reader and handed to {@link GraphBuilder#addEdge}.
 * Mutable and meant to be reused: the builder copies the values.
 */
public final class EdgeAttributes {
    /** Length along the geometry, metres (geodesic). NaN lets the builder compute it from the geometry. */
    public double lengthM = Double.NaN;
    public EdgeKind kind = EdgeKind.ROAD;
    public RoadClass roadClass = RoadClass.NONE;
    public Surface surface = Surface.ASPHALT;
    /** Legal or signed speed, km/h; NaN when unknown (the weighting then uses the class default). */
    public float speedKmh = Float.NaN;
    /** Signed grade along the edge direction, rise over run (0.1 = 10 % uphill); NaN when unknown. */
    public float grade = Float.NaN;
    /** Largest cross-slope met along the edge, rise over run (unsigned); NaN when unknown. */
    public float crossSlope = Float.NaN;
    /** LAS land class ({@link LasClass}); {@link LasClass#NONE} on road edges. */
    public int landClass = LasClass.NONE;
    /** {@link EdgeFlags} bits. */
    public int flags;
    /** OSM way id, 0 for terrain and link edges. */
    public long osmWayId;
    /** Road name and ref as shown to users, for example "B 2 Bayreuther Straße"; null when none. */
    public String name;
    /** Id of the edge's road rules in the builder's {@link org.robustroute.graph.rules.RoadRules}; 0 for none. */
    public int ruleId;

    /** Resets every field to its default so the object can describe the next edge. */
    public EdgeAttributes reset() {
        lengthM = Double.NaN;
        kind = EdgeKind.ROAD;
        roadClass = RoadClass.NONE;
        surface = Surface.ASPHALT;
        speedKmh = Float.NaN;
        grade = Float.NaN;
        crossSlope = Float.NaN;
        landClass = LasClass.NONE;
        flags = 0;
        osmWayId = 0;
        name = null;
        ruleId = 0;
        return this;
    }

    /** Sets every field to what the graph stores for the edge (to copy the edge into a new graph). */
    public EdgeAttributes copyOf(Graph g, int e) {
        lengthM = g.length(e);
        kind = g.edgeKind(e);
        roadClass = g.roadClass(e);
        surface = g.surface(e);
        speedKmh = g.speedKmh(e);
        grade = g.grade(e);
        crossSlope = g.crossSlope(e);
        landClass = g.landClass(e);
        flags = g.flags(e);
        osmWayId = g.osmWayId(e);
        name = g.name(e);
        ruleId = g.ruleId(e);
        return this;
    }
}
