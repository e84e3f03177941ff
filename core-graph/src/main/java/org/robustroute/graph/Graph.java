package org.robustroute.graph;

import java.util.Arrays;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;
import org.robustroute.graph.rules.RoadRules;

/**
 * The immutable road + off-road graph. Nodes and directed edges are ids; {@link #outEdges} and {@link #inEdges}
 * list a node's outgoing and incoming edges. Road nodes and edges (and terrain ones, in a graph merged into edge
 * records) are parallel primitive arrays: compressed sparse rows with edges sorted by source and a reverse index.
 * An implicit terrain grid ({@link TerrainCells}) adds its cells as nodes and their neighbour directions as
 * edges, generated on the fly; ids of empty cells and of directions without an edge are not nodes or edges
 * ({@link #isNode}, {@link #isEdge}).
 * <p>
 * Only static attributes live here; anything that depends on the vehicle or the weather is computed by a
 * {@link Weighting} at query time. Instances are safe to share between threads.
 */
public final class Graph {
    // nodes
    final double[] lat;
    final double[] lon;
    final float[] elevation;
    final byte[] nodeKind;
    // edges, sorted by source
    final int[] firstEdge;        // nodeCount + 1
    final int[] edgeSource;
    final int[] edgeTarget;
    final double[] edgeLength;
    final byte[] edgeKind;
    final byte[] roadClass;
    final byte[] surface;
    final float[] speed;
    final float[] grade;
    final float[] crossSlope;
    final byte[] landClass;
    final int[] flags;
    final long[] wayId;
    final int[] nameId;
    final String[] names;
    // inner geometry points of each edge, in edge direction, endpoints excluded
    final int[] geomStart;        // edgeCount + 1
    final double[] geomLat;
    final double[] geomLon;
    // reverse index
    final int[] firstInEdge;      // nodeCount + 1
    final int[] inEdges;
    final Map<String, String> metadata;
    // road rules: a rule id per edge into the rule table (0 = none)
    final int[] ruleId;
    final RoadRules rules;
    // turn-state copies of junctions (see TurnExpansion): sorted copy ids and the junction each copies
    final int[] turnNodes;
    final int[] turnBase;
    private final BBox bounds;
    /** Most edges leaving or entering one node. */
    private final int maxDegree;
    // the implicit terrain grid (null: none). Its cells are nodes R.. and its edge slots edges E.., R and E being
    // the explicit nodes and edges; explicit edges from cells (links) sort last, from cellEdges on
    final TerrainCells cells;
    private final int explicitNodes;
    private final int explicitEdges;
    private final int cellEdges;
    private final int cellInEdges;
    /** One bit per cell: it has explicit edges (links) from or to it; the others need no binary search. */
    private final long[] linkedCells;
    /** Landmark distances for ALT, attached once after loading or building (before the graph is shared). */
    private volatile org.robustroute.graph.routing.Landmarks landmarks;

    Graph(double[] lat, double[] lon, float[] elevation, byte[] nodeKind, int[] firstEdge, int[] edgeSource,
          int[] edgeTarget, double[] edgeLength, byte[] edgeKind, byte[] roadClass, byte[] surface, float[] speed,
          float[] grade, float[] crossSlope, byte[] landClass, int[] flags, long[] wayId, int[] nameId,
          String[] names, int[] geomStart, double[] geomLat, double[] geomLon, int[] firstInEdge, int[] inEdges,
          Map<String, String> metadata) {
        this(lat, lon, elevation, nodeKind, firstEdge, edgeSource, edgeTarget, edgeLength, edgeKind, roadClass,
                surface, speed, grade, crossSlope, landClass, flags, wayId, nameId, names, geomStart, geomLat, geomLon,
                firstInEdge, inEdges, metadata, new int[edgeTarget.length], RoadRules.EMPTY, new int[0], new int[0]);
    }

