package org.robustroute.graph;

import static org.robustroute.graph.GraphFileLayout.CHUNK;
import static org.robustroute.graph.GraphFileLayout.MAGIC;
import static org.robustroute.graph.GraphFileLayout.elementSize;
import static org.robustroute.graph.GraphFileLayout.sections;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.FileChannel;
import java.nio.charset.StandardCharsets;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.zip.CRC32;
import org.robustroute.graph.GraphFileLayout.GridShape;
import org.robustroute.graph.GraphFileLayout.RuleSizes;
import org.robustroute.graph.GraphFileLayout.Section;

/** Writes the header and the sections of {@link GraphFileLayout} through one direct buffer. */
final class GraphFileWriter {
    private final Graph g;
    private final FileChannel ch;
    private final Progress progress;
    private final ByteBuffer buf = ByteBuffer.allocateDirect(CHUNK).order(ByteOrder.LITTLE_ENDIAN);
    private final CRC32 crc = new CRC32();
    private long written;
    private long total;

    GraphFileWriter(Graph g, FileChannel ch, Progress progress) {
        this.g = g;
        this.ch = ch;
        this.progress = progress;
    }

    void writeAll() throws IOException {
        int[] nameOffsets = new int[g.names.length + 1];
        byte[][] encoded = new byte[g.names.length][];
        for (int i = 0; i < g.names.length; i++) {
            encoded[i] = g.names[i].getBytes(StandardCharsets.UTF_8);
            nameOffsets[i + 1] = Math.addExact(nameOffsets[i], encoded[i].length);
        }
        byte[] nameBytes = new byte[nameOffsets[g.names.length]];
        for (int i = 0; i < encoded.length; i++) {
            System.arraycopy(encoded[i], 0, nameBytes, nameOffsets[i], encoded[i].length);
        }
        int geom = g.geomLat.length;
        String[] ruleStrings = g.rules.stringArray();
        int[] ruleStringOffsets = new int[ruleStrings.length + 1];
        byte[][] encodedRules = new byte[ruleStrings.length][];
        for (int i = 0; i < ruleStrings.length; i++) {
            encodedRules[i] = ruleStrings[i].getBytes(StandardCharsets.UTF_8);
            ruleStringOffsets[i + 1] = Math.addExact(ruleStringOffsets[i], encodedRules[i].length);
        }
        byte[] ruleStringBytes = new byte[ruleStringOffsets[ruleStrings.length]];
        for (int i = 0; i < encodedRules.length; i++) {
            System.arraycopy(encodedRules[i], 0, ruleStringBytes, ruleStringOffsets[i], encodedRules[i].length);
        }
        RuleSizes rs = new RuleSizes(g.rules.ruleCount(), g.rules.itemCount(), ruleStrings.length,
                ruleStringBytes.length, g.turnNodes.length);
        org.robustroute.graph.routing.Landmarks lm = g.landmarks();
        int k = lm == null ? 0 : lm.count();
        GridShape grid = GridShape.of(g.cells);
        List<Section> layout = sections(g.explicitNodeCount(), g.explicitEdgeCount(), geom, g.names.length,
                nameBytes.length, rs, grid, k);
        Map<String, String> meta = new java.util.LinkedHashMap<>(g.metadata);
        if (lm != null) {
            meta.put(GraphFileLayout.LANDMARK_COUNT, String.valueOf(k));
            meta.put(GraphFileLayout.LANDMARK_ROAD_KMH, Double.toString(lm.speeds().roadKmh()));
            meta.put(GraphFileLayout.LANDMARK_OFFROAD_KMH, Double.toString(lm.speeds().offRoadKmh()));
            meta.put(GraphFileLayout.LANDMARK_CLASS_KMH, lm.speeds().classKmhText());
            meta.put(GraphFileLayout.LANDMARK_LAND_KMH, lm.speeds().landKmhText());
        }
        TerrainCells c = g.cells != null ? g.cells : TerrainCells.NONE;
        Map<String, Object> arrays = Map.ofEntries(
                Map.entry("cellHeight", c.height), Map.entry("cellPresent", c.present),
                Map.entry("cellAccepted", c.accepted), Map.entry("cellWater", c.water),
                Map.entry("cellClass", c.edgeClass), Map.entry("cellCross", c.edgeCross),
                Map.entry("nodeLat", g.lat), Map.entry("nodeLon", g.lon), Map.entry("nodeElevation", g.elevation),
                Map.entry("nodeKind", g.nodeKind), Map.entry("firstEdge", g.firstEdge),
                Map.entry("edgeSource", g.edgeSource), Map.entry("edgeTarget", g.edgeTarget),
                Map.entry("edgeLength", g.edgeLength), Map.entry("edgeKind", g.edgeKind),
                Map.entry("roadClass", g.roadClass), Map.entry("surface", g.surface), Map.entry("speed", g.speed),
                Map.entry("grade", g.grade), Map.entry("crossSlope", g.crossSlope),
                Map.entry("landClass", g.landClass), Map.entry("flags", g.flags), Map.entry("wayId", g.wayId),
                Map.entry("nameId", g.nameId), Map.entry("geomStart", g.geomStart), Map.entry("geomLat", g.geomLat),
                Map.entry("geomLon", g.geomLon), Map.entry("firstInEdge", g.firstInEdge),
                Map.entry("inEdges", g.inEdges), Map.entry("nameOffsets", nameOffsets),
                Map.entry("nameBytes", nameBytes), Map.entry("edgeRule", g.ruleId),
                Map.entry("ruleStart", g.rules.ruleStartArray()), Map.entry("ruleType", g.rules.typeArray()),
                Map.entry("ruleKey", g.rules.keyArray()), Map.entry("ruleValue", g.rules.valueArray()),
                Map.entry("ruleCond", g.rules.conditionArray()),
                Map.entry("ruleCondValue", g.rules.conditionValueArray()), Map.entry("ruleRef", g.rules.refArray()),
                Map.entry("ruleStringOffsets", ruleStringOffsets), Map.entry("ruleStringBytes", ruleStringBytes),
                Map.entry("turnNode", g.turnNodes), Map.entry("turnBase", g.turnBase),
                Map.entry("landmarkNodes", lm == null ? new int[0] : lm.nodes()),
                Map.entry("landmarkDistances", lm == null ? new int[0] : lm.distances()));

        byte[] header = header(g, meta, geom, g.names.length, nameBytes.length, rs, grid, layout);
        total = header.length + 4L;
        for (Section s : layout) {
            total += s.totalBytes();
        }
        ByteBuffer.wrap(header, 12, 8).order(ByteOrder.LITTLE_ENDIAN).putLong(total);
        crc.reset();
        crc.update(header);
        ByteBuffer h = ByteBuffer.allocate(header.length + 4).order(ByteOrder.LITTLE_ENDIAN);
        h.put(header).putInt((int) crc.getValue()).flip();
        writeFully(h);
        for (Section s : layout) {
            writeSection(s, Objects.requireNonNull(arrays.get(s.name()), s.name()));
        }
    }

