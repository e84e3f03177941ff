package org.robustroute.graph.index;

import java.util.Arrays;
import java.util.function.IntConsumer;
import java.util.function.IntPredicate;
import org.robustroute.graph.BBox;
import org.robustroute.graph.GeoMath;
import org.robustroute.graph.Graph;
import org.robustroute.graph.routing.Snap;
import org.robustroute.graph.util.IntList;

/**
 * Spatial queries over a graph's edge polylines and nodes: nearest point on the nearest edge, nearest node, every
 * edge within a circle, every edge in a box.
 * <p>
 * A uniform grid of square cells (in metres at the graph's centre latitude) covers every node and geometry point;
 * each cell lists the edges with a polyline segment crossing it, and the nodes inside it. Distances are exact
 * point-to-segment distances in a local equirectangular projection centred on the query point (spherical earth of
 * {@link GeoMath#MEAN_RADIUS_M}); over the few kilometres a query spans they differ from geodesic distances by well
 * under 0.1 %. Longitudes are not wrapped at the antimeridian.
 * <p>
 * Immutable after construction; queries are safe from any number of threads.
 */
public final class LocationIndex {
    /** Cells wanted per indexed segment: about one segment per cell keeps both cell lists and ring scans short. */
    private static final double CELLS_PER_SEGMENT = 1.0;
    private static final int MAX_CELLS = 1 << 22;
    private static final double MIN_CELL_M = 5;
    private static final double METRES_PER_DEG_LAT = GeoMath.metresPerDegreeLat();

    private final Graph graph;
    private final double minLat;
    private final double minLon;
    private final double cellLat;    // cell height, degrees
    private final double cellLon;    // cell width, degrees
    private final int nx;
    private final int ny;
    private final int[] edgeCellStart;
    private final int[] edgeCellIds;
    private final int[] nodeCellStart;
    private final int[] nodeCellIds;
    /** For an index made by {@link #forSnaps}: the points (lat, lon interleaved) and radius it answers; else null. */
    private final double[] snapPoints;
    private final double snapRadiusM;
    /** For an index made by {@link #forSnaps}: per cell whether it lists its edges (others list none); else null. */
    private final boolean[] listed;

    /** Builds the index with a cell size chosen from the graph's extent and segment count. */
    public LocationIndex(Graph graph) {
        this(graph, Double.NaN);
    }

    /**
     * Builds the index.
     *
     * @param cellSizeM side of a grid cell, metres; NaN to choose it from the graph's extent and segment count
     */
    public LocationIndex(Graph graph, double cellSizeM) {
        this(graph, cellSizeM, null, 0);
    }

    /**
     * An index that answers only {@link #snap(double, double, double, IntPredicate)} at the given points within
     * the given radius (any edge filter), for a command that places a few points on a large graph: it has the
     * grid of {@link #LocationIndex(Graph)} but lists edges and nodes only in the cells such a snap scans, so its
     * snaps are those of the full index (the same cells in the same order, each with all its edges) at a fraction
     * of the building time. Any other query throws {@link IllegalArgumentException}.
     *
     * @param radiusM the largest snap radius that will be asked, metres
     * @param latLon  the points, interleaved latitude and longitude, degrees
     */
    public static LocationIndex forSnaps(Graph graph, double radiusM, double... latLon) {
        if (!(radiusM >= 0) || Double.isInfinite(radiusM) || latLon.length % 2 != 0) {
            throw new IllegalArgumentException("snap radius " + radiusM + " m or " + latLon.length + " coordinates");
        }
        return new LocationIndex(graph, Double.NaN, latLon.clone(), radiusM);
    }

