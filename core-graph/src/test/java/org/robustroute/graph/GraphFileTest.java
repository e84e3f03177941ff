package org.robustroute.graph;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermission;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.Arrays;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.graph.index.RandomGraphs;

class GraphFileTest {
    @TempDir
    Path dir;

    private static final List<String> SECTIONS = List.of("nodeLat", "nodeLon", "nodeElevation", "nodeKind",
            "firstEdge", "edgeSource", "edgeTarget", "edgeLength", "edgeKind", "roadClass", "surface", "speed",
            "grade", "crossSlope", "landClass", "flags", "wayId", "nameId", "geomStart", "geomLat", "geomLon",
            "firstInEdge", "inEdges", "nameOffsets", "nameBytes");

    static void assertSameGraph(Graph a, Graph b) {
        assertThat(b.rules).as("rule table").isEqualTo(a.rules);
        assertThat(b.ruleId).as("rule ids").isEqualTo(a.ruleId);
        assertThat(b.turnNodes).isEqualTo(a.turnNodes);
        assertThat(b.turnBase).isEqualTo(a.turnBase);
        assertThat(b.lat).isEqualTo(a.lat);
        assertThat(b.lon).isEqualTo(a.lon);
        assertThat(Arrays.equals(b.elevation, a.elevation)).as("elevation incl. NaN").isTrue();
        assertThat(b.nodeKind).isEqualTo(a.nodeKind);
        assertThat(b.firstEdge).isEqualTo(a.firstEdge);
        assertThat(b.edgeSource).isEqualTo(a.edgeSource);
        assertThat(b.edgeTarget).isEqualTo(a.edgeTarget);
        assertThat(Arrays.equals(b.edgeLength, a.edgeLength)).isTrue();
        assertThat(b.edgeKind).isEqualTo(a.edgeKind);
        assertThat(b.roadClass).isEqualTo(a.roadClass);
        assertThat(b.surface).isEqualTo(a.surface);
        assertThat(Arrays.equals(b.speed, a.speed)).as("speed incl. NaN").isTrue();
        assertThat(Arrays.equals(b.grade, a.grade)).as("grade incl. NaN").isTrue();
        assertThat(Arrays.equals(b.crossSlope, a.crossSlope)).as("cross-slope incl. NaN").isTrue();
        assertThat(b.landClass).isEqualTo(a.landClass);
        assertThat(b.flags).isEqualTo(a.flags);
        assertThat(b.wayId).isEqualTo(a.wayId);
        assertThat(b.nameId).isEqualTo(a.nameId);
        assertThat(b.names).isEqualTo(a.names);
        assertThat(b.geomStart).isEqualTo(a.geomStart);
        assertThat(Arrays.equals(b.geomLat, a.geomLat)).isTrue();
        assertThat(Arrays.equals(b.geomLon, a.geomLon)).isTrue();
        assertThat(b.firstInEdge).isEqualTo(a.firstInEdge);
        assertThat(b.inEdges).isEqualTo(a.inEdges);
        assertThat(b.metadata()).containsExactlyEntriesOf(a.metadata());
        assertThat(b.bounds()).isEqualTo(a.bounds());
    }

    private Path written(Graph g) {
        Path f = dir.resolve("g.rrg");
        GraphFile.write(g, f);
        return f;
    }

    private static Graph small() {
        return RandomGraphs.random(7, 12, 2);
    }

    /** Three nodes, three edges, one with inner points and a name: the smallest file with every section filled. */
    private static Graph tiny() {
        GraphBuilder b = new GraphBuilder();
        b.addNode(49.96, 11.57, 350f, NodeKind.ROAD);
        b.addNode(49.97, 11.58, Float.NaN, NodeKind.ROAD);
        b.addNode(49.98, 11.56, 360f, NodeKind.TERRAIN);
        EdgeAttributes a = new EdgeAttributes();
        a.name = "Straße";
        a.osmWayId = 7;
        b.addEdge(0, 1, a, new double[]{49.965, 11.571, 49.966, 11.575});
        a.reset();
        b.addEdge(1, 2, a, null);
        a.kind = EdgeKind.TERRAIN;
        b.addEdge(2, 0, a, null);
        return b.putMetadata("source.sha256", "abc").build();
    }

    private Path withBytes(byte[] bytes) throws IOException {
        Path f = dir.resolve("x.rrg");
        Files.write(f, bytes);
        return f;
    }

