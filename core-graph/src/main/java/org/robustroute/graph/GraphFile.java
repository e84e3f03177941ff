package org.robustroute.graph;

import java.io.IOException;
import java.nio.BufferUnderflowException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.FileChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.StandardOpenOption;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.zip.CRC32;

/**
 * Reads and writes a {@link Graph} as a RobustRoute graph file ({@code .rrg}).
 * <p>
 * Layout (all numbers little-endian, strings UTF-8 with an int byte length, -1 for null):
 * <pre>
 * header   magic "RRGRAPH1" (8 bytes), int format version, long file length (bytes),
 *          int header length (bytes up to the header CRC), int node count, int edge count,
 *          int inner geometry point count, int name count, int name byte count,
 *          4 doubles bounding box (minLon, minLat, maxLon, maxLat; degrees),
 *          int metadata entries, then key and value strings, int section count,
 *          int CRC32 of every header byte before it
 * sections one per array, in a fixed order: byte name length, name (ASCII), byte element type
 *          (B byte, I int, J long, F float, D double), long element count, the elements, int CRC32 of the
 *          element bytes
 * </pre>
 * The header fixes every section's length, so loading knows the exact file size before it reads a section.
 * Writing goes to a temporary file in the target's directory that is forced to disk and then moved into place
 * atomically, so a crash never leaves a half-written graph. Loading checks magic, version, length, the header CRC,
 * each section's name, type, length and CRC, and the ranges of ids and enum codes, and refuses a mismatch with a
 * {@link DataException} that names the file and what is wrong.
 */
public final class GraphFile {
    /** Format version written by this code; files of other versions are refused. */
    public static final int FORMAT_VERSION = 1;
    private static final byte[] MAGIC = "RRGRAPH1".getBytes(StandardCharsets.US_ASCII);
    /** Bytes of the fixed-size start of the header: magic, version, file length, header length. */
    private static final int FIXED_PREFIX = 8 + 4 + 8 + 4;
    /** Metadata is a few build parameters; a header claiming more than this is damaged. */
    private static final int MAX_HEADER_BYTES = 64 << 20;
    /** Transfer buffer size; a multiple of 8 so that no element straddles two chunks. */
    private static final int CHUNK = 1 << 20;
    private static final String REBUILD = "rebuild it with robustroute import";

    private GraphFile() {
    }

    /** What the header of a graph file says, read without loading the arrays. */
    public record Header(int formatVersion, long fileBytes, int nodeCount, int edgeCount, int geometryPointCount,
                         int nameCount, BBox bounds, Map<String, String> metadata) {
    }

    /**
     * Writes the graph to the file, replacing an existing file only once the new one is complete.
     *
     * @throws DataException naming the file when it cannot be written (missing directory, no space, ...);
     *                       the target is then untouched and no temporary file is left
     */
    public static void write(Graph g, Path file) {
        write(g, file, Progress.NONE);
    }

