package org.robustroute.terrain;

import org.robustroute.graph.EdgeAttributes;
import org.robustroute.graph.EdgeFlags;
import org.robustroute.graph.EdgeKind;
import org.robustroute.graph.GraphBuilder;
import org.robustroute.graph.RoadClass;
import org.robustroute.graph.Surface;

/** Adds validated off-road segments (terrain and link edges) to the graph, one edge each way. */
final class OffroadEdges {
    private final GraphBuilder builder;
    private final EdgeAttributes attr = new EdgeAttributes();

    OffroadEdges(GraphBuilder builder) {
        this.builder = builder;
    }

    /**
     * Adds a-b and b-a with opposite grades.
     *
     * @param za     height of a, metres; NaN when unknown (then the grade is NaN)
     * @param zb     height of b, metres
     * @param metres length of the segment
     * @param seg    the accepted check of the segment: class, water flag and cross-slope
     */
    void addPair(int a, int b, float za, float zb, double metres, EdgeKind kind, SegmentValidator.Segment seg) {
        float grade = Float.isFinite(za) && Float.isFinite(zb) ? (float) ((zb - za) / metres) : Float.NaN;
        attr.reset();
        attr.kind = kind;
        attr.roadClass = RoadClass.NONE;
        attr.surface = Surface.OFFROAD;
        attr.lengthM = metres;
        attr.landClass = seg.landClass();
        attr.flags = seg.water() ? EdgeFlags.WATER : 0;
        attr.crossSlope = seg.crossSlope();
        attr.grade = grade;
        builder.addEdge(a, b, attr, null);
        attr.grade = -grade;
        builder.addEdge(b, a, attr, null);
    }
}
