package org.robustroute.graph.osm;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.BitSet;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.stream.IntStream;
import org.openstreetmap.osmosis.core.domain.v0_6.Entity;
import org.openstreetmap.osmosis.core.domain.v0_6.Node;
import org.openstreetmap.osmosis.core.domain.v0_6.Relation;
import org.openstreetmap.osmosis.core.domain.v0_6.Tag;
import org.openstreetmap.osmosis.core.domain.v0_6.Way;
import org.openstreetmap.osmosis.core.domain.v0_6.WayNode;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.graph.EdgeAttributes;
import org.robustroute.graph.EdgeFlags;
import org.robustroute.graph.EdgeKind;
import org.robustroute.graph.GeoMath;
import org.robustroute.graph.GraphBuilder;
import org.robustroute.graph.NodeKind;
import org.robustroute.graph.Progress;
import org.robustroute.graph.RoadClass;
import org.robustroute.graph.RoadSpeeds;
import org.robustroute.graph.Surface;
import org.robustroute.graph.rules.AccessConfig;
import org.robustroute.graph.rules.RoadRules;
import org.robustroute.graph.util.IntList;

/**
 * Reads the drivable road network of an OSM file ({@code .osm}, {@code .osm.gz}, {@code .osm.bz2}, {@code .pbf})
 * with osmosis (its PBF reader and its XML handler) into a {@link GraphBuilder}.
 * <p>
 * Two passes over the file keep memory proportional to the roads, not to the whole file: the first keeps the
 * ways whose {@code highway} class is listed in {@code config/roads.yaml} and that motor vehicles may use, and
 * notes the nodes they use; the second reads the coordinates of just those nodes.
 * <p>
 * Nodes used by more than one kept way (or twice by one way) and way ends become graph nodes; the points between
 * them become edge geometry. A two-way stretch gives two directed edges (same geometry, reversed), a one-way
 * stretch one edge with {@link EdgeFlags#ONEWAY}. Lengths are geodesic.
 * <p>
 * Road rules ({@link RuleTags}, {@code config/access.yaml}): limits and access tags become the edge's rule id;
 * a way is left out only when every access tag says {@code no} (a private or forestry-only way stays, for the
 * weighting to close for vehicles without the permit). Barrier nodes and the via nodes of turn restrictions become
 * graph nodes, so that {@link OsmImporter} can ban passing them. {@code area=yes}
 * ways are left out. Without {@code maxspeed}, an implicit code in {@code maxspeed:type}, {@code source:maxspeed}
 * or {@code zone:maxspeed} gives the speed; {@code maxspeed:forward/backward} override it per direction.
 * {@code incline} ({@link InclineParser}) becomes the edges' grade, negated on the reverse edge; the terrain merge
 * keeps a tagged grade instead of the DEM's (MODELS.md section 3).
 * <p>
 * Repairs, each a counted warning: a way that refers to a node missing from the file is split there and kept
 * where its nodes are known (the known node next to the gap becomes a graph node; a way with fewer than two
 * known nodes is dropped); an unreadable {@code maxspeed} leaves the speed unknown (NaN); an unknown
 * {@code oneway} value counts as two-way.
 * <p>
 * Not warnings: {@code oneway=reversible} ways are left out (their direction changes by time of day, so a plan
 * can rely on neither); a closed way whose only graph node is its start is split at its middle point so that it
 * is no self-loop; edges of zero length (two nodes at one place) are dropped.
 */
public final class OsmRoadReader {
    /** OSM coordinates are integers of 1e-7 degrees. */
    private static final double OSM_UNITS_PER_DEGREE = 1e7;

    private final RoadSpeeds speeds;
    private final SurfaceRules surfaces;
    private final ImportWarnings warnings;
    private final Progress progress;
    private final MaxSpeedParser maxSpeed;
    private final RoadRules.Builder rules = new RoadRules.Builder();
    private final RuleCounts ruleCounts = new RuleCounts();
    private final RuleTags ruleTags;
    private final List<RestrictionRelation> restrictions = new ArrayList<>();
    private final Map<Integer, List<RoadRules.Item>> barriers = new HashMap<>();
    private int[] graphNode;

