package org.robustroute.graph;

import static org.robustroute.graph.GraphFileLayout.CHUNK;
import static org.robustroute.graph.GraphFileLayout.FIXED_PREFIX;
import static org.robustroute.graph.GraphFileLayout.MAGIC;
import static org.robustroute.graph.GraphFileLayout.MAX_HEADER_BYTES;
import static org.robustroute.graph.GraphFileLayout.REBUILD;
import static org.robustroute.graph.GraphFileLayout.elementSize;
import static org.robustroute.graph.GraphFileLayout.prefix;
import static org.robustroute.graph.GraphFileLayout.sections;

import java.io.IOException;
import java.nio.BufferUnderflowException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.FileChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.zip.CRC32;
import org.robustroute.graph.GraphFileLayout.GridShape;
import org.robustroute.graph.GraphFileLayout.RuleSizes;
import org.robustroute.graph.GraphFileLayout.Section;
import org.robustroute.graph.rules.RoadRules;

/**
 * Reads and checks the header, then the sections of {@link GraphFileLayout} through one direct buffer, then the
 * ranges of ids, offsets and enum codes; every refusal is a {@link DataException} naming the file.
 */
final class GraphFileReader {
    private final Path file;
    private final FileChannel ch;
    private final long size;
    private long pos;
    private long expectedSize = -1;
    private GraphFile.Header header;
    private int nameByteCount;
    private RuleSizes ruleSizes;
    private GridShape grid;
    private int explicitNodes;
    private int explicitEdges;
    private int landmarkCount;
    private ByteBuffer buf;
    private final CRC32 crc = new CRC32();

    /** Sections of at least this many bytes that may be mapped (the landmark distances) are mapped, not read. */
    private final long mapMinBytes;

    GraphFileReader(Path file, FileChannel ch, long mapMinBytes) throws IOException {
        this.file = file;
        this.ch = ch;
        this.size = ch.size();
        this.mapMinBytes = mapMinBytes;
    }

    private DataException fail(String what) {
        return new DataException(prefix(file) + what);
    }

    private DataException truncated() {
        String expected = expectedSize >= 0 ? ", expected " + expectedSize : " inside its header";
        return fail("file ends after " + size + " bytes" + expected + " (truncated); " + REBUILD);
    }

    private DataException damaged(String what) {
        return fail(what + " (file damaged); " + REBUILD);
    }

    /** Reads exactly {@code b.remaining()} bytes at the current position. */
    private void readFully(ByteBuffer b) throws IOException {
        if (pos + b.remaining() > size) {
            throw truncated();
        }
        while (b.hasRemaining()) {
            int r = ch.read(b, pos);
            if (r < 0) {
                throw truncated();
            }
            pos += r;
        }
    }

    /** Reads and checks the header; call before {@link #readSections}. */
    GraphFile.Header readHeader() throws IOException {
        if (size == 0) {
            throw fail("file is empty (0 bytes), not a graph file; " + REBUILD);
        }
        ByteBuffer start = ByteBuffer.allocate((int) Math.min(size, FIXED_PREFIX)).order(ByteOrder.LITTLE_ENDIAN);
        readFully(start);
        start.flip();
        byte[] magic = new byte[Math.min(MAGIC.length, start.remaining())];
        start.get(magic);
        if (!Arrays.equals(magic, Arrays.copyOf(MAGIC, magic.length))) {
            String kind = FileKind.of(file);
            throw fail("not a RobustRoute graph file (wrong magic)" + (kind != null ? ": it is " + kind
                    : "; build a graph with robustroute import --osm FILE --out GRAPH.rrg"));
        }
        if (start.remaining() < 4) {
            throw truncated();
        }
        int version = start.getInt();
        if (version != GraphFile.FORMAT_VERSION) {
            throw fail("unexpected format version " + version + ", expected " + GraphFile.FORMAT_VERSION + "; " + REBUILD);
        }
        if (start.remaining() < 12) {
            throw truncated();
        }
        long fileLength = start.getLong();
        int headerLength = start.getInt();
        if (headerLength < FIXED_PREFIX || headerLength > MAX_HEADER_BYTES || fileLength < headerLength) {
            throw damaged("header is inconsistent (header length " + headerLength + ", file length "
                    + fileLength + ")");
        }
        expectedSize = fileLength;
        ByteBuffer h = ByteBuffer.allocate(headerLength + 4).order(ByteOrder.LITTLE_ENDIAN);
        pos = 0;
        readFully(h);
        h.flip();
        crc.reset();
        crc.update(h.array(), 0, headerLength);
        if ((int) crc.getValue() != h.getInt(headerLength)) {
            throw damaged("header fails its checksum");
        }
        if (size > fileLength) {
            throw fail("file has " + size + " bytes, expected " + fileLength
                    + " (data after the end: not written by RobustRoute or damaged); " + REBUILD);
        }
        if (size < fileLength) {
            throw truncated();
        }
        h.position(FIXED_PREFIX).limit(headerLength);
        try {
            parseHeader(h, version, fileLength, headerLength);
        } catch (BufferUnderflowException | NegativeArraySizeException e) {
            throw damaged("header fields run past the header length " + headerLength);
        }
        return header;
    }