    /** @return the offset of the first data byte of the named section */
    static int dataOffset(byte[] file, String section) {
        byte[] name = section.getBytes(StandardCharsets.US_ASCII);
        for (int i = 0; i + name.length < file.length; i++) {
            if ((file[i] & 0xFF) == name.length && Arrays.equals(file, i + 1, i + 1 + name.length, name, 0,
                    name.length)) {
                return i + 1 + name.length + 1 + 8;
            }
        }
        throw new AssertionError("section " + section + " not found");
    }

    @Test
    void roundTripKeepsEveryArrayAndMetadataOfRandomGraphs() {
        for (long seed = 1; seed <= 20; seed++) {
            Graph g = RandomGraphs.random(seed, 1 + (int) (seed * 37 % 400), 1 + seed % 3);
            Graph back = GraphFile.read(written(g));
            assertSameGraph(g, back);
        }
    }

    @Test
    void roundTripOfLargeGraphSpansSeveralTransferChunks() {
        // 140k nodes: the double arrays are 1.1 MB, more than one 1 MiB transfer buffer
        Graph g = RandomGraphs.random(99, 140_000, 1);
        assertSameGraph(g, GraphFile.read(written(g)));
    }

    @Test
    void roundTripOfEmptyGraph() {
        Graph g = new GraphBuilder().putMetadata("empty", "yes").build();
        Graph back = GraphFile.read(written(g));
        assertThat(back.nodeCount()).isZero();
        assertThat(back.edgeCount()).isZero();
        assertSameGraph(g, back);
    }

    @Test
    void roundTripKeepsNullMetadataValue() {
        GraphBuilder b = RandomGraphs.builder(3, 10, 1);
        b.putMetadata("dem", null);
        Graph g = b.build();
        assertThat(GraphFile.read(written(g)).metadata()).containsEntry("dem", null);
    }

    @Test
    void headerGivesCountsBoundsAndMetadataWithoutLoading() {
        Graph g = RandomGraphs.random(5, 50, 2);
        Path f = written(g);
        GraphFile.Header h = GraphFile.readHeader(f);
        assertThat(h.formatVersion()).isEqualTo(GraphFile.FORMAT_VERSION);
        assertThat(h.nodeCount()).isEqualTo(50);
        assertThat(h.edgeCount()).isEqualTo(g.edgeCount());
        assertThat(h.nameCount()).isEqualTo(g.names.length);
        assertThat(h.geometryPointCount()).isEqualTo(g.geomLat.length);
        assertThat(h.bounds()).isEqualTo(g.bounds());
        assertThat(h.metadata()).containsExactlyEntriesOf(g.metadata());
        assertThat(h.fileBytes()).isEqualTo(f.toFile().length());
    }

    @Test
    void emptyFileIsRefused() throws IOException {
        Path f = withBytes(new byte[0]);
        assertThatThrownBy(() -> GraphFile.read(f)).isInstanceOf(DataException.class)
                .hasMessage("graph file " + f + ": file is empty (0 bytes), not a graph file; "
                        + "rebuild it with robustroute import");
    }

    @Test
    void wrongMagicIsRefused() throws IOException {
        Path f = withBytes("<?xml version='1.0'?><osm></osm>".getBytes(StandardCharsets.UTF_8));
        assertThatThrownBy(() -> GraphFile.read(f)).isInstanceOf(DataException.class)
                .hasMessage("graph file " + f + ": not a RobustRoute graph file (wrong magic): it is XML (an OSM"
                        + " XML extract goes to 'robustroute import --osm')");
        Path shortOther = withBytes(new byte[]{'P', 'K'});
        assertThatThrownBy(() -> GraphFile.read(shortOther))
                .hasMessage("graph file " + shortOther + ": not a RobustRoute graph file (wrong magic): it is a zip"
                        + " archive (an SRTM .hgt.zip tile belongs to --dem)");
        Path unknown = withBytes(new byte[]{1, 2, 3, 4, 5, 6, 7, 8, 9});
        assertThatThrownBy(() -> GraphFile.read(unknown))
                .hasMessage("graph file " + unknown + ": not a RobustRoute graph file (wrong magic); build a graph"
                        + " with robustroute import --osm FILE --out GRAPH.rrg");
    }

    @Test
    void wrongVersionIsRefusedWithBothVersions() throws IOException {
        byte[] bytes = Files.readAllBytes(written(small()));
        ByteBuffer.wrap(bytes).order(ByteOrder.LITTLE_ENDIAN).putInt(8, 2);
        Path f = withBytes(bytes);
        assertThatThrownBy(() -> GraphFile.read(f)).isInstanceOf(DataException.class)
                .hasMessage("graph file " + f + ": unexpected format version 2, expected "
                        + GraphFile.FORMAT_VERSION + "; rebuild it with robustroute import");
    }