    // pass 1: kept ways and the nodes they use
    private final List<KeptWay> ways = new ArrayList<>();
    private final LongIntMap nodeIndex = new LongIntMap(1 << 16);
    private final IntList nodeUse = new IntList();
    private final IntList osmNodeIdsLow = new IntList();
    private final IntList osmNodeIdsHigh = new IntList();
    // pass 2: coordinates of the used nodes, NaN while unknown
    private double[] nodeLat;
    private double[] nodeLon;
    private final BitSet fordNodes = new BitSet();
    /** Used nodes whose coordinates are not a position on earth (NaN, latitude 999, ...); treated as missing. */
    private final BitSet badCoordinates = new BitSet();

    private long waysRead;
    private long nodesRead;
    private long reversibleSkipped;
    private long degenerateDropped;
    private long missingNodeRefs;
    private long waysWithEdges;
    private OsmFormat format;
    private final InclineParser incline;

    /**
     * Uses the surface mapping of {@link ConfigSource#defaults()}.
     *
     * @param speeds   the drivable classes and implicit maxspeed codes
     * @param warnings receives the repairs made
     * @param progress receives the stages "reading OSM ways", "reading OSM nodes", "building edges"; cancels
     */
    public OsmRoadReader(RoadSpeeds speeds, ImportWarnings warnings, Progress progress) {
        this(speeds, RoadConfig.loadSurfaces(ConfigSource.defaults()), warnings, progress);
    }

    /**
     * @param speeds   the drivable classes and implicit maxspeed codes
     * @param surfaces the friction category of OSM surface values
     * @param warnings receives the repairs made
     * @param progress receives the stages "reading OSM ways", "reading OSM nodes", "building edges"; cancels
     */
    public OsmRoadReader(RoadSpeeds speeds, SurfaceRules surfaces, ImportWarnings warnings, Progress progress) {
        this(speeds, surfaces, AccessConfig.load(), warnings, progress);
    }

    /**
     * @param speeds   the drivable classes and implicit maxspeed codes
     * @param surfaces the friction category of OSM surface values
     * @param access   which access tags, limits and barriers are read ({@code config/access.yaml})
     * @param warnings receives the repairs made and the rules not understood
     * @param progress receives the stages "reading OSM ways", "reading OSM nodes", "building edges"; cancels
     */
    public OsmRoadReader(RoadSpeeds speeds, SurfaceRules surfaces, AccessConfig access, ImportWarnings warnings,
                         Progress progress) {
        this.ruleTags = new RuleTags(access, rules, ruleCounts, warnings);
        this.speeds = speeds;
        this.surfaces = surfaces;
        this.warnings = warnings;
        this.progress = progress;
        this.maxSpeed = new MaxSpeedParser(speeds, warnings);
        this.incline = new InclineParser(warnings);
    }

    /**
     * Reads the file. Call once per reader.
     *
     * @param file an OSM file
     * @return a builder with the road nodes and edges (not yet reduced to a connected component)
     * @throws DataException naming the file and the problem when it cannot be read
     * @throws Progress.CancelledException when the progress asked to stop
     */
    public GraphBuilder read(Path file) {
        format = OsmFormat.detect(file);
        long[] blockStarts = format == OsmFormat.PBF ? PbfStructure.check(file) : null;
        OsmEntityStream stream = new OsmEntityStream(file, format, blockStarts, progress);
        // of a PBF file only the ways of drivable classes are built (acceptWay leaves the others out first thing)
        long entities = stream.run("reading OSM ways", this::acceptWay, -1, PbfBlockStream.Part.WAYS_AND_RELATIONS,
                null, this::drivable);
        waysRead = stream.ways();
        nodeLat = new double[nodeUse.size()];
        nodeLon = new double[nodeUse.size()];
        Arrays.fill(nodeLat, Double.NaN);
        Arrays.fill(nodeLon, Double.NaN);
        // the first pass counted the entities, so the second can report how far it is
        // only the nodes of the kept ways are built (the node index is not written to in this pass, so the
        // decoding threads may read it)
        stream.run("reading OSM nodes", this::acceptNode, entities, PbfBlockStream.Part.NODES,
                id -> nodeIndex.get(id) >= 0, null);
        nodesRead = stream.nodes();
        if (nodesRead == 0 && waysRead == 0) {
            throw new DataException("OSM file " + file + " holds no OSM nodes or ways (is it"
                    + " an OSM extract at all?); give an OpenStreetMap extract of the area.");
        }
        GraphBuilder b = buildEdges();
        if (b.edgeCount() == 0 && !ways.isEmpty() && missingNodeRefs > 0) {
            throw new DataException("OSM file " + file + " holds " + ways.size() + " road ways, but "
                    + missingNodeRefs + " of their node references point to nodes that are missing from the file"
                    + " or have unusable coordinates, and no stretch of two usable nodes is left; the extract was"
                    + " probably cut without the nodes of its ways: export the area again with complete ways.");
        }
        b.setRules(rules.build());
        if (b.edgeCount() == 0) {
            throw new DataException("OSM file " + file + " holds " + waysRead + " ways but no"
                    + " road a vehicle may drive (highway classes of config/roads.yaml without access=no/private);"
                    + " check that the extract covers roads.");
        }
        return b;
    }

