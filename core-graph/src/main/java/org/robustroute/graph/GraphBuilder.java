package org.robustroute.graph;

import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.Map;
import org.robustroute.graph.util.ByteList;
import org.robustroute.graph.util.DoubleList;
import org.robustroute.graph.util.FloatList;
import org.robustroute.graph.util.IntList;
import org.robustroute.graph.util.LongList;
import org.robustroute.graph.rules.RoadRules;

/**
 * Collects nodes and directed edges and turns them into an immutable {@link Graph}.
 * <p>
 * Ids handed out by the builder are insertion indexes. {@link #build()} keeps node ids but sorts edges by source
 * node (stably), so edge ids of the built graph differ from the builder's; {@link #build()} can be called more
 * than once.
 */
public final class GraphBuilder {
    private DoubleList lat = new DoubleList();
    private DoubleList lon = new DoubleList();
    private FloatList elevation = new FloatList();
    private ByteList nodeKind = new ByteList();

    private IntList source = new IntList();
    private IntList target = new IntList();
    private DoubleList length = new DoubleList();
    private ByteList edgeKind = new ByteList();
    private ByteList roadClass = new ByteList();
    private ByteList surface = new ByteList();
    private FloatList speed = new FloatList();
    private FloatList grade = new FloatList();
    private FloatList crossSlope = new FloatList();
    private ByteList landClass = new ByteList();
    private IntList flags = new IntList();
    private LongList wayId = new LongList();
    private IntList nameId = new IntList();
    /** Where each edge's inner points start in geomLat/geomLon; the next edge's start (or the end) ends them. */
    private IntList geomStart = new IntList();
    private DoubleList geomLat = new DoubleList();
    private DoubleList geomLon = new DoubleList();
    private IntList ruleId = new IntList();
    private RoadRules rules = RoadRules.EMPTY;
    private final IntList turnNodes = new IntList();
    private final IntList turnBase = new IntList();

    private final Map<String, Integer> nameIndex = new HashMap<>();
    private final java.util.List<String> names = new java.util.ArrayList<>();
    private final Map<String, String> metadata = new LinkedHashMap<>();
    /** The implicit terrain grid, whose cells are nodes {@code cellBase..}; null when none is attached. */
    private TerrainCells cells;
    private int cellBase;

    /** @return a builder holding a copy of every node, edge and metadata entry of the graph, ids unchanged */
    public static GraphBuilder from(Graph g) {
        boolean[] all = new boolean[g.nodeCount()];
        java.util.Arrays.fill(all, true);
        return from(g, all);
    }

    /**
     * @param keep which nodes to keep, indexed by node id
     * @return a builder with the kept nodes (renumbered densely in id order) and the edges between them
     */
    public static GraphBuilder from(Graph g, boolean[] keep) {
        GraphBuilder b = new GraphBuilder();
        int[] newId = new int[g.nodeCount()];
        for (int n = 0; n < g.nodeCount(); n++) {
            newId[n] = keep[n] && g.isNode(n) ? b.addNode(g.lat(n), g.lon(n), g.elevation(n), g.nodeKind(n)) : -1;
        }
        EdgeAttributes a = new EdgeAttributes();
        // node by node in list order: on a graph of edge records that is edge id order; an implicit terrain grid
        // comes out as the edge records a merge without it makes
        int[] out = new int[g.maxDegree()];
        for (int v = 0; v < g.nodeCount(); v++) {
            int s = newId[v];
            for (int i = 0, k = s < 0 ? 0 : g.outEdges(v, out); i < k; i++) {
                int e = out[i];
                int t = newId[g.target(e)];
                if (t >= 0) {
                    b.addEdge(s, t, a.copyOf(g, e), innerPoints(g, e));
                }
            }
        }
        b.metadata.putAll(g.metadata());
        b.rules = g.rules();
        for (int n = 0; n < g.nodeCount(); n++) {
            int base = g.baseNode(n);
            if (base != n && newId[n] >= 0 && newId[base] >= 0) {
                b.markTurnCopy(newId[n], newId[base]);
            }
        }
        return b;
    }