    Graph(double[] lat, double[] lon, float[] elevation, byte[] nodeKind, int[] firstEdge, int[] edgeSource,
          int[] edgeTarget, double[] edgeLength, byte[] edgeKind, byte[] roadClass, byte[] surface, float[] speed,
          float[] grade, float[] crossSlope, byte[] landClass, int[] flags, long[] wayId, int[] nameId,
          String[] names, int[] geomStart, double[] geomLat, double[] geomLon, int[] firstInEdge, int[] inEdges,
          Map<String, String> metadata, int[] ruleId, RoadRules rules, int[] turnNodes, int[] turnBase) {
        this(lat, lon, elevation, nodeKind, firstEdge, edgeSource, edgeTarget, edgeLength, edgeKind, roadClass,
                surface, speed, grade, crossSlope, landClass, flags, wayId, nameId, names, geomStart, geomLat, geomLon,
                firstInEdge, inEdges, metadata, ruleId, rules, turnNodes, turnBase, null);
    }

    /**
     * @param cells the implicit terrain grid, or null; node and edge arrays then hold the explicit nodes and
     *              edges only (firstEdge and firstInEdge one longer than the explicit nodes), the explicit edges
     *              from and to cells sorted last by cell
     */
    Graph(double[] lat, double[] lon, float[] elevation, byte[] nodeKind, int[] firstEdge, int[] edgeSource,
          int[] edgeTarget, double[] edgeLength, byte[] edgeKind, byte[] roadClass, byte[] surface, float[] speed,
          float[] grade, float[] crossSlope, byte[] landClass, int[] flags, long[] wayId, int[] nameId,
          String[] names, int[] geomStart, double[] geomLat, double[] geomLon, int[] firstInEdge, int[] inEdges,
          Map<String, String> metadata, int[] ruleId, RoadRules rules, int[] turnNodes, int[] turnBase,
          TerrainCells cells) {
        if (ruleId.length != edgeTarget.length || turnNodes.length != turnBase.length) {
            throw new IllegalArgumentException("rule ids or turn copies disagree with the graph in length");
        }
        this.ruleId = ruleId;
        this.rules = rules;
        this.turnNodes = turnNodes;
        this.turnBase = turnBase;
        this.lat = lat;
        this.lon = lon;
        this.elevation = elevation;
        this.nodeKind = nodeKind;
        this.firstEdge = firstEdge;
        this.edgeSource = edgeSource;
        this.edgeTarget = edgeTarget;
        this.edgeLength = edgeLength;
        this.edgeKind = edgeKind;
        this.roadClass = roadClass;
        this.surface = surface;
        this.speed = speed;
        this.grade = grade;
        this.crossSlope = crossSlope;
        this.landClass = landClass;
        this.flags = flags;
        this.wayId = wayId;
        this.nameId = nameId;
        this.names = names;
        this.geomStart = geomStart;
        this.geomLat = geomLat;
        this.geomLon = geomLon;
        this.firstInEdge = firstInEdge;
        this.inEdges = inEdges;
        this.metadata = Collections.unmodifiableMap(new LinkedHashMap<>(metadata));
        this.cells = cells;
        this.explicitNodes = lat.length;
        this.explicitEdges = edgeTarget.length;
        this.cellEdges = firstEdge[lat.length];
        this.cellInEdges = firstInEdge[lat.length];
        this.linkedCells = cells == null ? null : new long[(cells.cellCount() + 63) >>> 6];
        for (int e = cellEdges; cells != null && e < edgeTarget.length; e++) {
            int c = edgeSource[e] - lat.length;
            linkedCells[c >>> 6] |= 1L << c;
        }
        for (int i = cellInEdges; cells != null && i < inEdges.length; i++) {
            int c = edgeTarget[inEdges[i]] - lat.length;
            linkedCells[c >>> 6] |= 1L << c;
        }
        // plain minima and maxima: a BBox per node cost over a second of a large graph's load
        double minLat = Double.POSITIVE_INFINITY;
        double minLon = Double.POSITIVE_INFINITY;
        double maxLat = Double.NEGATIVE_INFINITY;
        double maxLon = Double.NEGATIVE_INFINITY;
        for (int i = 0; i < lat.length; i++) {
            minLat = Math.min(minLat, lat[i]);
            maxLat = Math.max(maxLat, lat[i]);
            minLon = Math.min(minLon, lon[i]);
            maxLon = Math.max(maxLon, lon[i]);
        }
        int most = 0;
        for (int n = 0; n < lat.length; n++) {
            most = Math.max(most, Math.max(firstEdge[n + 1] - firstEdge[n], firstInEdge[n + 1] - firstInEdge[n]));
        }
        if (cells != null) {
            double[] box = cells.presentBox();
            if (box != null) {
                minLon = Math.min(minLon, box[0]);
                minLat = Math.min(minLat, box[1]);
                maxLon = Math.max(maxLon, box[2]);
                maxLat = Math.max(maxLat, box[3]);
            }
            int links = Math.max(CellLinks.longestRun(edgeSource, cellEdges, edgeTarget.length, null),
                    CellLinks.longestRun(inEdges, cellInEdges, inEdges.length, edgeTarget));
            most = Math.max(most, cells.slots + links);
        }
        this.bounds = minLat > maxLat ? BBox.empty() : new BBox(minLon, minLat, maxLon, maxLat);
        this.maxDegree = most;
    }

