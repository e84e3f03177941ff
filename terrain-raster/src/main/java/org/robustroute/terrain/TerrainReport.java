package org.robustroute.terrain;

import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * What a terrain merge produced.
 *
 * @param roadNodes       road nodes of the input graph
 * @param terrainNodes    terrain grid nodes added
 * @param terrainEdges    directed terrain edges added (two per neighbour pair)
 * @param linkEdges       directed link edges added (two per road node - terrain node pair)
 * @param rejectedEdges   neighbour pairs of valid terrain nodes refused, by reason
 * @param rejectedLinks   road node - terrain node candidate links refused, by reason
 * @param warnings        messages for the user (unknown class codes, ...)
 * @param gridColumns     grid columns (west to east)
 * @param gridRows        grid rows (south to north)
 * @param pixelsDecoded   raster pixels decoded (elevation plus classes; a block read twice counts twice)
 * @param seconds         wall time of the merge, seconds
 */
public record TerrainReport(int roadNodes, int terrainNodes, long terrainEdges, long linkEdges,
                            Map<String, Long> rejectedEdges, Map<String, Long> rejectedLinks, List<String> warnings,
                            int gridColumns, int gridRows, long pixelsDecoded, double seconds) {

    /** @return decoded megapixels per second */
    public double megapixelsPerSecond() {
        return seconds > 0 ? pixelsDecoded / 1e6 / seconds : 0;
    }

    /** @return a multi-line summary for the command line */
    public String summary() {
        StringBuilder b = new StringBuilder();
        b.append(String.format(Locale.ROOT, "road nodes      %,d%n", roadNodes));
        b.append(String.format(Locale.ROOT, "terrain nodes   %,d (grid %d x %d)%n", terrainNodes, gridColumns,
                gridRows));
        b.append(String.format(Locale.ROOT, "terrain edges   %,d%n", terrainEdges));
        b.append(String.format(Locale.ROOT, "link edges      %,d%n", linkEdges));
        b.append("rejected edges  ").append(rejectedEdges.isEmpty() ? "none" : "").append(System.lineSeparator());
        rejectedEdges.forEach((k, v) -> b.append(String.format(Locale.ROOT, "  %-28s %,d%n", k, v)));
        b.append("rejected links  ").append(rejectedLinks.isEmpty() ? "none" : "").append(System.lineSeparator());
        rejectedLinks.forEach((k, v) -> b.append(String.format(Locale.ROOT, "  %-28s %,d%n", k, v)));
        for (String w : warnings) {
            b.append("warning: ").append(w).append(System.lineSeparator());
        }
        b.append(String.format(Locale.ROOT, "%.1f s, %.1f Mpx decoded (%.1f Mpx/s)%n", seconds, pixelsDecoded / 1e6,
                megapixelsPerSecond()));
        return b.toString();
    }
}