    private static double[] innerPoints(Graph g, int e) {
        int inner = g.pointCount(e) - 2;
        double[] geom = new double[2 * inner];
        for (int i = 0; i < inner; i++) {
            geom[2 * i] = g.pointLat(e, i + 1);
            geom[2 * i + 1] = g.pointLon(e, i + 1);
        }
        return geom;
    }

    /**
     * Adds a node.
     *
     * @param latDeg    latitude, degrees WGS84
     * @param lonDeg    longitude, degrees WGS84
     * @param elevation metres above the geoid, NaN when unknown
     * @return the new node's id
     */
    public int addNode(double latDeg, double lonDeg, float elevation, NodeKind kind) {
        if (cells != null) {
            throw new IllegalStateException("nodes cannot be added after the terrain grid");
        }
        lat.add(latDeg);
        lon.add(lonDeg);
        this.elevation.add(elevation);
        nodeKind.add((byte) kind.ordinal());
        return lat.size() - 1;
    }

    /**
     * Adds a directed edge.
     *
     * @param from        source node id
     * @param to          target node id
     * @param a           attributes (copied); a NaN length is computed geodesically from the geometry
     * @param innerLatLon the points between the two nodes in edge direction, interleaved lat, lon (degrees);
     *                    null or empty for a straight edge
     * @return the builder's id of the edge
     */
    public int addEdge(int from, int to, EdgeAttributes a, double[] innerLatLon) {
        if (!exists(from) || !exists(to)) {
            throw new IllegalArgumentException("edge " + from + "->" + to + " refers to a node that does not exist");
        }
        int inner = innerLatLon == null ? 0 : innerLatLon.length / 2;
        geomStart.add(geomLat.size());
        double len = 0;
        double pLat = lat(from);
        double pLon = lon(from);
        for (int i = 0; i < inner; i++) {
            double la = innerLatLon[2 * i];
            double lo = innerLatLon[2 * i + 1];
            geomLat.add(la);
            geomLon.add(lo);
            if (Double.isNaN(a.lengthM)) {
                len += GeoMath.distance(pLat, pLon, la, lo);
            }
            pLat = la;
            pLon = lo;
        }
        if (Double.isNaN(a.lengthM)) {
            len += GeoMath.distance(pLat, pLon, lat(to), lon(to));
        } else {
            len = a.lengthM;
        }
        source.add(from);
        target.add(to);
        length.add(len);
        edgeKind.add((byte) a.kind.ordinal());
        roadClass.add((byte) a.roadClass.ordinal());
        surface.add((byte) a.surface.ordinal());
        speed.add(a.speedKmh);
        grade.add(a.grade);
        crossSlope.add(a.crossSlope);
        landClass.add((byte) a.landClass);
        flags.add(a.flags);
        wayId.add(a.osmWayId);
        nameId.add(internName(a.name));
        ruleId.add(a.ruleId);
        return source.size() - 1;
    }

    private int internName(String name) {
        if (name == null || name.isEmpty()) {
            return -1;
        }
        return nameIndex.computeIfAbsent(name, n -> {
            names.add(n);
            return names.size() - 1;
        });
    }

    /**
     * Makes the grid's cells nodes of the graph, with ids from {@link #nodeCount()} on (cell c is node
     * {@code nodeCount() + c} where it is present); its terrain edges are generated from it, and edges may be added
     * from and to its cells. No node may be added afterwards.
     */
    public void attachCells(TerrainCells grid) {
        if (cells != null) {
            throw new IllegalStateException("a terrain grid is attached already");
        }
        cellBase = lat.size();
        cells = grid;
    }

    /** @return the node id of the cell, or -1 when the cell is no node or no grid is attached */
    public int cellNode(int cell) {
        return cells == null || !cells.isPresent(cell) ? -1 : cellBase + cell;
    }