    /**
     * @return number of node ids: arrays indexed by node are this long. Not every id need be a node
     * ({@link #isNode}); {@link #liveNodeCount()} counts those that are.
     */
    public int nodeCount() {
        return cells == null ? explicitNodes : explicitNodes + cells.cellCount();
    }

    /**
     * @return number of edge ids: arrays indexed by edge are this long. Not every id need be an edge
     * ({@link #isEdge}); {@link #liveEdgeCount()} counts those that are.
     */
    public int edgeCount() {
        return cells == null ? explicitEdges : explicitEdges + cells.cellCount() * cells.slots;
    }

    /** @return number of ids that are nodes */
    public int liveNodeCount() {
        return cells == null ? explicitNodes : explicitNodes + cells.presentCount();
    }

    /** @return number of ids that are directed edges */
    public int liveEdgeCount() {
        return cells == null ? explicitEdges : (int) (explicitEdges + 2 * cells.acceptedCount());
    }

    /** @return the implicit terrain grid, or null when the graph stores its terrain (if any) as edge records */
    public TerrainCells terrainCells() {
        return cells;
    }

    /** @return the number of nodes stored as records (road nodes and turn copies; terrain too without a grid) */
    public int explicitNodeCount() {
        return explicitNodes;
    }

    /** @return the number of edges stored as records; the implicit grid's edge ids follow them */
    public int explicitEdgeCount() {
        return explicitEdges;
    }

    /** @return latitude of the node, degrees WGS84 */
    public double lat(int node) {
        return node < explicitNodes ? lat[node] : cells.cellLat(node - explicitNodes);
    }

    /** @return longitude of the node, degrees WGS84 */
    public double lon(int node) {
        return node < explicitNodes ? lon[node] : cells.cellLon(node - explicitNodes);
    }

    /** @return elevation of the node, metres above the geoid; NaN when no DEM was given */
    public float elevation(int node) {
        return node < explicitNodes ? elevation[node] : cells.height[node - explicitNodes];
    }

    /** @return what the node stands for */
    public NodeKind nodeKind(int node) {
        return node < explicitNodes ? NodeKind.of(nodeKind[node]) : NodeKind.TERRAIN;
    }

    /**
     * @return the most edges that leave or enter any one node: the length a buffer for {@link #outEdges} and
     * {@link #inEdges} needs
     */
    public int maxDegree() {
        return maxDegree;
    }

    /**
     * Lists the edges leaving a node, always in the same order.
     *
     * @param buf receives the edge ids; at least {@link #maxDegree()} long
     * @return how many were written
     */
    public int outEdges(int node, int[] buf) {
        if (node < explicitNodes) {
            int from = firstEdge[node];
            int n = firstEdge[node + 1] - from;
            for (int i = 0; i < n; i++) {
                buf[i] = from + i;
            }
            return n;
        }
        int c = node - explicitNodes;
        int k = cells.outSlots(c, explicitEdges + c * cells.slots, buf);
        if ((linkedCells[c >>> 6] & 1L << c) == 0) {
            return k;
        }
        // links leaving the cell, sorted last by cell
        for (int e = CellLinks.firstFrom(edgeSource, cellEdges, explicitEdges, node); e < explicitEdges
                && edgeSource[e] == node; e++) {
            buf[k++] = e;
        }
        return k;
    }