    private LocationIndex(Graph graph, double cellSizeM, double[] snapPoints, double snapRadiusM) {
        this.graph = graph;
        this.snapPoints = snapPoints;
        this.snapRadiusM = snapRadiusM;
        // the graph's node box, widened by the edges' inner points (plain minima and maxima: a BBox per point cost
        // seconds on a large merged graph)
        BBox nodes = graph.bounds();
        double loLat = nodes.minLat();
        double loLon = nodes.minLon();
        double hiLat = nodes.maxLat();
        double hiLon = nodes.maxLon();
        // a terrain grid's edges are straight (two points each) between nodes inside the node box: only the
        // explicit edges can widen it, and the grid's edges count one segment each
        long segments = graph.liveEdgeCount();
        for (int e = 0, m = graph.explicitEdgeCount(); e < m; e++) {
            int pc = graph.pointCount(e);
            segments += pc - 2;
            for (int i = 1; i < pc - 1; i++) {
                double lat = graph.pointLat(e, i);
                double lon = graph.pointLon(e, i);
                loLat = Math.min(loLat, lat);
                hiLat = Math.max(hiLat, lat);
                loLon = Math.min(loLon, lon);
                hiLon = Math.max(hiLon, lon);
            }
        }
        BBox box = new BBox(loLon, loLat, hiLon, hiLat);
        if (box.isEmpty()) {
            box = new BBox(0, 0, 0, 0);
        }
        double midLat = (box.minLat() + box.maxLat()) / 2;
        double mPerDegLon = Math.max(GeoMath.metresPerDegreeLon(midLat), 1e-3);
        double heightM = (box.maxLat() - box.minLat()) * METRES_PER_DEG_LAT;
        double widthM = (box.maxLon() - box.minLon()) * mPerDegLon;
        double cell = cellSizeM;
        if (Double.isNaN(cell)) {
            double cells = Math.max(1, Math.min(MAX_CELLS, segments * CELLS_PER_SEGMENT));
            double area = Math.max(widthM, MIN_CELL_M) * Math.max(heightM, MIN_CELL_M);
            cell = Math.max(MIN_CELL_M, Math.sqrt(area / cells));
        } else if (!(cell > 0) || Double.isInfinite(cell)) {
            throw new IllegalArgumentException("cell size " + cellSizeM + " m must be positive");
        }
        // never more than MAX_CELLS cells, whatever the caller asked for
        cell = Math.max(cell, Math.sqrt(Math.max(widthM, 1) * Math.max(heightM, 1) / MAX_CELLS));
        this.cellLat = cell / METRES_PER_DEG_LAT;
        this.cellLon = cell / mPerDegLon;
        this.minLat = box.minLat();
        this.minLon = box.minLon();
        this.nx = Math.max(1, (int) Math.floor((box.maxLon() - box.minLon()) / cellLon) + 1);
        this.ny = Math.max(1, (int) Math.floor((box.maxLat() - box.minLat()) / cellLat) + 1);

        int cells = nx * ny;
        SnapArea area = snapPoints == null ? null : new SnapArea(this, snapPoints, snapRadiusM);
        int[][] lists = area == null ? allEdgeLists(cells) : area.edgeLists(cells);
        this.edgeCellStart = lists[0];
        this.edgeCellIds = lists[1];
        this.listed = area == null ? null : area.covered;

        // an index for snaps answers no nearest-node query: it lists no nodes
        int[] nodeStart = new int[area == null ? cells + 1 : 1];
        this.nodeCellStart = nodeStart;
        if (area == null) {
            forEachNodeCell((c, n) -> nodeStart[c + 1]++);
            for (int c = 0; c < cells; c++) {
                nodeStart[c + 1] += nodeStart[c];
            }
        }
        int[] nodeIds = new int[nodeStart[nodeStart.length - 1]];
        this.nodeCellIds = nodeIds;
        if (area == null) {
            int[] nodeFill = Arrays.copyOf(nodeStart, cells);
            forEachNodeCell((c, n) -> nodeIds[nodeFill[c]++] = n);
        }
    }

    /** Calls the action with each node and its cell. */
    private void forEachNodeCell(CellAction action) {
        for (int n = 0; n < graph.nodeCount(); n++) {
            if (graph.isNode(n)) {
                action.accept(cellOf(graph.lat(n), graph.lon(n)), n);
            }
        }
    }

    /** @return per cell the start of its list (cells + 1 values) and the lists: every edge, increasing per cell */
    private int[][] allEdgeLists(int cells) {
        int[] last = new int[cells];
        int[] counts = new int[cells + 1];
        forEachEdgeCell(last, (c, edge) -> counts[c + 1]++);
        for (int c = 0; c < cells; c++) {
            counts[c + 1] += counts[c];
        }
        int[] ids = new int[counts[cells]];
        int[] fill = Arrays.copyOf(counts, cells);
        forEachEdgeCell(last, (c, edge) -> ids[fill[c]++] = edge);
        return new int[][]{counts, ids};
    }

    /** Calls the action once per edge and cell its polyline crosses; last is scratch, cells long. */
    private void forEachEdgeCell(int[] last, CellAction action) {
        Arrays.fill(last, -1);
        for (int e = 0; e < graph.edgeCount(); e++) {
            final int edge = e;
            if (graph.isEdge(edge)) {
                forEachCellOf(edge, c -> {
                    if (last[c] != edge) {
                        last[c] = edge;
                        action.accept(c, edge);
                    }
                });
            }
        }
    }