    private boolean exists(int node) {
        if (node >= 0 && node < lat.size()) {
            return true;
        }
        return cells != null && node >= cellBase && node - cellBase < cells.cellCount()
                && cells.isPresent(node - cellBase);
    }

    /** @return number of node ids so far (the attached grid's cells included) */
    public int nodeCount() {
        return cells == null ? lat.size() : cellBase + cells.cellCount();
    }

    /** @return number of edges so far */
    public int edgeCount() {
        return source.size();
    }

    public double lat(int node) {
        return node < lat.size() ? lat.get(node) : cells.cellLat(node - cellBase);
    }

    public double lon(int node) {
        return node < lat.size() ? lon.get(node) : cells.cellLon(node - cellBase);
    }

    public float elevation(int node) {
        return node < lat.size() ? elevation.get(node) : cells.height[node - cellBase];
    }

    public NodeKind nodeKind(int node) {
        return node < lat.size() ? NodeKind.of(nodeKind.get(node)) : NodeKind.TERRAIN;
    }

    /** Sets the elevation of a node, metres above the geoid. */
    public void setElevation(int node, float metres) {
        elevation.set(node, metres);
    }

    public int edgeSource(int edge) {
        return source.get(edge);
    }

    public int edgeTarget(int edge) {
        return target.get(edge);
    }

    public double edgeLength(int edge) {
        return length.get(edge);
    }

    public EdgeKind edgeKind(int edge) {
        return EdgeKind.of(edgeKind.get(edge));
    }

    public int edgeFlags(int edge) {
        return flags.get(edge);
    }

    /** Sets the signed grade along the edge, rise over run. */
    public void setGrade(int edge, float riseOverRun) {
        grade.set(edge, riseOverRun);
    }

    /** Sets the largest cross-slope along the edge, rise over run. */
    public void setCrossSlope(int edge, float riseOverRun) {
        crossSlope.set(edge, riseOverRun);
    }

    /** Adds flag bits to the edge. */
    public void addFlags(int edge, int bits) {
        flags.set(edge, flags.get(edge) | bits);
    }

    /** @return number of points of the edge's polyline, end nodes included */
    public int pointCount(int edge) {
        return geomCount(edge) + 2;
    }

    /** @return latitude of point {@code i} of the edge's polyline, degrees */
    public double pointLat(int edge, int i) {
        int inner = geomCount(edge);
        if (i == 0) {
            return lat(source.get(edge));
        }
        return i > inner ? lat(target.get(edge)) : geomLat.get(geomStart.get(edge) + i - 1);
    }

    /** @return longitude of point {@code i} of the edge's polyline, degrees */
    public double pointLon(int edge, int i) {
        int inner = geomCount(edge);
        if (i == 0) {
            return lon(source.get(edge));
        }
        return i > inner ? lon(target.get(edge)) : geomLon.get(geomStart.get(edge) + i - 1);
    }

    private int geomCount(int edge) {
        int end = edge + 1 < geomStart.size() ? geomStart.get(edge + 1) : geomLat.size();
        return end - geomStart.get(edge);
    }

    /** Sets the rule table the edges' {@link EdgeAttributes#ruleId} index. */
    public void setRules(RoadRules table) {
        this.rules = table;
    }

    /** @return the rule table the edges' rule ids index */
    public RoadRules rules() {
        return rules;
    }

    /** @return the rule id of the edge */
    public int edgeRule(int edge) {
        return ruleId.get(edge);
    }

    /** Sets the rule id of the edge. */
    public void setEdgeRule(int edge, int rule) {
        ruleId.set(edge, rule);
    }

    /** @return the OSM way id of the edge */
    public long edgeWayId(int edge) {
        return wayId.get(edge);
    }

    /** Records that node {@code copy} (of kind {@link NodeKind#TURN}) is a turn-state copy of {@code base}. */
    public void markTurnCopy(int copy, int base) {
        turnNodes.add(copy);
        turnBase.add(base);
    }

    /** Records a build parameter or source checksum, kept in the graph and its file. */
    public GraphBuilder putMetadata(String key, String value) {
        metadata.put(key, value);
        return this;
    }

