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
    private final DoubleList lat = new DoubleList();
    private final DoubleList lon = new DoubleList();
    private final FloatList elevation = new FloatList();
    private final ByteList nodeKind = new ByteList();

    private final IntList source = new IntList();
    private final IntList target = new IntList();
    private final DoubleList length = new DoubleList();
    private final ByteList edgeKind = new ByteList();
    private final ByteList roadClass = new ByteList();
    private final ByteList surface = new ByteList();
    private final FloatList speed = new FloatList();
    private final FloatList grade = new FloatList();
    private final FloatList crossSlope = new FloatList();
    private final ByteList landClass = new ByteList();
    private final IntList flags = new IntList();
    private final LongList wayId = new LongList();
    private final IntList nameId = new IntList();
    private final IntList geomStart = new IntList();
    private final IntList geomCount = new IntList();
    private final DoubleList geomLat = new DoubleList();
    private final DoubleList geomLon = new DoubleList();
    private final IntList ruleId = new IntList();
    private RoadRules rules = RoadRules.EMPTY;
    private final IntList turnNodes = new IntList();
    private final IntList turnBase = new IntList();

    private final Map<String, Integer> nameIndex = new HashMap<>();
    private final java.util.List<String> names = new java.util.ArrayList<>();
    private final Map<String, String> metadata = new LinkedHashMap<>();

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
            newId[n] = keep[n] ? b.addNode(g.lat(n), g.lon(n), g.elevation(n), g.nodeKind(n)) : -1;
        }
        EdgeAttributes a = new EdgeAttributes();
        for (int e = 0; e < g.edgeCount(); e++) {
            int s = newId[g.source(e)];
            int t = newId[g.target(e)];
            if (s < 0 || t < 0) {
                continue;
            }
            a.copyOf(g, e);
            int inner = g.pointCount(e) - 2;
            double[] geom = new double[2 * inner];
            for (int i = 0; i < inner; i++) {
                geom[2 * i] = g.pointLat(e, i + 1);
                geom[2 * i + 1] = g.pointLon(e, i + 1);
            }
            b.addEdge(s, t, a, geom);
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

    /**
     * Adds a node.
     *
     * @param latDeg    latitude, degrees WGS84
     * @param lonDeg    longitude, degrees WGS84
     * @param elevation metres above the geoid, NaN when unknown
     * @return the new node's id
     */
    public int addNode(double latDeg, double lonDeg, float elevation, NodeKind kind) {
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
        if (from < 0 || from >= lat.size() || to < 0 || to >= lat.size()) {
            throw new IllegalArgumentException("edge " + from + "->" + to + " refers to a node that does not exist");
        }
        int inner = innerLatLon == null ? 0 : innerLatLon.length / 2;
        geomStart.add(geomLat.size());
        geomCount.add(inner);
        double len = 0;
        double pLat = lat.get(from);
        double pLon = lon.get(from);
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
            len += GeoMath.distance(pLat, pLon, lat.get(to), lon.get(to));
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

    /** @return number of nodes so far */
    public int nodeCount() {
        return lat.size();
    }

    /** @return number of edges so far */
    public int edgeCount() {
        return source.size();
    }

    public double lat(int node) {
        return lat.get(node);
    }

    public double lon(int node) {
        return lon.get(node);
    }

    public float elevation(int node) {
        return elevation.get(node);
    }

    public NodeKind nodeKind(int node) {
        return NodeKind.of(nodeKind.get(node));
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
        return geomCount.get(edge) + 2;
    }

    /** @return latitude of point {@code i} of the edge's polyline, degrees */
    public double pointLat(int edge, int i) {
        int inner = geomCount.get(edge);
        if (i == 0) {
            return lat.get(source.get(edge));
        }
        return i > inner ? lat.get(target.get(edge)) : geomLat.get(geomStart.get(edge) + i - 1);
    }

    /** @return longitude of point {@code i} of the edge's polyline, degrees */
    public double pointLon(int edge, int i) {
        int inner = geomCount.get(edge);
        if (i == 0) {
            return lon.get(source.get(edge));
        }
        return i > inner ? lon.get(target.get(edge)) : geomLon.get(geomStart.get(edge) + i - 1);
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

    /** @return the immutable graph with edges sorted by source node */
    public Graph build() {
        int n = lat.size();
        int m = source.size();
        int[] firstEdge = new int[n + 1];
        for (int e = 0; e < m; e++) {
            firstEdge[source.get(e) + 1]++;
        }
        for (int i = 0; i < n; i++) {
            firstEdge[i + 1] += firstEdge[i];
        }
        int[] fill = java.util.Arrays.copyOf(firstEdge, n);
        int[] order = new int[m];           // new id -> builder id
        for (int e = 0; e < m; e++) {
            order[fill[source.get(e)]++] = e;
        }
        int[] src = new int[m];
        int[] tgt = new int[m];
        double[] len = new double[m];
        byte[] kind = new byte[m];
        byte[] rc = new byte[m];
        byte[] surf = new byte[m];
        float[] spd = new float[m];
        float[] grd = new float[m];
        float[] cross = new float[m];
        byte[] land = new byte[m];
        int[] flg = new int[m];
        long[] way = new long[m];
        int[] nid = new int[m];
        int[] rid = new int[m];
        int[] gStart = new int[m + 1];
        int totalGeom = geomLat.size();
        double[] gLat = new double[totalGeom];
        double[] gLon = new double[totalGeom];
        int gPos = 0;
        for (int ne = 0; ne < m; ne++) {
            int e = order[ne];
            src[ne] = source.get(e);
            tgt[ne] = target.get(e);
            len[ne] = length.get(e);
            kind[ne] = edgeKind.get(e);
            rc[ne] = roadClass.get(e);
            surf[ne] = surface.get(e);
            spd[ne] = speed.get(e);
            grd[ne] = grade.get(e);
            cross[ne] = crossSlope.get(e);
            land[ne] = landClass.get(e);
            flg[ne] = flags.get(e);
            way[ne] = wayId.get(e);
            nid[ne] = nameId.get(e);
            rid[ne] = ruleId.get(e);
            gStart[ne] = gPos;
            int s = geomStart.get(e);
            int c = geomCount.get(e);
            for (int i = 0; i < c; i++) {
                gLat[gPos] = geomLat.get(s + i);
                gLon[gPos] = geomLon.get(s + i);
                gPos++;
            }
        }
        gStart[m] = gPos;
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
        return new Graph(lat.toArray(), lon.toArray(), elevation.toArray(), nodeKind.toArray(), firstEdge, src, tgt,
                len, kind, rc, surf, spd, grd, cross, land, flg, way, nid, names.toArray(new String[0]), gStart, gLat,
                gLon, firstIn, in, metadata, rid, rules, sortedTurnNodes(), sortedTurnBase());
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
