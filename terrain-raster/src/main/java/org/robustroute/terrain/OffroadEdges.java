package org.robustroute.terrain;

import org.robustroute.graph.EdgeAttributes;
import org.robustroute.graph.EdgeFlags;
import org.robustroute.graph.EdgeKind;
import org.robustroute.graph.GraphBuilder;
import org.robustroute.graph.RoadClass;
import org.robustroute.graph.Surface;

/** Adds validated off-road segments (terrain and link edges) to the graph, one edge each way. */
final class OffroadEdges {
    /** WGS84 semi-major axis, metres, and first eccentricity squared. */
    private static final double WGS84_A = 6_378_137.0;
    private static final double WGS84_E2 = 6.69437999014e-3;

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

    /**
     * Ellipsoidal distance of a short segment (up to a few hundred metres), metres: the local meridian radius
     * M = a(1 - e^2) / W^3 and prime-vertical radius N = a / W, W = sqrt(1 - e^2 sin^2 phi), at the mid
     * latitude; it agrees with the geodesic to well below a millimetre at grid spacings, at a fraction of the cost.
     */
    static double shortDistance(double lat1, double lon1, double lat2, double lon2) {
        double phi = Math.toRadians((lat1 + lat2) / 2);
        double sin = Math.sin(phi);
        double w2 = 1 - WGS84_E2 * sin * sin;
        double w = Math.sqrt(w2);
        double n = WGS84_A / w;
        double m = WGS84_A * (1 - WGS84_E2) / (w2 * w);
        double dy = m * Math.toRadians(lat2 - lat1);
        double dx = n * Math.cos(phi) * Math.toRadians(lon2 - lon1);
        return Math.sqrt(dx * dx + dy * dy);
    }
}
