package org.robustroute.robustness.sim;

import org.robustroute.graph.BBox;
import org.robustroute.graph.EdgeGeometry;
import org.robustroute.graph.Graph;
import org.robustroute.graph.util.DoubleList;

/**
 * An area that closes every edge whose geometry touches it, in both directions and whatever the edge kind (road,
 * terrain, link). Implementations are immutable.
 */
public sealed interface Roadblock permits CircleBlock, PolygonBlock {

    /** @return a box, degrees, holding everything an edge must come near to be closed */
    BBox bounds();

    /** @return true when the point lies inside the block (boundary included), degrees */
    boolean contains(double lat, double lon);

    /** @return true when the polyline (at least one point, degrees) touches the block */
    boolean crossesPolyline(double[] lats, double[] lons);

    /** @return latitude of the point that stands for the block in reports, degrees */
    double refLat();

    /** @return longitude of the point that stands for the block in reports, degrees */
    double refLon();

    /** @return true when the edge's whole polyline touches the block */
    default boolean crossesEdge(Graph g, int edge) {
        int n = g.pointCount(edge);
        double[] lats = new double[n];
        double[] lons = new double[n];
        for (int i = 0; i < n; i++) {
            lats[i] = g.pointLat(edge, i);
            lons[i] = g.pointLon(edge, i);
        }
        return crossesPolyline(lats, lons);
    }

    /** @return true when the part of the edge between the two length fractions touches the block */
    default boolean crossesEdgePart(Graph g, int edge, double from, double to) {
        if (from <= 0 && to >= 1) {
            return crossesEdge(g, edge);
        }
        DoubleList lats = new DoubleList();
        DoubleList lons = new DoubleList();
        EdgeGeometry.appendPart(g, edge, from, to, false, lats, lons);
        return crossesPolyline(lats.toArray(), lons.toArray());
    }
}