    /**
     * Writes the graph to the file, reporting bytes written.
     *
     * @throws Progress.CancelledException when cancelled; the target is then untouched and no temporary file is
     *                                     left
     */
    public static void write(Graph g, Path file, Progress progress) {
        Path abs = file.toAbsolutePath();
        Path dir = abs.getParent();
        if (dir == null || !Files.isDirectory(dir)) {
            throw new DataException("graph file " + file + ": cannot write it, directory " + dir
                    + " does not exist; create it first or choose another output path");
        }
        if (Files.isDirectory(abs)) {
            throw new DataException("graph file " + file + ": cannot write it, a directory of that name exists");
        }
        Path tmp;
        try {
            tmp = Files.createTempFile(dir, abs.getFileName() + ".", ".rrg.tmp");
        } catch (IOException e) {
            throw new DataException("graph file " + file + ": cannot create a temporary file in " + dir + ": "
                    + e.getMessage(), e);
        }
        shareLikeTarget(tmp, abs);
        boolean moved = false;
        try {
            try (FileChannel ch = FileChannel.open(tmp, StandardOpenOption.WRITE,
                    StandardOpenOption.TRUNCATE_EXISTING)) {
                new Writer(g, ch, progress).writeAll();
                ch.force(true);
            }
            try {
                Files.move(tmp, abs, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
            } catch (AtomicMoveNotSupportedException e) {
                Files.move(tmp, abs, StandardCopyOption.REPLACE_EXISTING);
            }
            moved = true;
        } catch (IOException e) {
            throw new DataException("graph file " + file + ": cannot write it: " + e, e);
        } finally {
            if (!moved) {
                try {
                    Files.deleteIfExists(tmp);
                } catch (IOException ignored) {
                    // the original error matters more than a leftover temporary file
                }
            }
        }
    }

    /**
     * Temporary files are created readable by the owner only; give the new file the permissions of the file it
     * replaces, or rw-r--r-- like an ordinary new file, so other users can still read it.
     */
    private static void shareLikeTarget(Path tmp, Path target) {
        try {
            java.util.Set<java.nio.file.attribute.PosixFilePermission> perms = Files.exists(target)
                    ? Files.getPosixFilePermissions(target)
                    : java.nio.file.attribute.PosixFilePermissions.fromString("rw-r--r--");
            Files.setPosixFilePermissions(tmp, perms);
        } catch (UnsupportedOperationException | IOException e) {
            // not a POSIX file system (Windows): the default permissions are fine there
        }
    }

    /**
     * Loads a graph file written by {@link #write}.
     *
     * @throws DataException naming the file and the problem when it is missing, not a graph file, of another
     *                       format version, truncated or damaged
     */
    public static Graph read(Path file) {
        try (FileChannel ch = open(file)) {
            Reader r = new Reader(file, ch);
            r.readHeader();
            return r.readSections();
        } catch (IOException e) {
            throw new DataException(prefix(file) + "cannot read it: " + e, e);
        }
    }

    /**
     * Reads only the header: counts, bounding box, metadata. The file length is checked, the sections are not.
     *
     * @throws DataException as {@link #read} for problems in the header
     */
    public static Header readHeader(Path file) {
        try (FileChannel ch = open(file)) {
            Reader r = new Reader(file, ch);
            r.readHeader();
            return r.header;
        } catch (IOException e) {
            throw new DataException(prefix(file) + "cannot read it: " + e, e);
        }
    }

    private static FileChannel open(Path file) throws IOException {
        if (Files.isDirectory(file)) {
            throw new DataException(prefix(file) + "is a directory, not a graph file");
        }
        try {
            return FileChannel.open(file, StandardOpenOption.READ);
        } catch (NoSuchFileException e) {
            throw new DataException(prefix(file) + "does not exist; build it with robustroute import --osm FILE --out "
                    + file);
        }
    }

    private static String prefix(Path file) {
        return "graph file " + file + ": ";
    }

    /** The arrays of the graph in file order, with the element count each must have. */
    private static List<Section> sections(int n, int m, int geom, int names, int nameBytes) {
        List<Section> s = new ArrayList<>();
        s.add(new Section("nodeLat", 'D', n));
        s.add(new Section("nodeLon", 'D', n));
        s.add(new Section("nodeElevation", 'F', n));
        s.add(new Section("nodeKind", 'B', n));
        s.add(new Section("firstEdge", 'I', n + 1L));
        s.add(new Section("edgeSource", 'I', m));
        s.add(new Section("edgeTarget", 'I', m));
        s.add(new Section("edgeLength", 'D', m));
        s.add(new Section("edgeKind", 'B', m));
        s.add(new Section("roadClass", 'B', m));
        s.add(new Section("surface", 'B', m));
        s.add(new Section("speed", 'F', m));
        s.add(new Section("grade", 'F', m));
        s.add(new Section("crossSlope", 'F', m));
        s.add(new Section("landClass", 'B', m));
        s.add(new Section("flags", 'I', m));
        s.add(new Section("wayId", 'J', m));
        s.add(new Section("nameId", 'I', m));
        s.add(new Section("geomStart", 'I', m + 1L));
        s.add(new Section("geomLat", 'D', geom));
        s.add(new Section("geomLon", 'D', geom));
        s.add(new Section("firstInEdge", 'I', n + 1L));
        s.add(new Section("inEdges", 'I', m));
        s.add(new Section("nameOffsets", 'I', names + 1L));
        s.add(new Section("nameBytes", 'B', nameBytes));
        return s;
    }

    private record Section(String name, char type, long count) {
        long dataBytes() {
            return count * elementSize(type);
        }

        long totalBytes() {
            return 1 + name.length() + 1 + 8 + dataBytes() + 4;
        }
    }

    private static int elementSize(char type) {
        switch (type) {
            case 'B':
                return 1;
            case 'I':
            case 'F':
                return 4;
            case 'J':
            case 'D':
                return 8;
            default:
                throw new IllegalArgumentException("element type " + type);
        }
    }

    /** Writes header and sections through one direct buffer. */
    private static final class Writer {
        private final Graph g;
        private final FileChannel ch;
        private final Progress progress;
        private final ByteBuffer buf = ByteBuffer.allocateDirect(CHUNK).order(ByteOrder.LITTLE_ENDIAN);
        private final CRC32 crc = new CRC32();
        private long written;
        private long total;

        Writer(Graph g, FileChannel ch, Progress progress) {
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
            List<Section> layout = sections(g.nodeCount(), g.edgeCount(), geom, g.names.length, nameBytes.length);
            Object[] arrays = {g.lat, g.lon, g.elevation, g.nodeKind, g.firstEdge, g.edgeSource, g.edgeTarget,
                g.edgeLength, g.edgeKind, g.roadClass, g.surface, g.speed, g.grade, g.crossSlope, g.landClass,
                g.flags, g.wayId, g.nameId, g.geomStart, g.geomLat, g.geomLon, g.firstInEdge, g.inEdges,
                nameOffsets, nameBytes};

            byte[] header = header(g, geom, g.names.length, nameBytes.length, layout);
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
            for (int i = 0; i < layout.size(); i++) {
                writeSection(layout.get(i), arrays[i]);
            }
        }

        /** @return the header without its CRC; the file length field is filled in by the caller */
        private static byte[] header(Graph g, int geom, int names, int nameBytes, List<Section> layout) {
            ByteBuffer b = ByteBuffer.allocate(4096).order(ByteOrder.LITTLE_ENDIAN);
            b.put(MAGIC).putInt(FORMAT_VERSION).putLong(0).putInt(0);
            b.putInt(g.nodeCount()).putInt(g.edgeCount()).putInt(geom).putInt(names).putInt(nameBytes);
            BBox box = g.bounds();
            b.putDouble(box.minLon()).putDouble(box.minLat()).putDouble(box.maxLon()).putDouble(box.maxLat());
            b.putInt(g.metadata.size());
            for (Map.Entry<String, String> e : g.metadata.entrySet()) {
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
            for (int off = 0; off < len; off += perChunk) {
                int k = Math.min(perChunk, len - off);
                buf.clear();
                switch (s.type()) {
                    case 'B' -> buf.put((byte[]) array, off, k);
                    case 'I' -> buf.asIntBuffer().put((int[]) array, off, k);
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

    /** Reads and checks the header, then the sections, through one direct buffer. */
    private static final class Reader {
        private final Path file;
        private final FileChannel ch;
        private final long size;
        private long pos;
        private long expectedSize = -1;
        private Header header;
        private int nameByteCount;
        private ByteBuffer buf;
        private final CRC32 crc = new CRC32();

        Reader(Path file, FileChannel ch) throws IOException {
            this.file = file;
            this.ch = ch;
            this.size = ch.size();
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

        void readHeader() throws IOException {
            if (size == 0) {
                throw fail("file is empty (0 bytes), not a graph file; " + REBUILD);
            }
            ByteBuffer start = ByteBuffer.allocate((int) Math.min(size, FIXED_PREFIX)).order(ByteOrder.LITTLE_ENDIAN);
            readFully(start);
            start.flip();
            byte[] magic = new byte[Math.min(MAGIC.length, start.remaining())];
            start.get(magic);
            if (!Arrays.equals(magic, Arrays.copyOf(MAGIC, magic.length))) {
                throw fail("not a RobustRoute graph file (wrong magic)");
            }
            if (start.remaining() < 4) {
                throw truncated();
            }
            int version = start.getInt();
            if (version != FORMAT_VERSION) {
                throw fail("unexpected format version " + version + ", expected " + FORMAT_VERSION + "; " + REBUILD);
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
        }

        private void parseHeader(ByteBuffer h, int version, long fileLength, int headerLength) {
            int n = h.getInt();
            int m = h.getInt();
            int geom = h.getInt();
            int names = h.getInt();
            int nameBytes = h.getInt();
            if (n < 0 || m < 0 || geom < 0 || names < 0 || nameBytes < 0) {
                throw damaged("header has a negative count");
            }
            BBox box = new BBox(h.getDouble(), h.getDouble(), h.getDouble(), h.getDouble());
            int entries = h.getInt();
            Map<String, String> meta = new LinkedHashMap<>();
            for (int i = 0; i < entries; i++) {
                String key = getString(h);
                meta.put(key, getString(h));
            }
            int sectionCount = h.getInt();
            List<Section> layout = sections(n, m, geom, names, nameBytes);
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
            header = new Header(version, fileLength, n, m, geom, names, box, Collections.unmodifiableMap(meta));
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
            Header hd = header;
            List<Section> layout = sections(hd.nodeCount(), hd.edgeCount(), hd.geometryPointCount(),
                    hd.nameCount(), nameByteCount);
            long largest = 0;
            for (Section s : layout) {
                largest = Math.max(largest, s.dataBytes());
            }
            buf = ByteBuffer.allocateDirect((int) Math.max(8, Math.min(CHUNK, largest)))
                    .order(ByteOrder.LITTLE_ENDIAN);
            Object[] a = new Object[layout.size()];
            for (int i = 0; i < layout.size(); i++) {
                a[i] = readSection(layout.get(i));
            }
            int n = hd.nodeCount();
            int m = hd.edgeCount();
            int[] nameOffsets = (int[]) a[23];
            byte[] nameBytes = (byte[]) a[24];
            checkOffsets("nameOffsets", nameOffsets, nameBytes.length);
            String[] names = new String[hd.nameCount()];
            for (int i = 0; i < names.length; i++) {
                names[i] = new String(nameBytes, nameOffsets[i], nameOffsets[i + 1] - nameOffsets[i],
                        StandardCharsets.UTF_8);
            }
            checkCodes("nodeKind", (byte[]) a[3], NodeKind.values().length);
            checkOffsets("firstEdge", (int[]) a[4], m);
            checkIds("edgeSource", (int[]) a[5], n, "node");
            checkIds("edgeTarget", (int[]) a[6], n, "node");
            checkCodes("edgeKind", (byte[]) a[8], EdgeKind.values().length);
            checkCodes("roadClass", (byte[]) a[9], RoadClass.values().length);
            checkCodes("surface", (byte[]) a[10], Surface.values().length);
            int[] nameId = (int[]) a[17];
            for (int e = 0; e < m; e++) {
                if (nameId[e] < -1 || nameId[e] >= names.length) {
                    throw damaged("section 'nameId' holds " + nameId[e] + " at index " + e + ", not a name id");
                }
            }
            checkOffsets("geomStart", (int[]) a[18], hd.geometryPointCount());
            checkOffsets("firstInEdge", (int[]) a[21], m);
            checkIds("inEdges", (int[]) a[22], m, "edge");
            return new Graph((double[]) a[0], (double[]) a[1], (float[]) a[2], (byte[]) a[3], (int[]) a[4],
                    (int[]) a[5], (int[]) a[6], (double[]) a[7], (byte[]) a[8], (byte[]) a[9], (byte[]) a[10],
                    (float[]) a[11], (float[]) a[12], (float[]) a[13], (byte[]) a[14], (int[]) a[15],
                    (long[]) a[16], nameId, names, (int[]) a[18], (double[]) a[19], (double[]) a[20],
                    (int[]) a[21], (int[]) a[22], hd.metadata());
        }

        private Object readSection(Section s) throws IOException {
            ByteBuffer first = ByteBuffer.allocate(1);
            readFully(first);
            int nameLen = first.get(0) & 0xFF;
            ByteBuffer head = ByteBuffer.allocate(nameLen + 1 + 8).order(ByteOrder.LITTLE_ENDIAN);
            readFully(head);
            String name = new String(head.array(), 0, nameLen, StandardCharsets.ISO_8859_1);
            if (!name.equals(s.name())) {
                throw damaged("section '" + name + "' found where section '" + s.name() + "' belongs");
            }
            char type = (char) head.get(nameLen);
            if (type != s.type()) {
                throw damaged("section '" + s.name() + "' has element type '" + type + "', expected '" + s.type()
                        + "'");
            }
            long count = head.getLong(nameLen + 1);
            if (count != s.count()) {
                throw damaged("section '" + s.name() + "' holds " + count + " values, expected " + s.count()
                        + " from the header counts");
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
}