    /** @return the header without its CRC; the file length field is filled in by the caller */
    private static byte[] header(Graph g, Map<String, String> meta, int geom, int names, int nameBytes,
                                 RuleSizes rs, GridShape grid, List<Section> layout) {
        ByteBuffer b = ByteBuffer.allocate(4096).order(ByteOrder.LITTLE_ENDIAN);
        b.put(MAGIC).putInt(GraphFile.FORMAT_VERSION).putLong(0).putInt(0);
        b.putInt(g.explicitNodeCount()).putInt(g.explicitEdgeCount()).putInt(geom).putInt(names).putInt(nameBytes);
        b.putInt(rs.rules()).putInt(rs.items()).putInt(rs.strings()).putInt(rs.stringBytes()).putInt(rs.turnCopies());
        b.putInt(grid.nx()).putInt(grid.ny()).putInt(grid.neighbours()).putDouble(grid.minLon())
                .putDouble(grid.minLat()).putDouble(grid.spacingM()).putDouble(grid.kx()).putDouble(grid.ky());
        BBox box = g.bounds();
        b.putDouble(box.minLon()).putDouble(box.minLat()).putDouble(box.maxLon()).putDouble(box.maxLat());
        b.putInt(meta.size());
        for (Map.Entry<String, String> e : meta.entrySet()) {
            b = putString(b, e.getKey());
            b = putString(b, e.getValue());
        }
        b = ensure(b, 4);
        b.putInt(layout.size());
        b.flip();
        byte[] out = new byte[b.remaining()];
        b.get(out);
        ByteBuffer.wrap(out, 20, 4).order(ByteOrder.LITTLE_ENDIAN).putInt(out.length);
        return out;
    }

