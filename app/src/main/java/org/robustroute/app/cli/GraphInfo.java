package org.robustroute.app.cli;

import java.util.Locale;
import java.util.Map;
import org.robustroute.graph.EdgeKind;
import org.robustroute.graph.Graph;
import org.robustroute.graph.NodeKind;
import org.robustroute.graph.TerrainCells;
import org.robustroute.graph.osm.RuleCounts;

/** A human-readable summary of a graph: counts per kind, bounding box, build parameters. */
final class GraphInfo {
    private GraphInfo() {
    }

    static String describe(Graph g) {
        StringBuilder sb = new StringBuilder();
        sb.append(String.format(Locale.ROOT, "nodes: %d (road %d, terrain %d, turn-state copies %d)%n", g.liveNodeCount(),
                g.countNodes(NodeKind.ROAD), g.countNodes(NodeKind.TERRAIN), g.countNodes(NodeKind.TURN)));
        sb.append(String.format(Locale.ROOT, "edges: %d (road %d, terrain %d, link %d)%n", g.liveEdgeCount(),
                g.countEdges(EdgeKind.ROAD), g.countEdges(EdgeKind.TERRAIN), g.countEdges(EdgeKind.LINK)));
        sb.append("bounding box (minlon,minlat,maxlon,maxlat): ").append(g.bounds()).append('\n');
        TerrainCells cells = g.terrainCells();
        if (cells != null) {
            sb.append(String.format(Locale.ROOT, "terrain grid: %d x %d cells, %d neighbours, %d of them nodes, %.1f"
                            + " bytes per cell%n", cells.nx(), cells.ny(), cells.neighbours(), cells.presentCount(),
                    (double) cells.bytes() / cells.cellCount()));
        }
        int withRules = 0;
        // grid edges carry no rules: only the explicit ones need looking at
        for (int e = 0; e < g.explicitEdgeCount(); e++) {
            withRules += g.ruleId(e) != 0 ? 1 : 0;
        }
        sb.append(String.format(Locale.ROOT, "road rules: %d distinct rules on %d edges%n",
                g.rules().ruleCount() - 1, withRules));
        for (String line : RuleCounts.lines(g.metadata())) {
            sb.append("    ").append(line).append('\n');
        }
        org.robustroute.graph.routing.Landmarks lm = g.landmarks();
        sb.append(lm == null ? "landmarks: none (alt and bialt search like astar and bidijkstra)\n"
                : String.format(Locale.ROOT, "landmarks: %d, lower bound %.0f km/h on roads, %.0f km/h off-road%n",
                lm.count(), lm.speeds().roadKmh(), lm.speeds().offRoadKmh()));
        if (!g.metadata().isEmpty()) {
            sb.append("build parameters:\n");
            for (Map.Entry<String, String> e : g.metadata().entrySet()) {
                if (e.getKey().startsWith(RuleCounts.PREFIX)) {
                    continue; // summed up under "road rules" above
                }
                sb.append("    ").append(e.getKey()).append(" = ").append(e.getValue()).append('\n');
            }
        }
        return sb.toString();
    }
}