    @Test
    void truncationAtEveryOffsetIsRefusedAsTruncated() throws IOException {
        byte[] bytes = Files.readAllBytes(written(tiny()));
        for (int len = 1; len < bytes.length; len++) {
            Path f = withBytes(Arrays.copyOf(bytes, len));
            String expected = len < 24 ? " inside its header" : ", expected " + bytes.length;
            assertThatThrownBy(() -> GraphFile.read(f)).as("cut at %d", len).isInstanceOf(DataException.class)
                    .hasMessage("graph file " + f + ": file ends after " + len + " bytes" + expected
                            + " (truncated); rebuild it with robustroute import");
        }
    }

    @Test
    void dataAfterTheEndIsRefused() throws IOException {
        byte[] bytes = Files.readAllBytes(written(small()));
        Path f = withBytes(Arrays.copyOf(bytes, bytes.length + 3));
        assertThatThrownBy(() -> GraphFile.read(f)).isInstanceOf(DataException.class)
                .hasMessageContaining("file has " + (bytes.length + 3) + " bytes, expected " + bytes.length);
    }

    @Test
    void edgeLengthThatIsNotAFiniteDistanceIsRefused() throws IOException {
        // a consistent file (checksums right) whose writer put a NaN, negative or infinite length: Jazzer's finding
        byte[] bytes = Files.readAllBytes(written(tiny()));
        for (double bad : new double[] {Double.NaN, -1, Double.POSITIVE_INFINITY}) {
            byte[] b = bytes.clone();
            java.nio.ByteBuffer.wrap(b).order(java.nio.ByteOrder.LITTLE_ENDIAN)
                    .putDouble(dataOffset(b, "edgeLength") + 8, bad);
            Path f = withBytes(GraphFileFuzzTest.withValidChecksums(b, false));
            assertThatThrownBy(() -> GraphFile.read(f)).as("length " + bad).isInstanceOf(DataException.class)
                    .hasMessage("graph file " + f + ": section 'edgeLength' holds " + bad + " at index 1, not a length"
                            + " in metres (finite, 0 or more) (file damaged); rebuild it with robustroute import");
        }
    }

    @Test
    void edgeListedUnderTheWrongNodeIsRefused() throws IOException {
        // consistent checksums, but the adjacency the routers walk disagrees with the edges' ends: Jazzer's finding
        Graph g = tiny();
        byte[] bytes = Files.readAllBytes(written(g));
        byte[] swapped = bytes.clone();
        java.nio.ByteBuffer in = java.nio.ByteBuffer.wrap(swapped).order(java.nio.ByteOrder.LITTLE_ENDIAN);
        int at = dataOffset(swapped, "inEdges");
        int first = in.getInt(at);
        in.putInt(at, in.getInt(at + 4)).putInt(at + 4, first);
        Path f = withBytes(GraphFileFuzzTest.withValidChecksums(swapped, false));
        assertThatThrownBy(() -> GraphFile.read(f)).isInstanceOf(DataException.class)
                .hasMessage("graph file " + f + ": section 'inEdges' lists edge 0 among the edges into node 0, but it"
                        + " ends at node 1 (file damaged); rebuild it with robustroute import");
        byte[] moved = bytes.clone();
        java.nio.ByteBuffer.wrap(moved).order(java.nio.ByteOrder.LITTLE_ENDIAN)
                .putInt(dataOffset(moved, "edgeSource") + 4, 0);
        Path h = withBytes(GraphFileFuzzTest.withValidChecksums(moved, false));
        assertThatThrownBy(() -> GraphFile.read(h)).isInstanceOf(DataException.class)
                .hasMessage("graph file " + h + ": section 'edgeSource' holds 0 at index 1, but section 'firstEdge'"
                        + " lists edge 1 among the edges from node 1 (file damaged); rebuild it with robustroute"
                        + " import");
    }

    @Test
    void flippedByteInEachSectionNamesThatSection() throws IOException {
        Graph g = tiny();
        assertThat(g.geomLat.length).as("fixture has geometry").isPositive();
        assertThat(g.names.length).as("fixture has names").isPositive();
        byte[] bytes = Files.readAllBytes(written(g));
        for (String section : SECTIONS) {
            byte[] damaged = bytes.clone();
            damaged[dataOffset(bytes, section)] ^= 0x10;
            Path f = withBytes(damaged);
            assertThatThrownBy(() -> GraphFile.read(f)).as(section).isInstanceOf(DataException.class)
                    .hasMessage("graph file " + f + ": section '" + section + "' fails its checksum (file damaged); "
                            + "rebuild it with robustroute import");
        }
    }

