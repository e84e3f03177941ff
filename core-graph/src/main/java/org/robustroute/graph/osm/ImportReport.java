package org.robustroute.graph.osm;

import java.util.List;
import java.util.Locale;

/**
 * What an OSM import read, kept and dropped.
 *
 * @param source           the OSM file name
 * @param format           the format it was read as
 * @param waysRead         OSM ways in the file
 * @param roadWaysKept     ways kept as drivable roads
 * @param nodes            graph nodes in the result
 * @param edges            directed graph edges in the result
 * @param droppedNodes     nodes left out because they are not in the largest strongly connected component
 * @param droppedEdges     edges left out with them
 * @param warningCount     number of repairs made (missing nodes, unreadable maxspeed, ...)
 * @param warnings         the first warning messages (at most {@link ImportWarnings#DEFAULT_KEPT})
 * @param seconds          wall-clock time of the whole import, seconds
 * @param rules            lines counting the limits, access tags, barriers and turn restrictions read and applied
 */
public record ImportReport(String source, OsmFormat format, long waysRead, long roadWaysKept, int nodes, int edges,
                           int droppedNodes, int droppedEdges, long warningCount, List<String> warnings,
                           double seconds, List<String> rules) {
    public ImportReport {
        warnings = List.copyOf(warnings);
        rules = List.copyOf(rules);
    }

    /** @return a few lines for the command line */
    public String summary() {
        StringBuilder sb = new StringBuilder();
        sb.append(String.format(Locale.ROOT, "Imported %s (%s) in %.2f s%n", source, format.description(),
                seconds));
        sb.append(String.format(Locale.ROOT, "  ways read %d, road ways kept %d%n", waysRead, roadWaysKept));
        sb.append(String.format(Locale.ROOT, "  graph: %d nodes, %d directed edges%n", nodes, edges));
        sb.append(String.format(Locale.ROOT,
                "  dropped outside the largest strongly connected component: %d nodes, %d edges%n",
                droppedNodes, droppedEdges));
        for (String r : rules) {
            sb.append("  ").append(r).append(System.lineSeparator());
        }
        sb.append(String.format(Locale.ROOT, "  warnings: %d%n", warningCount));
        for (String w : warnings) {
            sb.append("    ").append(w).append(System.lineSeparator());
        }
        if (warningCount > warnings.size()) {
            sb.append(String.format(Locale.ROOT, "    ... and %d more%n", warningCount - warnings.size()));
        }
        return sb.toString();
    }
}