    /** @return the format the file was read as */
    public OsmFormat format() {
        return format;
    }

    /** @return number of OSM ways in the file */
    public long waysRead() {
        return waysRead;
    }

    /** @return number of OSM nodes in the file */
    public long nodesRead() {
        return nodesRead;
    }

    /** @return number of ways kept as roads: drivable, open to motor vehicles, and giving at least one edge */
    public long roadWaysKept() {
        return waysWithEdges;
    }

    /** @return number of {@code oneway=reversible} road ways left out */
    public long reversibleSkipped() {
        return reversibleSkipped;
    }

    /** @return number of edge candidates dropped for zero length */
    public long degenerateDropped() {
        return degenerateDropped;
    }

    /** @return the counts of limits, access tags, barriers and restrictions read so far */
    public RuleCounts ruleCounts() {
        return ruleCounts;
    }

    /** @return the turn restriction relations read */
    List<RestrictionRelation> restrictions() {
        return restrictions;
    }

    /** @return the barrier items per builder node id, for the barrier nodes on roads */
    Map<Integer, List<RoadRules.Item>> barrierNodes() {
        Map<Integer, List<RoadRules.Item>> out = new HashMap<>();
        barriers.forEach((idx, items) -> {
            if (graphNode[idx] >= 0) {
                out.put(graphNode[idx], items);
            }
        });
        return out;
    }

    /** @return the builder node id of an OSM node, or -1 when it is no graph node */
    int builderNode(long osmNodeId) {
        int idx = nodeIndex.get(osmNodeId);
        return idx < 0 || graphNode == null ? -1 : graphNode[idx];
    }

    /** @return number of way node references to nodes missing from the file */
    public long missingNodeRefs() {
        return missingNodeRefs;
    }

    private void acceptNode(Entity e) {
        if (!(e instanceof Node)) {
            return;
        }
        int i = nodeIndex.get(e.getId());
        if (i < 0) {
            return;
        }
        Node n = (Node) e;
        double lat = n.getLatitude();
        double lon = n.getLongitude();
        if (!(lat >= -90 && lat <= 90 && lon >= -180 && lon <= 180)) {
            // left NaN: the ways through it are split there like at a missing node, each with a warning
            badCoordinates.set(i);
            warnings.warn("node " + n.getId() + " has latitude " + lat + ", longitude " + lon + ", not a position"
                    + " on earth (latitude -90 .. 90, longitude -180 .. 180); it is left out");
            return;
        }
        nodeLat[i] = toOsmPrecision(lat);
        nodeLon[i] = toOsmPrecision(lon);
        Map<String, String> tags = null;
        for (Tag t : n.getTags()) {
            if ("ford".equals(t.getKey()) && t.getValue() != null && WayTags.isSet(t.getValue())) {
                fordNodes.set(i);
            }
            if (t.getKey().equals("barrier")) {
                tags = new HashMap<>();
            }
        }
        if (tags != null) {
            for (Tag t : n.getTags()) {
                tags.put(t.getKey(), t.getValue());
            }
            List<RoadRules.Item> items = ruleTags.barrierItems(tags, n.getId());
            if (!items.isEmpty()) {
                barriers.put(i, items);
                nodeUse.set(i, 2); // the barrier becomes a graph node so that passing it is a turn
            }
        }
    }