    private interface CellAction {
        void accept(int cell, int id);
    }

    /** Refuses a query a {@link #forSnaps} index cannot answer as the full index would. */
    private void requireFull(String query) {
        if (snapPoints != null) {
            throw new IllegalArgumentException(query + " on an index made for snaps at given points only");
        }
    }

    private void requireSnapPoint(double lat, double lon, double radiusM) {
        if (snapPoints == null) {
            return;
        }
        for (int i = 0; i < snapPoints.length; i += 2) {
            if (snapPoints[i] == lat && snapPoints[i + 1] == lon && radiusM <= snapRadiusM) {
                return;
            }
        }
        throw new IllegalArgumentException("snap at " + lat + "," + lon + " within " + radiusM
                + " m on an index made for snaps at other points or within " + snapRadiusM + " m");
    }

    /** @return the indexed graph */
    public Graph graph() {
        return graph;
    }

    /** @return the side of a grid cell, metres (north-south) */
    public double cellSizeM() {
        return cellLat * METRES_PER_DEG_LAT;
    }

    // the grid's shape, for SnapArea
    int nx() {
        return nx;
    }

    int ny() {
        return ny;
    }

    double minLon() {
        return minLon;
    }

    double minLat() {
        return minLat;
    }

    /** @return cell width, degrees */
    double cellLon() {
        return cellLon;
    }

    /** @return cell height, degrees */
    double cellLat() {
        return cellLat;
    }

    int clampX(int ix) {
        return Math.max(0, Math.min(nx - 1, ix));
    }

    int clampY(int iy) {
        return Math.max(0, Math.min(ny - 1, iy));
    }

    /** @return the longitude in cell widths east of the grid's west edge */
    double u(double lon) {
        return (lon - minLon) / cellLon;
    }

    /** @return the latitude in cell heights north of the grid's south edge */
    double v(double lat) {
        return (lat - minLat) / cellLat;
    }

    private int cellOf(double lat, double lon) {
        return clampY((int) Math.floor(v(lat))) * nx + clampX((int) Math.floor(u(lon)));
    }

    /** Calls back every cell that a segment of the edge's polyline crosses (a cell may come more than once). */
    void forEachCellOf(int e, IntConsumer cell) {
        int pc = graph.pointCount(e);
        double u0 = u(graph.pointLon(e, 0));
        double v0 = v(graph.pointLat(e, 0));
        for (int i = 1; i < pc; i++) {
            double u1 = u(graph.pointLon(e, i));
            double v1 = v(graph.pointLat(e, i));
            int x0 = clampX((int) Math.floor(Math.min(u0, u1)));
            int x1 = clampX((int) Math.floor(Math.max(u0, u1)));
            int y0 = clampY((int) Math.floor(Math.min(v0, v1)));
            int y1 = clampY((int) Math.floor(Math.max(v0, v1)));
            if ((x1 - x0) <= 1 && (y1 - y0) <= 1) {
                for (int iy = y0; iy <= y1; iy++) {
                    for (int ix = x0; ix <= x1; ix++) {
                        cell.accept(iy * nx + ix);
                    }
                }
            } else {
                // a long diagonal segment crosses few of the cells of its box: list only those
                Clip.forEachHitCell(u0, v0, u1, v1, x0, x1, y0, y1, (ix, iy) -> cell.accept(iy * nx + ix));
            }
            u0 = u1;
            v0 = v1;
        }
    }

    /** @return the nearest point on the nearest edge, whatever its distance; null only for a graph with no edge */
    public Snap snap(double lat, double lon) {
        return snap(lat, lon, Double.POSITIVE_INFINITY, e -> true);
    }

    /**
     * @param maxRadiusM search radius, metres
     * @return the nearest point on the nearest edge within the radius, or null when no edge comes that close
     */
    public Snap snap(double lat, double lon, double maxRadiusM) {
        return snap(lat, lon, maxRadiusM, e -> true);
    }