    /** @return the metadata recorded so far (live view) */
    public Map<String, String> metadata() {
        return metadata;
    }

    /** @return the immutable graph with edges sorted by source node; the builder keeps its contents */
    public Graph build() {
        return build(false);
    }

    /**
     * As {@link #build()}, but hands each array over as soon as it is made and drops the builder's copy of it, so
     * that the largest graphs need their size once plus one array rather than twice. The builder is empty
     * afterwards (no nodes, edges or metadata) and may be filled anew.
     *
     * @return the immutable graph with edges sorted by source node
     */
    public Graph buildOnce() {
        return build(true);
    }

    private Graph build(boolean release) {
        // with a grid, the cells take part in the sort (edges from and to them sort last) but keep no row
        int n = nodeCount();
        int m = source.size();
        int[] firstEdge = new int[n + 1];
        for (int e = 0; e < m; e++) {
            firstEdge[source.get(e) + 1]++;
        }
        for (int i = 0; i < n; i++) {
            firstEdge[i + 1] += firstEdge[i];
        }
        // counting sort by source, stable: new id -> builder id
        int[] order = new int[m];
        int[] fill = java.util.Arrays.copyOf(firstEdge, n);
        for (int e = 0; e < m; e++) {
            order[fill[source.get(e)]++] = e;
        }
        fill = null;
        // the smallest arrays first: each list dropped frees at least what its array took, so the peak is the
        // builder's lists plus one byte per edge
        byte[] kind = gather(edgeKind, order);
        byte[] rc = gather(roadClass, order);
        byte[] surf = gather(surface, order);
        byte[] land = gather(landClass, order);
        if (release) {
            edgeKind = roadClass = surface = landClass = null;
        }
        int[] src = gather(source, order);
        int[] tgt = gather(target, order);
        if (release) {
            source = target = null;
        }
        float[] spd = gather(speed, order);
        float[] grd = gather(grade, order);
        float[] cross = gather(crossSlope, order);
        if (release) {
            speed = grade = crossSlope = null;
        }
        int[] flg = gather(flags, order);
        int[] nid = gather(nameId, order);
        int[] rid = gather(ruleId, order);
        if (release) {
            flags = nameId = ruleId = null;
        }
        double[] len = gather(length, order);
        if (release) {
            length = null;
        }
        long[] way = gather(wayId, order);
        if (release) {
            wayId = null;
        }
        int[] gStart = new int[m + 1];
        int totalGeom = geomLat.size();
        for (int ne = 0; ne < m; ne++) {
            gStart[ne + 1] = gStart[ne] + geomCount(order[ne]);
        }
        double[] gLat = gatherGeometry(geomLat, order, gStart);
        if (release) {
            geomLat = null;
        }
        double[] gLon = gatherGeometry(geomLon, order, gStart);
        if (release) {
            geomLon = null;
            geomStart = null;
        }
        order = null;
        int[] firstIn = new int[n + 1];
        for (int e = 0; e < m; e++) {
            firstIn[tgt[e] + 1]++;
        }
        for (int i = 0; i < n; i++) {
            firstIn[i + 1] += firstIn[i];
        }
        int[] inFill = java.util.Arrays.copyOf(firstIn, n);
        int[] in = new int[m];
        for (int e = 0; e < m; e++) {
            in[inFill[tgt[e]]++] = e;
        }
        inFill = null;
        if (cells != null) {
            firstEdge = java.util.Arrays.copyOf(firstEdge, cellBase + 1);
            firstIn = java.util.Arrays.copyOf(firstIn, cellBase + 1);
        }
        TerrainCells grid = cells;
        double[] nodeLat = lat.toArray();
        double[] nodeLon = lon.toArray();
        float[] nodeElevation = elevation.toArray();
        byte[] kinds = nodeKind.toArray();
        int[] turnCopies = sortedTurnNodes();
        int[] turnBases = sortedTurnBase();
        String[] nameArray = names.toArray(new String[0]);
        Map<String, String> meta = new LinkedHashMap<>(metadata);
        RoadRules table = rules;
        if (release) {
            clear();
        }
        assert totalGeom == gLat.length;
        return new Graph(nodeLat, nodeLon, nodeElevation, kinds, firstEdge, src, tgt, len, kind, rc, surf, spd, grd,
                cross, land, flg, way, nid, nameArray, gStart, gLat, gLon, firstIn, in, meta, rid, table, turnCopies,
                turnBases, grid);
    }