    /**
     * Rounds to 1e-7 degrees, the precision OSM stores. The PBF decoder multiplies integers by a granularity and
     * lands one unit in the last place away from the XML decimal; rounding makes both formats give the same graph.
     */
    static double toOsmPrecision(double deg) {
        return Math.round(deg * OSM_UNITS_PER_DEGREE) / OSM_UNITS_PER_DEGREE;
    }

    private void acceptWay(Entity e) {
        if (e instanceof Relation) {
            acceptRelation((Relation) e);
            return;
        }
        if (!(e instanceof Way)) {
            return;
        }
        Way w = (Way) e;
        String highway = null;
        for (Tag t : w.getTags()) {
            if ("highway".equals(t.getKey())) {
                highway = t.getValue();
                break;
            }
        }
        if (!drivable(highway)) {
            return;
        }
        RoadClass c = RoadClass.fromOsm(highway);
        Map<String, String> tags = new HashMap<>();
        for (Tag t : w.getTags()) {
            if (t.getKey() == null || t.getValue() == null) {
                // an XML <tag> without its k or v attribute: the rest of the way is still usable
                warnings.warn("way " + w.getId() + ": a tag without its k or v attribute is ignored");
                continue;
            }
            tags.put(t.getKey(), t.getValue());
        }
        if (ruleTags.closedToAll(tags) || WayTags.isArea(tags)) {
            return;
        }
        WayTags.Direction dir = WayTags.direction(tags, c);
        if (dir == null) {
            warnings.warn("way " + w.getId() + ": unknown oneway='" + tags.get("oneway")
                    + "'; the road is taken as two-way");
            dir = WayTags.Direction.BOTH;
        }
        if (dir == WayTags.Direction.NONE) {
            reversibleSkipped++;
            return;
        }
        List<WayNode> wn = w.getWayNodes();
        if (wn.size() < 2) {
            return;
        }
        KeptWay k = new KeptWay();
        k.id = w.getId();
        k.roadClass = c;
        k.direction = dir;
        k.flags = WayTags.flags(tags);
        k.surface = surfaces.surface(tags.get("surface"), tags.get("tracktype"), c);
        k.name = WayTags.name(tags);
        k.rule = rules.intern(ruleTags.wayItems(tags, k.id));
        k.incline = (float) incline.parse(tags.get("incline"), k.id);
        String ms = tags.get("maxspeed");
        String msKey = "maxspeed";
        if (ms == null) {
            // only the implicit code is tagged, e.g. source:maxspeed=DE:rural
            ms = MaxSpeedParser.implicitCode(tags);
            msKey = "implicit maxspeed";
        }
        double both = maxSpeed.parse(ms, k.id, msKey);
        double fwd = maxSpeed.parse(tags.get("maxspeed:forward"), k.id, "maxspeed:forward");
        double bwd = maxSpeed.parse(tags.get("maxspeed:backward"), k.id, "maxspeed:backward");
        k.speedForward = (float) (Double.isNaN(fwd) ? both : fwd);
        k.speedBackward = (float) (Double.isNaN(bwd) ? both : bwd);
        k.nodes = new int[wn.size()];
        for (int i = 0; i < wn.size(); i++) {
            long id = wn.get(i).getNodeId();
            int idx = nodeIndex.get(id);
            if (idx < 0) {
                idx = nodeUse.size();
                nodeIndex.put(id, idx);
                nodeUse.add(0);
                osmNodeIdsLow.add((int) id);
                osmNodeIdsHigh.add((int) (id >>> 32));
            }
            k.nodes[i] = idx;
            // way ends are graph nodes: count them twice
            int add = (i == 0 || i == wn.size() - 1) ? 2 : 1;
            nodeUse.set(idx, Math.min(2, nodeUse.get(idx) + add));
        }
        ways.add(k);
    }