    /**
     * Lists the edges entering a node, always in the same order.
     *
     * @param buf receives the edge ids; at least {@link #maxDegree()} long
     * @return how many were written
     */
    public int inEdges(int node, int[] buf) {
        if (node < explicitNodes) {
            int from = firstInEdge[node];
            int n = firstInEdge[node + 1] - from;
            System.arraycopy(inEdges, from, buf, 0, n);
            return n;
        }
        // links into the cell come from road nodes, whose ids are below every cell's: they are listed first
        int k = 0;
        int c = node - explicitNodes;
        if ((linkedCells[c >>> 6] & 1L << c) != 0) {
            for (int i = CellLinks.firstInto(inEdges, edgeTarget, cellInEdges, node); i < inEdges.length
                    && edgeTarget[inEdges[i]] == node; i++) {
                buf[k++] = inEdges[i];
            }
        }
        return cells.inSlots(c, explicitEdges, buf, k);
    }

    /**
     * @return true when the id is a node. Ids run from 0 to {@link #nodeCount()}; in a graph with an implicit
     * terrain grid the ids of grid positions that hold no node (impassable or outside the DEM) are not nodes.
     */
    public boolean isNode(int node) {
        if (node < explicitNodes) {
            return node >= 0;
        }
        return cells != null && node - explicitNodes < cells.cellCount() && cells.isPresent(node - explicitNodes);
    }

    /**
     * @return true when the id is an edge. Ids run from 0 to {@link #edgeCount()}; in a graph with an implicit
     * terrain grid the ids of neighbour directions that hold no edge are not edges.
     */
    public boolean isEdge(int edge) {
        if (edge < explicitEdges) {
            return edge >= 0;
        }
        if (cells == null || edge >= edgeCount()) {
            return false;
        }
        int x = edge - explicitEdges;
        return cells.hasSlot((x >>> cells.shift), (x & cells.mask));
    }

    /** @return the source node of the edge */
    public int source(int edge) {
        return edge < explicitEdges ? edgeSource[edge] : explicitNodes + ((edge - explicitEdges) >>> cells.shift);
    }

    /** @return the target node of the edge */
    public int target(int edge) {
        if (edge < explicitEdges) {
            return edgeTarget[edge];
        }
        int x = edge - explicitEdges;
        return explicitNodes + (x >>> cells.shift) + cells.delta[(x & cells.mask)];
    }

    /** @return the length of the edge along its geometry, metres (geodesic) */
    public double length(int edge) {
        return edge < explicitEdges ? edgeLength[edge] : cells.slotLength(edge - explicitEdges);
    }

    /** @return what the edge stands for */
    public EdgeKind edgeKind(int edge) {
        return edge < explicitEdges ? EdgeKind.of(edgeKind[edge]) : EdgeKind.TERRAIN;
    }

    /** @return the OSM highway class, {@link RoadClass#NONE} off-road */
    public RoadClass roadClass(int edge) {
        return edge < explicitEdges ? RoadClass.of(roadClass[edge]) : RoadClass.NONE;
    }

    /** @return the friction surface category */
    public Surface surface(int edge) {
        return edge < explicitEdges ? Surface.of(surface[edge]) : Surface.OFFROAD;
    }

    /** @return legal speed from OSM maxspeed, km/h; NaN when the way has none */
    public float speedKmh(int edge) {
        return edge < explicitEdges ? speed[edge] : Float.NaN;
    }

    /** @return signed grade along the edge, rise over run; NaN when no DEM was given */
    public float grade(int edge) {
        return edge < explicitEdges ? grade[edge] : cells.slotGrade(edge - explicitEdges);
    }

