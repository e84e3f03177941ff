package org.robustroute.graph;

import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * The layout of a graph file ({@code .rrg}): magic, limits and the sections in file order. {@link GraphFile}
 * documents the format; {@link GraphFileWriter} and {@link GraphFileReader} both follow this one list, so a new
 * section is added here, in the writer's arrays and in the reader's graph construction.
 */
final class GraphFileLayout {
    static final byte[] MAGIC = "RRGRAPH1".getBytes(StandardCharsets.US_ASCII);
    /** Bytes of the fixed-size start of the header: magic, version, file length, header length. */
    static final int FIXED_PREFIX = 8 + 4 + 8 + 4;
    /** Metadata is a few build parameters; a header claiming more than this is damaged. */
    static final int MAX_HEADER_BYTES = 64 << 20;
    /** Transfer buffer size; a multiple of 8 so that no element straddles two chunks. */
    static final int CHUNK = 1 << 20;
    static final String REBUILD = "rebuild it with robustroute import";

    private GraphFileLayout() {
    }

    /**
     * One array of the graph.
     *
     * @param name  the section name written before its elements (ASCII)
     * @param type  element type: B byte, I int, J long, F float, D double
     * @param count the number of elements the header counts give it
     */
    record Section(String name, char type, long count) {
        long dataBytes() {
            return count * elementSize(type);
        }

        long totalBytes() {
            return 1 + name.length() + 1 + 8 + dataBytes() + 4;
        }
    }

    /**
     * Sizes of the road-rule sections, written in the header after the name counts (since format version 3).
     *
     * @param rules       rules in the rule table, the empty rule 0 included
     * @param items       rule items over all rules
     * @param strings     strings of the rule table (tags, barrier and restriction types)
     * @param stringBytes UTF-8 bytes of those strings
     * @param turnCopies  turn-state copies of junctions
     */
    record RuleSizes(int rules, int items, int strings, int stringBytes, int turnCopies) {
        boolean anyNegative() {
            return rules < 1 || items < 0 || strings < 0 || stringBytes < 0 || turnCopies < 0;
        }
    }

    /**
     * The implicit terrain grid's shape, written in the header after the rule sizes (since format version 4); all
     * zero for a graph without one.
     *
     * @param nx         columns
     * @param ny         rows
     * @param neighbours 8 or 16 (0 without a grid)
     * @param minLon     longitude of column 0, degrees
     * @param minLat     latitude of row 0, degrees
     * @param spacingM   grid spacing, metres
     * @param kx         metres per degree of longitude of the grid's frame
     * @param ky         metres per degree of latitude
     */
    record GridShape(int nx, int ny, int neighbours, double minLon, double minLat, double spacingM, double kx,
                     double ky) {
        static final GridShape NONE = new GridShape(0, 0, 0, 0, 0, 0, 0, 0);

        static GridShape of(TerrainCells c) {
            return c == null ? NONE : new GridShape(c.nx, c.ny, c.neighbours, c.minLon, c.minLat, c.spacingM, c.kx,
                    c.ky);
        }

        long cells() {
            return (long) nx * ny;
        }

        int forward() {
            return neighbours / 2;
        }
    }

    /** Metadata key of the number of landmarks (absent: none); their sections are empty then. */
    static final String LANDMARK_COUNT = "landmarks.count";
    /** Metadata keys of the lower-bound speeds the landmark distances were computed on, km/h. */
    static final String LANDMARK_ROAD_KMH = "landmarks.road_kmh";
    static final String LANDMARK_OFFROAD_KMH = "landmarks.offroad_kmh";
    static final String LANDMARK_CLASS_KMH = "landmarks.class_kmh";
    static final String LANDMARK_LAND_KMH = "landmarks.land_class_kmh";

    /**
     * The arrays of the graph in file order, with the element count each must have.
     *
     * @param r         sizes of the road-rule sections
     * @param n         explicit nodes (the grid's cells are nodes after them)
     * @param m         explicit edges
     * @param grid      the implicit terrain grid's shape
     * @param landmarks number of ALT landmarks (0 for none): node ids, then node-major distances to and from each
     *                  node id, the grid's cells included
     */
    static List<Section> sections(int n, int m, int geom, int names, int nameBytes, RuleSizes r, GridShape grid,
                                  int landmarks) {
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
        // road rules: a rule id per edge into the rule table, and the junction copies of turn restrictions
        s.add(new Section("edgeRule", 'I', m));
        s.add(new Section("ruleStart", 'I', r.rules() + 1L));
        s.add(new Section("ruleType", 'B', r.items()));
        s.add(new Section("ruleKey", 'I', r.items()));
        s.add(new Section("ruleValue", 'F', r.items()));
        s.add(new Section("ruleCond", 'B', r.items()));
        s.add(new Section("ruleCondValue", 'F', r.items()));
        s.add(new Section("ruleRef", 'J', r.items()));
        s.add(new Section("ruleStringOffsets", 'I', r.strings() + 1L));
        s.add(new Section("ruleStringBytes", 'B', r.stringBytes()));
        s.add(new Section("turnNode", 'I', r.turnCopies()));
        s.add(new Section("turnBase", 'I', r.turnCopies()));
        // the implicit terrain grid (since version 4): per cell, then per cell and forward direction
        long cells = grid.cells();
        s.add(new Section("cellHeight", 'F', cells));
        s.add(new Section("cellPresent", 'J', (cells + 63) / 64));
        s.add(new Section("cellAccepted", 'B', cells));
        s.add(new Section("cellWater", 'B', cells));
        s.add(new Section("cellClass", 'B', cells * grid.forward()));
        s.add(new Section("cellCross", 'F', cells * grid.forward()));
        s.add(new Section("landmarkNodes", 'I', landmarks));
        s.add(new Section("landmarkDistances", 'I', 2L * landmarks * (n + cells)));
        return s;
    }

    static int elementSize(char type) {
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

    /** @return the start of every message about the file */
    static String prefix(Path file) {
        return "graph file " + file + ": ";
    }
}