    /**
     * @param maxRadiusM search radius, metres
     * @param edgeFilter which edges may be snapped to (for example only road edges, or only feasible ones)
     * @return the nearest point on the nearest accepted edge within the radius, or null when there is none. Of
     * edges at the same distance (an edge and its reverse) the first found wins.
     */
    public Snap snap(double lat, double lon, double maxRadiusM, IntPredicate edgeFilter) {
        requireSnapPoint(lat, lon, maxRadiusM);
        Projection p = new Projection(lat, lon);
        double cellM = Math.min(cellLon * p.kx, cellLat * p.ky);
        int qx = (int) Math.floor(u(lon));
        int qy = (int) Math.floor(v(lat));
        int rStart = Math.max(0, Math.max(Math.max(-qx, qx - (nx - 1)), Math.max(-qy, qy - (ny - 1))));
        int rEnd = Math.max(Math.max(qx, nx - 1 - qx), Math.max(qy, ny - 1 - qy));
        double[] best = {Double.POSITIVE_INFINITY};
        int[] bestEdge = {-1};
        int[] bestSeg = {0};
        double[] bestT = {0};
        double[] seg = new double[2];
        for (int r = rStart; r <= rEnd; r++) {
            if ((r - 1) * cellM > maxRadiusM) {
                break;
            }
            forEachCellInRing(qx, qy, r, c -> {
                if (listed != null && !listed[c]) {
                    return;
                }
                for (int k = edgeCellStart[c]; k < edgeCellStart[c + 1]; k++) {
                    int e = edgeCellIds[k];
                    if (!edgeFilter.test(e)) {
                        continue;
                    }
                    double d = p.nearestOnEdge(graph, e, seg);
                    if (d < best[0]) {
                        best[0] = d;
                        bestEdge[0] = e;
                        bestSeg[0] = (int) seg[0];
                        bestT[0] = seg[1];
                    }
                }
            });
            // every cell not yet scanned lies at least r cells from the query's cell
            if (best[0] <= r * cellM) {
                break;
            }
        }
        if (bestEdge[0] < 0 || best[0] > maxRadiusM) {
            return null;
        }
        return snapOf(bestEdge[0], bestSeg[0], bestT[0], lat, lon, best[0]);
    }

    private Snap snapOf(int e, int segment, double t, double qLat, double qLon, double distance) {
        double run = 0;
        double total = 0;
        double segLen = 0;
        int pc = graph.pointCount(e);
        for (int i = 1; i < pc; i++) {
            double s = GeoMath.haversine(graph.pointLat(e, i - 1), graph.pointLon(e, i - 1), graph.pointLat(e, i),
                    graph.pointLon(e, i));
            if (i - 1 < segment) {
                run += s;
            } else if (i - 1 == segment) {
                segLen = s;
            }
            total += s;
        }
        double fraction = total > 0 ? Math.max(0, Math.min(1, (run + t * segLen) / total)) : 0;
        double la0 = graph.pointLat(e, segment);
        double lo0 = graph.pointLon(e, segment);
        double la1 = graph.pointLat(e, segment + 1);
        double lo1 = graph.pointLon(e, segment + 1);
        return new Snap(e, fraction, la0 + t * (la1 - la0), lo0 + t * (lo1 - lo0), qLat, qLon, distance);
    }

    /** Calls back the in-grid cells whose index differs from (qx, qy) by exactly r in x or y and at most r in both. */
    private void forEachCellInRing(int qx, int qy, int r, IntConsumer cell) {
        int y0 = Math.max(0, qy - r);
        int y1 = Math.min(ny - 1, qy + r);
        int x0 = Math.max(0, qx - r);
        int x1 = Math.min(nx - 1, qx + r);
        for (int iy = y0; iy <= y1; iy++) {
            if (iy == qy - r || iy == qy + r) {
                for (int ix = x0; ix <= x1; ix++) {
                    cell.accept(iy * nx + ix);
                }
            } else {
                if (qx - r >= 0 && qx - r < nx) {
                    cell.accept(iy * nx + qx - r);
                }
                if (r > 0 && qx + r >= 0 && qx + r < nx) {
                    cell.accept(iy * nx + qx + r);
                }
            }
        }
    }

    /** @return the nearest node, whatever its distance, or -1 for a graph without nodes */
    public int nearestNode(double lat, double lon) {
        return nearestNode(lat, lon, Double.POSITIVE_INFINITY);
    }