    private void parseHeader(ByteBuffer h, int version, long fileLength, int headerLength) {
        int n = h.getInt();
        int m = h.getInt();
        int geom = h.getInt();
        int names = h.getInt();
        int nameBytes = h.getInt();
        RuleSizes rs = new RuleSizes(h.getInt(), h.getInt(), h.getInt(), h.getInt(), h.getInt());
        if (n < 0 || m < 0 || geom < 0 || names < 0 || nameBytes < 0 || rs.anyNegative()) {
            throw damaged("header has a negative count");
        }
        grid = GridCheck.shape(new GridShape(h.getInt(), h.getInt(), h.getInt(), h.getDouble(), h.getDouble(),
                h.getDouble(), h.getDouble(), h.getDouble()), n, m, this::damaged);
        BBox box = new BBox(h.getDouble(), h.getDouble(), h.getDouble(), h.getDouble());
        int entries = h.getInt();
        Map<String, String> meta = new LinkedHashMap<>();
        for (int i = 0; i < entries; i++) {
            String key = getString(h);
            meta.put(key, getString(h));
        }
        int sectionCount = h.getInt();
        landmarkCount = landmarkCount(meta);
        List<Section> layout = sections(n, m, geom, names, nameBytes, rs, grid, landmarkCount);
        if (sectionCount != layout.size()) {
            throw damaged("header lists " + sectionCount + " sections, expected " + layout.size());
        }
        long sum = headerLength + 4;
        for (Section s : layout) {
            sum += s.totalBytes();
        }
        if (sum != fileLength) {
            throw damaged("header counts give " + sum + " bytes, but the header says " + fileLength);
        }
        nameByteCount = nameBytes;
        ruleSizes = rs;
        header = new GraphFile.Header(version, fileLength, (int) (n + grid.cells()),
                (int) (m + grid.cells() * grid.neighbours()), geom, names, box, Collections.unmodifiableMap(meta));
        explicitNodes = n;
        explicitEdges = m;
    }

    private int landmarkCount(Map<String, String> meta) {
        String k = meta.get(GraphFileLayout.LANDMARK_COUNT);
        if (k == null) {
            return 0;
        }
        try {
            int count = Integer.parseInt(k);
            if (count >= 1 && count <= 64) {
                return count;
            }
        } catch (NumberFormatException e) {
            // refused below
        }
        throw damaged("header gives '" + k + "' landmarks, expected 1..64");
    }

