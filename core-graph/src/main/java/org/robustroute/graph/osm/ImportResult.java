package org.robustroute.graph.osm;

import org.robustroute.graph.Graph;

/**
 * The outcome of an OSM import.
 *
 * @param graph  the road graph, reduced to its largest strongly connected component
 * @param report what was read, kept and dropped
 */
public record ImportResult(Graph graph, ImportReport report) {
}