    /** @return largest cross-slope along the edge, rise over run; NaN when unknown */
    public float crossSlope(int edge) {
        return edge < explicitEdges ? crossSlope[edge] : cells.slotCrossSlope(edge - explicitEdges);
    }

    /** @return LAS class of the ground the edge crosses ({@link LasClass}); {@link LasClass#NONE} on roads */
    public int landClass(int edge) {
        return (edge < explicitEdges ? landClass[edge] : cells.slotClass(edge - explicitEdges)) & 0xFF;
    }

    /** @return {@link EdgeFlags} bits of the edge */
    public int flags(int edge) {
        return edge < explicitEdges ? flags[edge] : cells.slotWater(edge - explicitEdges) ? EdgeFlags.WATER : 0;
    }

    /** @return true when the edge has all bits of {@code flag} */
    public boolean hasFlag(int edge, int flag) {
        return (flags(edge) & flag) == flag;
    }

    /** @return the OSM way id, 0 off-road */
    public long osmWayId(int edge) {
        return edge < explicitEdges ? wayId[edge] : 0;
    }

    /** @return the road name and ref, or null */
    public String name(int edge) {
        if (edge >= explicitEdges) {
            return null;
        }
        int id = nameId[edge];
        return id < 0 ? null : names[id];
    }

    /** @return the number of points of the edge's polyline, its two end nodes included */
    public int pointCount(int edge) {
        return edge < explicitEdges ? geomStart[edge + 1] - geomStart[edge] + 2 : 2;
    }

    /** @return latitude of point {@code i} of the edge's polyline (0 = source node), degrees */
    public double pointLat(int edge, int i) {
        if (i == 0) {
            return lat(source(edge));
        }
        int inner = pointCount(edge) - 2;
        return i > inner ? lat(target(edge)) : geomLat[geomStart[edge] + i - 1];
    }

    /** @return longitude of point {@code i} of the edge's polyline (0 = source node), degrees */
    public double pointLon(int edge, int i) {
        if (i == 0) {
            return lon(source(edge));
        }
        int inner = pointCount(edge) - 2;
        return i > inner ? lon(target(edge)) : geomLon[geomStart[edge] + i - 1];
    }

    /**
     * @return the edge from {@code from} to {@code to} with the smallest length, or -1 when there is none
     */
    public int findEdge(int from, int to) {
        int[] buf = new int[maxDegree];
        int best = -1;
        for (int i = 0, k = outEdges(from, buf); i < k; i++) {
            int e = buf[i];
            if (target(e) == to && (best < 0 || length(e) < length(best))) {
                best = e;
            }
        }
        return best;
    }

    /**
     * @return the edge running the opposite way over the same geometry (same way, same length), or -1
     */
    public int reverseEdge(int edge) {
        if (edge >= explicitEdges) {
            int x = edge - explicitEdges;
            int s = (x & cells.mask);
            int t = (x >>> cells.shift) + cells.delta[s];
            return explicitEdges + t * cells.slots + (s < cells.forward ? s + cells.forward : s - cells.forward);
        }
        // at turn-state copies the reverse starts at the junction itself and may end at a copy of the source
        int s = baseNode(edgeSource[edge]);
        int t = baseNode(edgeTarget[edge]);
        // the reverse of an explicit edge is explicit: a road node's row, or a cell's links (sorted last by cell)
        int from = t < explicitNodes ? firstEdge[t] : CellLinks.firstFrom(edgeSource, cellEdges, explicitEdges, t);
        int to = t < explicitNodes ? firstEdge[t + 1] : explicitEdges;
        for (int e = from; e < to && edgeSource[e] == t; e++) {
            if (baseNode(edgeTarget[e]) == s && wayId[e] == wayId[edge]
                    && Math.abs(edgeLength[e] - edgeLength[edge]) < 1e-6 && pointCount(e) == pointCount(edge)) {
                return e;
            }
        }
        return -1;
    }

    /** @return the id of the edge's road rules in {@link #rules()}; 0 when it has none */
    public int ruleId(int edge) {
        return edge < explicitEdges ? ruleId[edge] : 0;
    }