    /** @return whether a way whose first {@code highway} tag has this value (null: none) may be a road */
    private boolean drivable(String highway) {
        RoadClass c = RoadClass.fromOsm(highway);
        return c != null && speeds.isDrivable(c);
    }

    /** Relations follow the ways in an OSM file, so the via node of a restriction on a kept road is known here. */
    private void acceptRelation(Relation r) {
        RestrictionRelation rr = RestrictionRelation.read(r, RestrictionRelation.tags(r), ruleCounts, warnings);
        if (rr == null) {
            return;
        }
        restrictions.add(rr);
        int idx = rr.viaNode() != 0 ? nodeIndex.get(rr.viaNode()) : -1;
        if (idx >= 0) {
            nodeUse.set(idx, 2); // the via node must be a junction of the graph even mid-way (no_u_turn)
        }
    }

    private long osmNodeId(int idx) {
        return ((long) osmNodeIdsHigh.get(idx) << 32) | (osmNodeIdsLow.get(idx) & 0xFFFFFFFFL);
    }

    private GraphBuilder buildEdges() {
        GraphBuilder b = new GraphBuilder();
        graphNode = new int[nodeUse.size()];
        Arrays.fill(graphNode, -1);
        EdgeAttributes a = new EdgeAttributes();
        double[][] steps = stepLengths();
        // way positions (not node indexes) of the stretch being collected, so that emit finds the step lengths
        IntList seg = new IntList();
        long done = 0;
        for (int wi = 0; wi < ways.size(); wi++) {
            KeptWay w = ways.get(wi);
            if (++done % 1024 == 0) {
                progress.checkCancelled();
                progress.update("building edges", done, ways.size());
            }
            seg.clear();
            int known = 0;
            int edgesBefore = b.edgeCount();
            for (int pos = 0; pos < w.nodes.length; pos++) {
                int idx = w.nodes[pos];
                if (Double.isNaN(nodeLat[idx])) {
                    missingNodeRefs++;
                    warnings.warn("way " + w.id + " refers to node " + osmNodeId(idx) + (badCoordinates.get(idx)
                            ? ", whose coordinates are unusable" : ", which is not in the file")
                            + "; the way is split there and kept where its nodes are known");
                    if (seg.size() >= 2) {
                        emit(b, graphNode, w, steps[wi], seg, a);
                    }
                    seg.clear();
                    continue;
                }
                known++;
                if (seg.size() > 0 && w.nodes[seg.get(seg.size() - 1)] == idx) {
                    continue; // the same node twice in a row
                }
                seg.add(pos);
                if (seg.size() >= 2 && nodeUse.get(idx) >= 2) {
                    emit(b, graphNode, w, steps[wi], seg, a);
                    seg.clear();
                    seg.add(pos);
                }
            }
            if (seg.size() >= 2) {
                emit(b, graphNode, w, steps[wi], seg, a);
            }
            if (b.edgeCount() > edgesBefore) {
                waysWithEdges++;
            }
            if (known < 2 && known < w.nodes.length) {
                warnings.warn("way " + w.id + " has fewer than two of its nodes in the file and is left out");
            }
        }
        progress.update("building edges", ways.size(), ways.size());
        return b;
    }

    /**
     * The geodesic lengths of the steps of every kept way, computed on all cores (they are most of the edge
     * building): {@code [w][i]} is the length from node {@code i - 1} to node {@code i} of way {@code w}, metres,
     * NaN when either is unknown. Within a stretch, consecutive points that are not the same node are consecutive
     * way nodes (a repeated node is passed over, and its step from itself has length 0), so a stretch's length
     * is the sum of the steps of its points but the first, in order, as when it was computed point by point.
     */
    private double[][] stepLengths() {
        double[][] steps = new double[ways.size()][];
        IntStream.range(0, ways.size()).parallel().forEach(w -> {
            int[] nodes = ways.get(w).nodes;
            double[] d = new double[nodes.length];
            d[0] = Double.NaN;
            for (int i = 1; i < nodes.length; i++) {
                int q = nodes[i - 1];
                int p = nodes[i];
                d[i] = Double.isNaN(nodeLat[q]) || Double.isNaN(nodeLat[p]) ? Double.NaN
                        : GeoMath.distance(nodeLat[q], nodeLon[q], nodeLat[p], nodeLon[p]);
            }
            steps[w] = d;
        });
        return steps;
    }