    /** @return the landmarks of the sections, checked, or null when the file has none */
    private org.robustroute.graph.routing.Landmarks landmarks(Map<String, Object> a, int n) {
        if (landmarkCount == 0) {
            return null;
        }
        Map<String, String> meta = header.metadata();
        double road;
        double off;
        try {
            road = Double.parseDouble(meta.getOrDefault(GraphFileLayout.LANDMARK_ROAD_KMH, "x"));
            off = Double.parseDouble(meta.getOrDefault(GraphFileLayout.LANDMARK_OFFROAD_KMH, "x"));
        } catch (NumberFormatException e) {
            throw damaged("header lacks the landmarks' lower-bound speeds");
        }
        if (!(road > 0) || !(off > 0) || !Double.isFinite(road) || !Double.isFinite(off)) {
            throw damaged("header gives landmark lower-bound speeds " + road + " and " + off + " km/h");
        }
        double[] byClass = org.robustroute.graph.routing.LowerBoundSpeeds.parseClassKmh(
                meta.get(GraphFileLayout.LANDMARK_CLASS_KMH));
        if (byClass == null || byClass.length != RoadClass.values().length) {
            throw damaged("header lacks the landmarks' lower-bound speeds per road class");
        }
        Map<Integer, Double> byLand = org.robustroute.graph.routing.LowerBoundSpeeds.parseLandKmh(
                meta.get(GraphFileLayout.LANDMARK_LAND_KMH));
        if (byLand == null) {
            throw damaged("header lacks the landmarks' lower-bound speeds per land class");
        }
        int[] nodes = (int[]) a.get("landmarkNodes");
        checkIds("landmarkNodes", nodes, n, "node");
        org.robustroute.graph.routing.LowerBoundSpeeds metric = new org.robustroute.graph.routing.LowerBoundSpeeds(
                road, off, byClass, byLand);
        if (a.get("landmarkDistances") instanceof MappedInts m) {
            return new org.robustroute.graph.routing.Landmarks(nodes, m.ints(), metric,
                    m.verify("landmarkDistances", this::damaged));
        }
        int[] d = (int[]) a.get("landmarkDistances");
        for (int i = 0; i < d.length; i++) {
            if (d[i] < 0) {
                throw damaged("section 'landmarkDistances' holds " + d[i] + " at index " + i
                        + ", not a distance");
            }
        }
        return new org.robustroute.graph.routing.Landmarks(nodes, d, metric);
    }

    private String getString(ByteBuffer h) {
        int len = h.getInt();
        if (len < 0) {
            return null;
        }
        if (len > h.remaining()) {
            throw new BufferUnderflowException();
        }
        byte[] b = new byte[len];
        h.get(b);
        return new String(b, StandardCharsets.UTF_8);
    }

    Graph readSections() throws IOException {
        GraphFile.Header hd = header;
        List<Section> layout = sections(explicitNodes, explicitEdges, hd.geometryPointCount(),
                hd.nameCount(), nameByteCount, ruleSizes, grid, landmarkCount);
        long largest = 0;
        for (Section s : layout) {
            largest = Math.max(largest, s.dataBytes());
        }
        buf = ByteBuffer.allocateDirect((int) Math.max(8, Math.min(CHUNK, largest)))
                .order(ByteOrder.LITTLE_ENDIAN);
        Map<String, Object> a = new LinkedHashMap<>();
        for (Section s : layout) {
            a.put(s.name(), readSection(s));
        }
        return checkedGraph(a);
    }