    private static ByteBuffer putString(ByteBuffer b, String s) {
        byte[] bytes = s == null ? null : s.getBytes(StandardCharsets.UTF_8);
        b = ensure(b, 4 + (bytes == null ? 0 : bytes.length));
        if (bytes == null) {
            b.putInt(-1);
        } else {
            b.putInt(bytes.length).put(bytes);
        }
        return b;
    }

    private static ByteBuffer ensure(ByteBuffer b, int more) {
        if (b.remaining() >= more) {
            return b;
        }
        ByteBuffer bigger = ByteBuffer.allocate(Math.max(2 * b.capacity(), b.position() + more))
                .order(ByteOrder.LITTLE_ENDIAN);
        b.flip();
        return bigger.put(b);
    }

    private void writeSection(Section s, Object array) throws IOException {
        ByteBuffer head = ByteBuffer.allocate(1 + s.name().length() + 1 + 8).order(ByteOrder.LITTLE_ENDIAN);
        head.put((byte) s.name().length()).put(s.name().getBytes(StandardCharsets.US_ASCII))
                .put((byte) s.type()).putLong(s.count()).flip();
        writeFully(head);
        crc.reset();
        int size = elementSize(s.type());
        int perChunk = CHUNK / size;
        int len = (int) s.count();
        if (array instanceof java.nio.IntBuffer ints && ints.capacity() != len) {
            throw new IllegalStateException("section " + s.name() + " has " + ints.capacity() + " values");
        }
        for (int off = 0; off < len; off += perChunk) {
            int k = Math.min(perChunk, len - off);
            buf.clear();
            switch (s.type()) {
                case 'B' -> buf.put((byte[]) array, off, k);
                case 'I' -> {
                    if (array instanceof java.nio.IntBuffer ints) {
                        buf.asIntBuffer().put(ints.duplicate().position(off).limit(off + k));
                    } else {
                        buf.asIntBuffer().put((int[]) array, off, k);
                    }
                }
                case 'F' -> buf.asFloatBuffer().put((float[]) array, off, k);
                case 'J' -> buf.asLongBuffer().put((long[]) array, off, k);
                case 'D' -> buf.asDoubleBuffer().put((double[]) array, off, k);
                default -> throw new IllegalStateException("type " + s.type());
            }
            buf.position(0).limit(k * size);
            crc.update(buf);
            buf.position(0);
            writeFully(buf);
            progress.checkCancelled();
        }
        ByteBuffer tail = ByteBuffer.allocate(4).order(ByteOrder.LITTLE_ENDIAN);
        tail.putInt((int) crc.getValue()).flip();
        writeFully(tail);
    }

    private void writeFully(ByteBuffer b) throws IOException {
        while (b.hasRemaining()) {
            written += ch.write(b);
        }
        progress.update("writing graph file", written, total);
    }
}
