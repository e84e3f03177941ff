package org.robustroute.graph.routing;

/**
 * A query point placed on the nearest point of the nearest edge.
 *
 * @param edge      the edge the point lies on
 * @param fraction  where on the edge, as a fraction of its length from its source node (0..1)
 * @param lat       latitude of the snapped point, degrees
 * @param lon       longitude of the snapped point, degrees
 * @param queryLat  latitude asked for, degrees
 * @param queryLon  longitude asked for, degrees
 * @param distanceM distance from the query point to the snapped point, metres
 */
public record Snap(int edge, double fraction, double lat, double lon, double queryLat, double queryLon,
                   double distanceM) {

    /** @return a snap exactly at the source node of an edge (fraction 0) */
    public static Snap atSource(org.robustroute.graph.Graph g, int edge) {
        int n = g.source(edge);
        return new Snap(edge, 0, g.lat(n), g.lon(n), g.lat(n), g.lon(n), 0);
    }
}