    /** Checks ids, offsets and enum codes of the sections, then builds the graph from them. */
    private Graph checkedGraph(Map<String, Object> a) {
        GraphFile.Header hd = header;
        int n = explicitNodes;
        int m = explicitEdges;
        TerrainCells cells = GridCheck.cells(grid, a, this::damaged);
        int ids = hd.nodeCount();
        int[] nameOffsets = (int[]) a.get("nameOffsets");
        byte[] nameBytes = (byte[]) a.get("nameBytes");
        checkOffsets("nameOffsets", nameOffsets, nameBytes.length);
        String[] names = new String[hd.nameCount()];
        for (int i = 0; i < names.length; i++) {
            names[i] = new String(nameBytes, nameOffsets[i], nameOffsets[i + 1] - nameOffsets[i],
                    StandardCharsets.UTF_8);
        }
        checkCodes("nodeKind", (byte[]) a.get("nodeKind"), NodeKind.values().length);
        checkDegrees("nodeLat", (double[]) a.get("nodeLat"), 90);
        checkDegrees("nodeLon", (double[]) a.get("nodeLon"), 180);
        checkDegrees("geomLat", (double[]) a.get("geomLat"), 90);
        checkDegrees("geomLon", (double[]) a.get("geomLon"), 180);
        checkLengths("edgeLength", (double[]) a.get("edgeLength"));
        checkOffsets("firstEdge", (int[]) a.get("firstEdge"), cells == null ? m : ends((int[]) a.get("firstEdge"), m));
        checkIds("edgeSource", (int[]) a.get("edgeSource"), ids, "node");
        checkIds("edgeTarget", (int[]) a.get("edgeTarget"), ids, "node");
        if (cells != null) {
            GridCheck.links((int[]) a.get("edgeSource"), (int[]) a.get("edgeTarget"), n, cells, this::damaged);
        }
        checkCodes("edgeKind", (byte[]) a.get("edgeKind"), EdgeKind.values().length);
        checkCodes("roadClass", (byte[]) a.get("roadClass"), RoadClass.values().length);
        checkCodes("surface", (byte[]) a.get("surface"), Surface.values().length);
        int[] nameId = (int[]) a.get("nameId");
        for (int e = 0; e < m; e++) {
            if (nameId[e] < -1 || nameId[e] >= names.length) {
                throw damaged("section 'nameId' holds " + nameId[e] + " at index " + e + ", not a name id");
            }
        }
        checkOffsets("geomStart", (int[]) a.get("geomStart"), hd.geometryPointCount());
        checkOffsets("firstInEdge", (int[]) a.get("firstInEdge"),
                cells == null ? m : ends((int[]) a.get("firstInEdge"), m));
        checkIds("inEdges", (int[]) a.get("inEdges"), m, "edge");
        checkAdjacency((int[]) a.get("firstEdge"), (int[]) a.get("edgeSource"), (int[]) a.get("firstInEdge"),
                (int[]) a.get("inEdges"), (int[]) a.get("edgeTarget"));
        RoadRules rules = checkedRules(a);
        int[] edgeRule = (int[]) a.get("edgeRule");
        checkIds("edgeRule", edgeRule, rules.ruleCount(), "rule");
        int[] turnNode = (int[]) a.get("turnNode");
        int[] turnBase = (int[]) a.get("turnBase");
        byte[] kinds = (byte[]) a.get("nodeKind");
        checkIds("turnBase", turnBase, n, "node");
        checkIds("turnNode", turnNode, n, "node");
        for (int i = 0; i < turnNode.length; i++) {
            if (kinds[turnNode[i]] != NodeKind.TURN.ordinal() || i > 0 && turnNode[i] <= turnNode[i - 1]) {
                throw damaged("section 'turnNode' holds " + turnNode[i] + " at index " + i
                        + ", not the next turn-state copy in id order");
            }
        }
        org.robustroute.graph.routing.Landmarks landmarks = landmarks(a, ids);
        Map<String, String> meta = new LinkedHashMap<>(hd.metadata());
        meta.keySet().removeIf(key -> key.startsWith("landmarks."));
        Graph g = new Graph((double[]) a.get("nodeLat"), (double[]) a.get("nodeLon"), (float[]) a.get("nodeElevation"),
                (byte[]) a.get("nodeKind"), (int[]) a.get("firstEdge"), (int[]) a.get("edgeSource"),
                (int[]) a.get("edgeTarget"), (double[]) a.get("edgeLength"), (byte[]) a.get("edgeKind"),
                (byte[]) a.get("roadClass"), (byte[]) a.get("surface"), (float[]) a.get("speed"),
                (float[]) a.get("grade"), (float[]) a.get("crossSlope"), (byte[]) a.get("landClass"),
                (int[]) a.get("flags"), (long[]) a.get("wayId"), nameId, names, (int[]) a.get("geomStart"),
                (double[]) a.get("geomLat"), (double[]) a.get("geomLon"), (int[]) a.get("firstInEdge"),
                (int[]) a.get("inEdges"), meta, edgeRule, rules, turnNode, turnBase, cells);
        g.attachLandmarks(landmarks);
        return g;
    }

    /** Checks the rule table's offsets, item types and string ids, then builds it. */
    private RoadRules checkedRules(Map<String, Object> a) {
        int[] offsets = (int[]) a.get("ruleStringOffsets");
        byte[] bytes = (byte[]) a.get("ruleStringBytes");
        checkOffsets("ruleStringOffsets", offsets, bytes.length);
        String[] strings = new String[offsets.length - 1];
        for (int i = 0; i < strings.length; i++) {
            strings[i] = new String(bytes, offsets[i], offsets[i + 1] - offsets[i], StandardCharsets.UTF_8);
        }
        byte[] type = (byte[]) a.get("ruleType");
        int[] key = (int[]) a.get("ruleKey");
        checkOffsets("ruleStart", (int[]) a.get("ruleStart"), type.length);
        for (int i = 0; i < type.length; i++) {
            if (type[i] < RoadRules.LIMIT || type[i] > RoadRules.TURN_EXCEPT) {
                throw damaged("section 'ruleType' holds code " + type[i] + " at index " + i + ", known codes are "
                        + RoadRules.LIMIT + ".." + RoadRules.TURN_EXCEPT);
            }
            boolean limit = type[i] <= RoadRules.LIMIT_UNREAD;
            int bound = limit ? org.robustroute.graph.rules.LimitKind.values().length : strings.length;
            if (key[i] < 0 || key[i] >= bound) {
                throw damaged("section 'ruleKey' holds " + key[i] + " at index " + i + ", not a "
                        + (limit ? "limit kind" : "rule string") + " id (0.." + (bound - 1) + ")");
            }
        }
        return new RoadRules((int[]) a.get("ruleStart"), type, key, (float[]) a.get("ruleValue"),
                (byte[]) a.get("ruleCond"), (float[]) a.get("ruleCondValue"), (long[]) a.get("ruleRef"), strings);
    }

