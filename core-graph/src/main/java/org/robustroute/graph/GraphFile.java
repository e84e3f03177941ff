package org.robustroute.graph;

import java.io.IOException;
import java.nio.channels.FileChannel;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.Map;
import org.robustroute.graph.util.AtomicFiles;

/**
 * Reads and writes a {@link Graph} as a RobustRoute graph file ({@code .rrg}).
 * <p>
 * Layout (all numbers little-endian, strings UTF-8 with an int byte length, -1 for null):
 * <pre>
 * header   magic "RRGRAPH1" (8 bytes), int format version, long file length (bytes),
 *          int header length (bytes up to the header CRC), int node count, int edge count,
 *          int inner geometry point count, int name count, int name byte count,
 *          5 ints of road-rule sizes (rules, rule items, rule strings, their bytes, turn-state copies),
 *          4 doubles bounding box (minLon, minLat, maxLon, maxLat; degrees),
 *          int metadata entries, then key and value strings, int section count,
 *          int CRC32 of every header byte before it
 * sections one per array, in a fixed order: byte name length, name (ASCII), byte element type
 *          (B byte, I int, J long, F float, D double), long element count, the elements, int CRC32 of the
 *          element bytes
 * </pre>
 * Since version 4 the header also gives the implicit terrain grid's shape (5 ints of rule sizes are followed by
 * int columns, int rows, int neighbours, 5 doubles origin longitude and latitude, spacing, metres per degree of
 * longitude and latitude; all zero without a grid) and the grid's six sections (cell heights, node bits, accepted and
 * water bits, class and cross-slope per forward direction) come before the landmarks; node and edge counts are those
 * of the explicit nodes and edges, the cells' ids follow. Landmark distances of 64 MB or more are mapped into
 * memory on loading and checked in the background ({@link #MAP_MIN_BYTES}).
 * Since version 3 the sections end with the road rules (a rule id per edge, the rule table, the turn-state
 * copies of junctions) and the landmarks (their count and lower-bound speeds in the metadata).
 * The header fixes every section's length, so loading knows the exact file size before it reads a section.
 * Writing goes through {@link AtomicFiles}, so a crash never leaves a half-written graph. Loading checks magic, version, length, the header CRC,
 * each section's name, type, length and CRC, and the ranges of ids and enum codes, and refuses a mismatch with a
 * {@link DataException} that names the file and what is wrong.
 */
public final class GraphFile {
    /** Format version written by this code; files of other versions are refused. */
    public static final int FORMAT_VERSION = 4;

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
        AtomicFiles.writeChannel(file, "graph file", ch -> new GraphFileWriter(g, ch, progress).writeAll());
    }

    /**
     * Loads a graph file written by {@link #write}.
     *
     * @throws DataException naming the file and the problem when it is missing, not a graph file, of another
     *                       format version, truncated or damaged
     */
    public static Graph read(Path file) {
        return read(file, MAP_MIN_BYTES);
    }

    /**
     * Sections of at least this many bytes that may be mapped into memory (the landmark distances) are mapped
     * rather than read: loading does not touch them, searches read the pages they need, and their checksum is
     * checked in the background before a search first uses them.
     */
    static final long MAP_MIN_BYTES = 64L << 20;

    /** As {@link #read(Path)}, mapping sections from {@code mapMinBytes} bytes on (0: always; tests). */
    static Graph read(Path file, long mapMinBytes) {
        try (FileChannel ch = open(file)) {
            GraphFileReader r = new GraphFileReader(file, ch, mapMinBytes);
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
            return new GraphFileReader(file, ch, MAP_MIN_BYTES).readHeader();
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
        return GraphFileLayout.prefix(file);
    }
}