    /** @return the table of road rules (limits, access, barriers, turn bans) the edges' rule ids index */
    public RoadRules rules() {
        return rules;
    }

    /** @return number of turn-state copies of junctions (0 in a graph without turn restrictions) */
    public int turnCopyCount() {
        return turnNodes.length;
    }

    /**
     * @return the junction a turn-state copy stands for, or the node itself when it is none. A copy is the same
     * place as its junction, reached over an edge after which some turns are banned; its outgoing edges are
     * copies of the junction's.
     */
    public int baseNode(int node) {
        if (turnNodes.length == 0 || node >= explicitNodes || nodeKind[node] != NodeKind.TURN.ordinal()) {
            return node;
        }
        return turnBase[Arrays.binarySearch(turnNodes, node)];
    }

    /** @return the turn-state copies of a junction, empty for most nodes (a linear scan: few copies exist) */
    public int[] turnCopies(int node) {
        return TurnCopies.copiesOf(this, node);
    }

    /**
     * @return the node's junction and every turn-state copy of it: where a search must be allowed to end to reach
     * the place in whatever turn state it arrives
     */
    public int[] arrivals(int node) {
        int base = baseNode(node);
        int[] copies = turnCopies(base);
        int[] out = Arrays.copyOf(copies, copies.length + 1);
        System.arraycopy(copies, 0, out, 1, copies.length);
        out[0] = base;
        return out;
    }

    /** @return the sorted ids of the turn-state copies, for the graph file (do not modify) */
    public int[] turnNodeArray() {
        return turnNodes;
    }

    /** @return the junction of each turn-state copy, parallel to {@link #turnNodeArray()} (do not modify) */
    public int[] turnBaseArray() {
        return turnBase;
    }

    /** @return the per-edge rule ids, for the graph file (do not modify) */
    public int[] ruleIdArray() {
        return ruleId;
    }

    /**
     * @return the edge of the junction's own adjacency this edge copies (same way, same length, leaving the base
     * junction), or the edge itself when it leaves a node that is no copy
     */
    public int baseEdge(int edge) {
        return edge >= explicitEdges ? edge : TurnCopies.baseEdge(this, edge);
    }

    /**
     * @return the edge and every copy of it leaving a turn-state copy of its source (the same road stretch entered
     * in another turn state); just the edge where its source has no copies
     */
    public int[] edgeTwins(int edge) {
        return edge >= explicitEdges ? new int[]{edge} : TurnCopies.twins(this, edge);
    }

    /** @return the landmark distances for goal-directed search, or null when the graph has none */
    public org.robustroute.graph.routing.Landmarks landmarks() {
        return landmarks;
    }

    /**
     * Attaches landmark distances computed for this graph (at preprocessing or when loading its file); call it
     * before the graph is shared between threads.
     *
     * @throws IllegalArgumentException when they cover another number of nodes
     */
    public void attachLandmarks(org.robustroute.graph.routing.Landmarks l) {
        if (l != null && l.nodeCount() != nodeCount()) {
            throw new IllegalArgumentException("landmarks cover " + l.nodeCount() + " nodes, the graph has "
                    + nodeCount());
        }
        this.landmarks = l;
    }

    /** @return the box holding every node, degrees */
    public BBox bounds() {
        return bounds;
    }

    /** @return build parameters and source checksums, in insertion order, unmodifiable */
    public Map<String, String> metadata() {
        return metadata;
    }

    /** @return number of nodes of the kind */
    public int countNodes(NodeKind kind) {
        int c = kind == NodeKind.TERRAIN && cells != null ? cells.presentCount() : 0;
        for (byte k : nodeKind) {
            if (k == kind.ordinal()) {
                c++;
            }
        }
        return c;
    }

    /** @return number of edges of the kind */
    public int countEdges(EdgeKind kind) {
        int c = kind == EdgeKind.TERRAIN && cells != null ? (int) (2 * cells.acceptedCount()) : 0;
        for (byte k : edgeKind) {
            if (k == kind.ordinal()) {
                c++;
            }
        }
        return c;
    }
}