    /**
     * @param maxRadiusM search radius, metres
     * @return the nearest node within the radius (the lowest id of equally near ones), or -1 when none is
     */
    public int nearestNode(double lat, double lon, double maxRadiusM) {
        requireFull("nearest node");
        Projection p = new Projection(lat, lon);
        double cellM = Math.min(cellLon * p.kx, cellLat * p.ky);
        int qx = (int) Math.floor(u(lon));
        int qy = (int) Math.floor(v(lat));
        int rStart = Math.max(0, Math.max(Math.max(-qx, qx - (nx - 1)), Math.max(-qy, qy - (ny - 1))));
        int rEnd = Math.max(Math.max(qx, nx - 1 - qx), Math.max(qy, ny - 1 - qy));
        double[] best = {Double.POSITIVE_INFINITY};
        int[] bestNode = {-1};
        for (int r = rStart; r <= rEnd; r++) {
            if ((r - 1) * cellM > maxRadiusM) {
                break;
            }
            forEachCellInRing(qx, qy, r, c -> {
                for (int k = nodeCellStart[c]; k < nodeCellStart[c + 1]; k++) {
                    int n = nodeCellIds[k];
                    double d = Math.hypot(p.x(graph.lon(n)), p.y(graph.lat(n)));
                    if (d < best[0] || (d == best[0] && n < bestNode[0])) {
                        best[0] = d;
                        bestNode[0] = n;
                    }
                }
            });
            if (best[0] <= r * cellM) {
                break;
            }
        }
        return best[0] <= maxRadiusM ? bestNode[0] : -1;
    }

    /**
     * Every edge whose polyline comes within the radius of the centre, both directions of a two-way road alike
     * (the roadblock simulator closes these).
     *
     * @param radiusM circle radius, metres
     * @return the edge ids in increasing order
     */
    public int[] edgesCrossingCircle(double lat, double lon, double radiusM) {
        Projection p = new Projection(lat, lon);
        double dLat = radiusM / p.ky;
        double dLon = radiusM / p.kx;
        int[] candidates = candidates(lat - dLat, lon - dLon, lat + dLat, lon + dLon);
        IntList out = new IntList();
        double[] seg = new double[2];
        for (int e : candidates) {
            if (p.nearestOnEdge(graph, e, seg) <= radiusM) {
                out.add(e);
            }
        }
        return out.toArray();
    }

    /**
     * Calls back, in increasing id order, every edge with a polyline point inside the box or a segment crossing
     * it (the map paints only these).
     */
    public void edgesInBox(BBox box, IntConsumer edges) {
        if (box.isEmpty()) {
            return;
        }
        for (int e : candidates(box.minLat(), box.minLon(), box.maxLat(), box.maxLon())) {
            if (Clip.polylineHitsBox(graph, e, box)) {
                edges.accept(e);
            }
        }
    }

    /** @return distinct ids, sorted, of the edges listed in the cells overlapping the box */
    private int[] candidates(double lat0, double lon0, double lat1, double lon1) {
        requireFull("edges near a point or in a box");
        double ua = u(lon0);
        double ub = u(lon1);
        double va = v(lat0);
        double vb = v(lat1);
        if (ub < 0 || va >= ny || vb < 0 || ua >= nx) {
            return new int[0];
        }
        int x0 = clampX((int) Math.floor(ua));
        int x1 = clampX((int) Math.floor(ub));
        int y0 = clampY((int) Math.floor(va));
        int y1 = clampY((int) Math.floor(vb));
        IntList ids = new IntList();
        for (int iy = y0; iy <= y1; iy++) {
            for (int ix = x0; ix <= x1; ix++) {
                int c = iy * nx + ix;
                for (int k = edgeCellStart[c]; k < edgeCellStart[c + 1]; k++) {
                    ids.add(edgeCellIds[k]);
                }
            }
        }
        int[] a = ids.toArray();
        if (a.length > graph.edgeCount() / 16) {
            // a box over much of the graph (the whole map in view): a bit set sorts and dedupes in linear time
            long[] seen = new long[(graph.edgeCount() + 63) >>> 6];
            for (int e : a) {
                seen[e >>> 6] |= 1L << e;
            }
            IntList out = new IntList();
            for (int w = 0; w < seen.length; w++) {
                for (long bits = seen[w]; bits != 0; bits &= bits - 1) {
                    out.add((w << 6) + Long.numberOfTrailingZeros(bits));
                }
            }
            return out.toArray();
        }
        Arrays.sort(a);
        int n = 0;
        for (int i = 0; i < a.length; i++) {
            if (n == 0 || a[n - 1] != a[i]) {
                a[n++] = a[i];
            }
        }
        return Arrays.copyOf(a, n);
    }

    /**
     * @return the distance from the point to the edge's polyline, metres, in the local projection centred on the
     * point (the metric of every query of this class)
     */
    public static double distanceToEdgeM(Graph g, int edge, double lat, double lon) {
        return new Projection(lat, lon).nearestOnEdge(g, edge, new double[2]);
    }
}
