package org.robustroute.terrain;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import org.robustroute.graph.EdgeFlags;
import org.robustroute.graph.EdgeKind;
import org.robustroute.graph.NodeKind;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphBuilder;
import org.robustroute.graph.Progress;
import org.robustroute.graph.TerrainCells;

/**
 * Links each road node that is not only on bridge or tunnel edges both ways to its nearest terrain nodes: up to
 * the configured number within the link radius, nearest first, each link validated like a terrain edge.
 */
final class RoadTerrainLinker {
    /**
     * What the linking did.
     *
     * @param linkEdges link edges added (two per linked pair)
     * @param rejected  refused links by reason
     */
    record Links(long linkEdges, Map<String, Long> rejected) {
    }

    private final Graph roads;
    private final TerrainGrid grid;
    private final ElevationSource dem;
    private final ClassSource classes;
    private final TerrainParams p;
    private final SegmentValidator validator;
    private final OffroadEdges edges;
    private final GraphBuilder builder;

    RoadTerrainLinker(Graph roads, TerrainGrid grid, ElevationSource dem, ClassSource classes, TerrainParams p,
                      SegmentValidator validator, OffroadEdges edges, GraphBuilder builder) {
        this.roads = roads;
        this.grid = grid;
        this.dem = dem;
        this.classes = classes;
        this.p = p;
        this.validator = validator;
        this.edges = edges;
        this.builder = builder;
    }

    /**
     * Adds the links; road node heights must already be set in the builder.
     *
     * @param progress receives "links" progress; may cancel
     */
    Links link(Progress progress) {
        Map<String, Long> rejected = new TreeMap<>();
        long linkEdges = 0;
        int roadCount = roads.nodeCount();
        boolean[] linkable = linkableNodes();
        int nx = grid.nx;
        int ny = grid.ny;
        double s = grid.spacingM;
        double radius = p.linkRadiusM();
        int reach = (int) Math.ceil(radius / s);
        double[] one = new double[2];
        int[] idx = new int[1];
        List<double[]> cand = new ArrayList<>();
        for (int n = 0; n < roadCount; n++) {
            if ((n & 1023) == 0) {
                progress.checkCancelled();
                progress.update("links", n, roadCount);
            }
            if (!linkable[n] || p.linkMax() == 0) {
                continue;
            }
            double lon = roads.lon(n);
            double lat = roads.lat(n);
            double fx = (lon - grid.area.minLon()) * grid.kx / s;
            double fy = (lat - grid.area.minLat()) * grid.ky / s;
            if (fx < -reach || fy < -reach || fx > nx - 1 + reach || fy > ny - 1 + reach) {
                continue;
            }
            cand.clear();
            int i0 = Math.max(0, (int) Math.floor(fx) - reach);
            int i1 = Math.min(nx - 1, (int) Math.ceil(fx) + reach);
            int j0 = Math.max(0, (int) Math.floor(fy) - reach);
            int j1 = Math.min(ny - 1, (int) Math.ceil(fy) + reach);
            for (int j = j0; j <= j1; j++) {
                for (int i = i0; i <= i1; i++) {
                    int g = j * nx + i;
                    if (grid.nodeId[g] < 0) {
                        continue;
                    }
                    double d = Math.hypot((i - fx) * s, (j - fy) * s);
                    if (d <= radius) {
                        cand.add(new double[]{d, g});
                    }
                }
            }
            if (cand.isEmpty()) {
                continue;
            }
            cand.sort((a, b) -> Double.compare(a[0], b[0]));
            one[0] = lon;
            one[1] = lat;
            double[] cp = new double[2];
            TerrainGrid.locate(classes, one, 1, idx, cp);
            int rc = idx[0];
            double[] dp = new double[2];
            int rd = -1;
            if (dem != null) {
                TerrainGrid.locate(dem, one, 1, idx, dp);
                rd = idx[0];
            }
            float zRoad = builder.elevation(n);
            int made = 0;
            for (double[] c : cand) {
                if (made >= p.linkMax()) {
                    break;
                }
                int g = (int) c[1];
                int gi = g % nx;
                int gj = g / nx;
                double dx = (gi - fx) * s;
                double dy = (gj - fy) * s;
                double len = Math.hypot(dx, dy);
                double ux = len > 0 ? dx / len : 1;
                double uy = len > 0 ? dy / len : 0;
                SegmentValidator.Segment seg = validator.validate(rc, cp[0], cp[1], grid.cIdx[g], grid.cPx[g],
                        grid.cPy[g], rd, dp[0], dp[1], grid.dIdx[g], grid.dPx[g], grid.dPy[g],
                        lon, lat, grid.lon(gi), grid.lat(gj), ux, uy);
                if (!seg.accepted()) {
                    rejected.merge(seg.refusal(), 1L, Long::sum);
                    continue;
                }
                double metres = Math.max(0.01, TerrainCells.shortDistance(lat, lon, grid.lat(gj), grid.lon(gi)));
                edges.addPair(n, grid.nodeId[g], zRoad, grid.elev[g], metres, EdgeKind.LINK, seg);
                linkEdges += 2;
                made++;
            }
        }
        progress.update("links", roadCount, roadCount);
        return new Links(linkEdges, rejected);
    }

    /** @return per road node: whether it lies on a road edge that is neither bridge nor tunnel, and is no turn copy */
    private boolean[] linkableNodes() {
        boolean[] linkable = new boolean[roads.nodeCount()];
        for (int e = 0; e < roads.edgeCount(); e++) {
            if (roads.edgeKind(e) == EdgeKind.ROAD
                    && (roads.flags(e) & (EdgeFlags.BRIDGE | EdgeFlags.TUNNEL)) == 0) {
                linkable[roads.source(e)] = true;
                linkable[roads.target(e)] = true;
            }
        }
        // a turn-state copy of a junction (turn restriction, barrier) stands for "arrived over one edge": a link
        // into it would skip that edge and with it the ban, so only the junction itself is linked
        for (int n = 0; n < linkable.length; n++) {
            linkable[n] &= roads.nodeKind(n) != NodeKind.TURN;
        }
        return linkable;
    }
}