    private Object readSection(Section s) throws IOException {
        ByteBuffer first = ByteBuffer.allocate(1);
        readFully(first);
        int nameLen = first.get(0) & 0xFF;
        ByteBuffer head = ByteBuffer.allocate(nameLen + 1 + 8).order(ByteOrder.LITTLE_ENDIAN);
        readFully(head);
        String name = new String(head.array(), 0, nameLen, StandardCharsets.ISO_8859_1);
        if (!name.equals(s.name())) {
            // a damaged name may hold any bytes; only a plain one is worth quoting in a one-line message
            String found = name.matches("[A-Za-z]{1,32}") ? "section '" + name + "'" : "an unreadable section name";
            throw damaged(found + " found where section '" + s.name() + "' belongs");
        }
        char type = (char) head.get(nameLen);
        if (type != s.type()) {
            String found = type >= 'A' && type <= 'Z' ? "'" + type + "'" : "byte " + (int) type;
            throw damaged("section '" + s.name() + "' has element type " + found + ", expected '" + s.type()
                    + "'");
        }
        long count = head.getLong(nameLen + 1);
        if (count != s.count()) {
            throw damaged("section '" + s.name() + "' holds " + count + " values, expected " + s.count()
                    + " from the header counts");
        }
        if (type == 'I' && s.name().equals("landmarkDistances") && s.dataBytes() >= mapMinBytes
                && s.dataBytes() <= Integer.MAX_VALUE) {
            // the largest section by far (256 bytes per node with 32 landmarks): map it, check it in the background
            java.nio.MappedByteBuffer mapped = ch.map(FileChannel.MapMode.READ_ONLY, pos, s.dataBytes());
            pos += s.dataBytes();
            ByteBuffer tail = ByteBuffer.allocate(4).order(ByteOrder.LITTLE_ENDIAN);
            readFully(tail);
            return new MappedInts(mapped, tail.getInt(0));
        }
        int len = (int) count;
        int size = elementSize(type);
        Object array = switch (type) {
            case 'B' -> new byte[len];
            case 'I' -> new int[len];
            case 'F' -> new float[len];
            case 'J' -> new long[len];
            case 'D' -> new double[len];
            default -> throw new IllegalStateException("type " + type);
        };
        crc.reset();
        if (type == 'B') {
            ByteBuffer wrap = ByteBuffer.wrap((byte[]) array);
            readFully(wrap);
            crc.update((byte[]) array);
        } else {
            int perChunk = buf.capacity() / size;
            for (int off = 0; off < len; off += perChunk) {
                int k = Math.min(perChunk, len - off);
                buf.clear().limit(k * size);
                readFully(buf);
                buf.flip();
                crc.update(buf);
                buf.position(0);
                switch (type) {
                    case 'I' -> buf.asIntBuffer().get((int[]) array, off, k);
                    case 'F' -> buf.asFloatBuffer().get((float[]) array, off, k);
                    case 'J' -> buf.asLongBuffer().get((long[]) array, off, k);
                    default -> buf.asDoubleBuffer().get((double[]) array, off, k);
                }
            }
        }
        ByteBuffer tail = ByteBuffer.allocate(4).order(ByteOrder.LITTLE_ENDIAN);
        readFully(tail);
        if (tail.getInt(0) != (int) crc.getValue()) {
            throw damaged("section '" + s.name() + "' fails its checksum");
        }
        return array;
    }

    /** Coordinates must be numbers within +-limit degrees: a router cannot measure a way to longitude 26638. */
    private void checkDegrees(String section, double[] values, double limit) {
        for (int i = 0; i < values.length; i++) {
            if (!(values[i] >= -limit && values[i] <= limit)) {
                throw damaged("section '" + section + "' holds " + values[i] + " at index " + i + ", not a"
                        + " coordinate in -" + (int) limit + " .. " + (int) limit + " degrees");
            }
        }
    }