    @Test
    void flippedByteInHeaderMetadataFailsHeaderChecksum() throws IOException {
        byte[] bytes = Files.readAllBytes(written(tiny()));
        byte[] key = "source.sha256".getBytes(StandardCharsets.US_ASCII);
        int at = -1;
        for (int i = 0; i + key.length < bytes.length && at < 0; i++) {
            if (Arrays.equals(bytes, i, i + key.length, key, 0, key.length)) {
                at = i;
            }
        }
        bytes[at + 2] ^= 0x01;
        Path f = withBytes(bytes);
        assertThatThrownBy(() -> GraphFile.read(f)).isInstanceOf(DataException.class)
                .hasMessage("graph file " + f + ": header fails its checksum (file damaged); "
                        + "rebuild it with robustroute import");
    }

    @Test
    void everySingleFlippedByteIsRefused() throws IOException {
        byte[] bytes = Files.readAllBytes(written(tiny()));
        for (int i = 0; i < bytes.length; i++) {
            byte[] damaged = bytes.clone();
            damaged[i] ^= (byte) 0xFF;
            Path f = withBytes(damaged);
            assertThatThrownBy(() -> GraphFile.read(f)).as("flip at %d", i).isInstanceOf(DataException.class)
                    .hasMessageStartingWith("graph file " + f + ": ");
        }
    }

    @Test
    void missingFileIsNamed() {
        Path f = dir.resolve("nothere.rrg");
        assertThatThrownBy(() -> GraphFile.read(f)).isInstanceOf(DataException.class)
                .hasMessage("graph file " + f + ": does not exist; build it with robustroute import --osm FILE --out "
                        + f);
    }

    @Test
    void writeIntoMissingDirectoryFailsAndLeavesNothing() {
        Path f = dir.resolve("no/such/dir/g.rrg");
        assertThatThrownBy(() -> GraphFile.write(small(), f)).isInstanceOf(DataException.class)
                .hasMessageContaining("graph file " + f + ": cannot write it, directory")
                .hasMessageContaining("does not exist");
        assertThat(dir.resolve("no")).doesNotExist();
    }

    @Test
    void cancelledWriteLeavesNoTemporaryFileAndExistingFileUntouched() throws IOException {
        Path f = written(small());
        byte[] before = Files.readAllBytes(f);
        // nodeLat alone (8 bytes a node) takes more than one 1 MiB transfer chunk
        Graph other = RandomGraphs.random(8, 140_000, 0.2);
        Progress cancelLater = new Progress() {
            private long calls;

            @Override
            public void update(String stage, long done, long total) {
                calls++;
            }

            @Override
            public boolean isCancelled() {
                return calls > 3;
            }
        };
        assertThatThrownBy(() -> GraphFile.write(other, f, cancelLater))
                .isInstanceOf(Progress.CancelledException.class);
        assertThat(Files.readAllBytes(f)).isEqualTo(before);
        try (Stream<Path> s = Files.list(dir)) {
            assertThat(s.map(p -> p.getFileName().toString())).containsExactly("g.rrg");
        }
    }

    @Test
    void writeOntoDirectoryFailsAndLeavesNoTemporaryFile() throws IOException {
        Path target = Files.createDirectory(dir.resolve("taken.rrg"));
        Files.writeString(target.resolve("inside.txt"), "keep me");
        assertThatThrownBy(() -> GraphFile.write(small(), target)).isInstanceOf(DataException.class)
                .hasMessage("graph file " + target + ": cannot write it, a directory of that name exists");
        try (Stream<Path> s = Files.list(dir)) {
            assertThat(s.map(p -> p.getFileName().toString())).containsExactly("taken.rrg");
        }
        assertThat(target.resolve("inside.txt")).hasContent("keep me");
    }

    @Test
    void newFileIsReadableByOthersAndRewriteKeepsPermissions() throws IOException {
        Path f = written(small());
        assertThat(Files.getPosixFilePermissions(f)).contains(PosixFilePermission.OWNER_WRITE,
                PosixFilePermission.GROUP_READ, PosixFilePermission.OTHERS_READ);
        Files.setPosixFilePermissions(f, PosixFilePermissions.fromString("rw-rw----"));
        GraphFile.write(small(), f);
        assertThat(PosixFilePermissions.toString(Files.getPosixFilePermissions(f))).isEqualTo("rw-rw----");
    }

    @Test
    void rewriteReplacesExistingFile() {
        Path f = written(small());
        Graph g2 = RandomGraphs.random(11, 30, 2);
        GraphFile.write(g2, f);
        assertSameGraph(g2, GraphFile.read(f));
    }
}