    /** Empties the builder after {@link #buildOnce()}: new lists, no names, metadata, rules or turn copies. */
    private void clear() {
        lat = new DoubleList();
        lon = new DoubleList();
        elevation = new FloatList();
        nodeKind = new ByteList();
        source = new IntList();
        target = new IntList();
        length = new DoubleList();
        edgeKind = new ByteList();
        roadClass = new ByteList();
        surface = new ByteList();
        speed = new FloatList();
        grade = new FloatList();
        crossSlope = new FloatList();
        landClass = new ByteList();
        flags = new IntList();
        wayId = new LongList();
        nameId = new IntList();
        geomStart = new IntList();
        geomLat = new DoubleList();
        geomLon = new DoubleList();
        ruleId = new IntList();
        rules = RoadRules.EMPTY;
        turnNodes.clear();
        turnBase.clear();
        nameIndex.clear();
        names.clear();
        metadata.clear();
        cells = null;
        cellBase = 0;
    }

    private static byte[] gather(ByteList l, int[] order) {
        byte[] out = new byte[order.length];
        for (int i = 0; i < out.length; i++) {
            out[i] = l.get(order[i]);
        }
        return out;
    }

    private static int[] gather(IntList l, int[] order) {
        int[] out = new int[order.length];
        for (int i = 0; i < out.length; i++) {
            out[i] = l.get(order[i]);
        }
        return out;
    }

    private static float[] gather(FloatList l, int[] order) {
        float[] out = new float[order.length];
        for (int i = 0; i < out.length; i++) {
            out[i] = l.get(order[i]);
        }
        return out;
    }

    private static double[] gather(DoubleList l, int[] order) {
        double[] out = new double[order.length];
        for (int i = 0; i < out.length; i++) {
            out[i] = l.get(order[i]);
        }
        return out;
    }

    private static long[] gather(LongList l, int[] order) {
        long[] out = new long[order.length];
        for (int i = 0; i < out.length; i++) {
            out[i] = l.get(order[i]);
        }
        return out;
    }

    /** @return the inner points of every edge in the new order, {@code gStart} giving where each edge's start */
    private double[] gatherGeometry(DoubleList points, int[] order, int[] gStart) {
        double[] out = new double[gStart[order.length]];
        for (int ne = 0; ne < order.length; ne++) {
            int s = geomStart.get(order[ne]);
            for (int i = gStart[ne]; i < gStart[ne + 1]; i++) {
                out[i] = points.get(s + i - gStart[ne]);
            }
        }
        return out;
    }

    private int[] turnOrder() {
        Integer[] idx = new Integer[turnNodes.size()];
        for (int i = 0; i < idx.length; i++) {
            idx[i] = i;
        }
        java.util.Arrays.sort(idx, (x, y) -> Integer.compare(turnNodes.get(x), turnNodes.get(y)));
        int[] out = new int[idx.length];
        for (int i = 0; i < idx.length; i++) {
            out[i] = idx[i];
        }
        return out;
    }

    private int[] sortedTurnNodes() {
        int[] o = turnOrder();
        int[] out = new int[o.length];
        for (int i = 0; i < o.length; i++) {
            out[i] = turnNodes.get(o[i]);
        }
        return out;
    }

    private int[] sortedTurnBase() {
        int[] o = turnOrder();
        int[] out = new int[o.length];
        for (int i = 0; i < o.length; i++) {
            out[i] = turnBase.get(o[i]);
        }
        return out;
    }
}