    private int graphNode(GraphBuilder b, int[] graphNode, int idx) {
        if (graphNode[idx] < 0) {
            graphNode[idx] = b.addNode(nodeLat[idx], nodeLon[idx], Float.NaN, NodeKind.ROAD);
        }
        return graphNode[idx];
    }

    /**
     * Adds the edge(s) of one stretch between graph nodes; {@code seg} holds the way positions of its points in way
     * order, {@code steps} the way's step lengths ({@link #stepLengths}).
     */
    private void emit(GraphBuilder b, int[] graphNode, KeptWay w, double[] steps, IntList seg, EdgeAttributes a) {
        int n = seg.size();
        int first = w.nodes[seg.get(0)];
        int last = w.nodes[seg.get(n - 1)];
        if (first == last) {
            if (n <= 2) {
                degenerateDropped++;
                return;
            }
            // a closed loop with no other junction: split it at its middle point so that it is no self-loop
            int mid = n / 2;
            IntList head = new IntList(mid + 1);
            IntList tail = new IntList(n - mid);
            for (int i = 0; i <= mid; i++) {
                head.add(seg.get(i));
            }
            for (int i = mid; i < n; i++) {
                tail.add(seg.get(i));
            }
            emit(b, graphNode, w, steps, head, a);
            emit(b, graphNode, w, steps, tail, a);
            return;
        }
        double length = 0;
        boolean ford = false;
        for (int i = 0; i < n; i++) {
            ford |= fordNodes.get(w.nodes[seg.get(i)]);
            if (i > 0) {
                length += steps[seg.get(i)];
            }
        }
        if (!(length > 0)) {
            degenerateDropped++;
            return;
        }
        int from = graphNode(b, graphNode, first);
        int to = graphNode(b, graphNode, last);
        int flags = w.flags | (ford ? EdgeFlags.FORD : 0);
        boolean oneway = w.direction != WayTags.Direction.BOTH;
        if (w.direction != WayTags.Direction.BACKWARD) {
            double[] geom = new double[2 * (n - 2)];
            for (int i = 1; i < n - 1; i++) {
                int p = w.nodes[seg.get(i)];
                geom[2 * (i - 1)] = nodeLat[p];
                geom[2 * (i - 1) + 1] = nodeLon[p];
            }
            fill(a, w, length, flags | (oneway ? EdgeFlags.ONEWAY : 0), w.speedForward, w.incline);
            b.addEdge(from, to, a, geom);
        }
        if (w.direction != WayTags.Direction.FORWARD) {
            double[] geom = new double[2 * (n - 2)];
            for (int i = 1; i < n - 1; i++) {
                int p = w.nodes[seg.get(n - 1 - i)];
                geom[2 * (i - 1)] = nodeLat[p];
                geom[2 * (i - 1) + 1] = nodeLon[p];
            }
            fill(a, w, length, flags | (oneway ? EdgeFlags.ONEWAY : 0), w.speedBackward, -w.incline);
            b.addEdge(to, from, a, geom);
        }
    }

    /** @param grade the tagged incline along the edge, rise over run (NaN: untagged, the DEM decides) */
    private static void fill(EdgeAttributes a, KeptWay w, double length, int flags, float speed, float grade) {
        a.reset();
        a.grade = grade;
        a.lengthM = length;
        a.kind = EdgeKind.ROAD;
        a.roadClass = w.roadClass;
        a.surface = w.surface;
        a.speedKmh = speed;
        a.flags = flags;
        a.osmWayId = w.id;
        a.name = w.name;
        a.ruleId = w.rule;
    }

    /** What the first pass keeps of a road way. */
    private static final class KeptWay {
        long id;
        RoadClass roadClass;
        WayTags.Direction direction;
        int flags;
        Surface surface;
        String name;
        int rule;
        float speedForward;
        float speedBackward;
        /** OSM incline along the way's node order, rise over run; NaN when untagged or only up/down. */
        float incline;
        int[] nodes;
    }
}