    /**
     * The routers walk the out-edges of a node from firstEdge and its in-edges from firstInEdge: each edge must
     * start at the node it is listed from, and be listed exactly once into the node it ends at, or a backward
     * search would miss it or follow it from the wrong node. With a terrain grid the edges from and into cells
     * follow the explicit nodes' rows, in cell order (they are found by binary search).
     */
    private void checkAdjacency(int[] firstEdge, int[] source, int[] firstInEdge, int[] inEdges, int[] target) {
        int last = firstEdge.length - 1;
        for (int v = 0; v < last; v++) {
            for (int e = firstEdge[v]; e < firstEdge[v + 1]; e++) {
                if (source[e] != v) {
                    throw damaged("section 'edgeSource' holds " + source[e] + " at index " + e + ", but section"
                            + " 'firstEdge' lists edge " + e + " among the edges from node " + v);
                }
            }
        }
        for (int e = firstEdge[last]; e < source.length; e++) {
            if (source[e] < last || e > firstEdge[last] && source[e] < source[e - 1]) {
                throw damaged("section 'edgeSource' holds " + source[e] + " at index " + e + ", but the edges"
                        + " after the explicit nodes' must leave grid cells in id order");
            }
        }
        java.util.BitSet listed = new java.util.BitSet(inEdges.length);
        for (int v = 0; v < last; v++) {
            for (int i = firstInEdge[v]; i < firstInEdge[v + 1]; i++) {
                checkListed(inEdges[i], v, target, listed, true);
            }
        }
        for (int i = firstInEdge[last]; i < inEdges.length; i++) {
            int v = target[inEdges[i]];
            checkListed(inEdges[i], v, target, listed, v >= last && (i == firstInEdge[last]
                    || v >= target[inEdges[i - 1]]));
        }
    }

    private void checkListed(int e, int v, int[] target, java.util.BitSet listed, boolean ordered) {
        if (target[e] != v || listed.get(e) || !ordered) {
            throw damaged("section 'inEdges' lists edge " + e + " among the edges into node " + v + ", but"
                    + (listed.get(e) ? " it is listed there already" : !ordered ? " not in node order"
                    : " it ends at node " + target[e]));
        }
        listed.set(e);
    }

    /** Lengths must be finite and not negative: a NaN length makes every route through the edge NaN seconds. */
    private void checkLengths(String section, double[] values) {
        for (int i = 0; i < values.length; i++) {
            if (!(values[i] >= 0) || Double.isInfinite(values[i])) {
                throw damaged("section '" + section + "' holds " + values[i] + " at index " + i + ", not a length"
                        + " in metres (finite, 0 or more)");
            }
        }
    }

    private void checkCodes(String section, byte[] codes, int limit) {
        for (int i = 0; i < codes.length; i++) {
            if ((codes[i] & 0xFF) >= limit) {
                throw damaged("section '" + section + "' holds code " + (codes[i] & 0xFF) + " at index " + i
                        + ", known codes are 0.." + (limit - 1));
            }
        }
    }

    private void checkIds(String section, int[] ids, int limit, String what) {
        for (int i = 0; i < ids.length; i++) {
            if (ids[i] < 0 || ids[i] >= limit) {
                throw damaged("section '" + section + "' holds " + ids[i] + " at index " + i + ", not a " + what
                        + " id (0.." + (limit - 1) + ")");
            }
        }
    }

    /** @return where offsets over the explicit nodes may end: their last value when within 0..m, else m */
    private static int ends(int[] offsets, int m) {
        int v = offsets[offsets.length - 1];
        return v >= 0 && v <= m ? v : m;
    }

    /** Offsets must start at 0, never decrease and end at the length of what they index. */
    private void checkOffsets(String section, int[] offsets, int end) {
        if (offsets[0] != 0 || offsets[offsets.length - 1] != end) {
            throw damaged("section '" + section + "' runs from " + offsets[0] + " to "
                    + offsets[offsets.length - 1] + ", expected 0 to " + end);
        }
        for (int i = 1; i < offsets.length; i++) {
            if (offsets[i] < offsets[i - 1]) {
                throw damaged("section '" + section + "' decreases at index " + i);
            }
        }
    }
}
