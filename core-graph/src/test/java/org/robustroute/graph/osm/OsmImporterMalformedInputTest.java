package org.robustroute.graph.osm;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.zip.GZIPOutputStream;
import org.assertj.core.api.AbstractThrowableAssert;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.graph.DataException;
import org.robustroute.graph.Progress;
import org.robustroute.graph.RoadSpeeds;

/** Every kind of broken input gives a DataException naming the file and what to do, never a graph. */
class OsmImporterMalformedInputTest {
    static final RoadSpeeds SPEEDS = RoadConfig.load();
    static final String HEADER = "<?xml version=\"1.0\"?>\n<osm version=\"0.6\">\n";

    @TempDir
    Path dir;

    static Path fixture(String name) {
        return Path.of(System.getProperty("robustroute.root"), "testdata", "osm", name);
    }

    static Path realData(String name) {
        Path p = Path.of(System.getProperty("robustroute.root"), "..", "shared", "data", name).normalize();
        assertThat(p).as("real data file (see PROVENANCE.md)").exists();
        return p;
    }

    static AbstractThrowableAssert<?, ? extends Throwable> assertImportFails(Path p) {
        return assertThatThrownBy(() -> OsmImporter.importFile(p, SPEEDS, Progress.NONE))
                .isInstanceOf(DataException.class)
                .hasMessageContaining(p.toString());
    }

    static byte[] gzip(byte[] data) throws IOException {
        ByteArrayOutputStream bos = new ByteArrayOutputStream();
        try (OutputStream gz = new GZIPOutputStream(bos)) {
            gz.write(data);
        }
        return bos.toByteArray();
    }

    @Test
    void missingFileIsRefusedWithWhatToGive() {
        assertImportFails(dir.resolve("nothere.osm.pbf"))
                .hasMessageContaining("does not exist")
                .hasMessageContaining("give an OpenStreetMap extract as .osm, .osm.gz, .osm.bz2 or .pbf");
    }

    @Test
    void directoryIsRefused() {
        assertImportFails(dir).hasMessageContaining("is not a regular file");
    }

    @Test
    void emptyFileIsRefused() throws IOException {
        assertImportFails(Files.createFile(dir.resolve("empty.osm.pbf")))
                .hasMessageContaining("is empty (0 bytes)")
                .hasMessageContaining("not downloaded or copied completely");
    }

    @Test
    void pngImageIsNotOsm() throws IOException {
        Path p = Files.write(dir.resolve("map.osm"), new byte[] {(byte) 0x89, 'P', 'N', 'G', 13, 10, 26, 10, 0, 0});
        assertImportFails(p)
                .hasMessageContaining("is not OpenStreetMap data: it starts with the PNG signature (it is an image)");
    }

    @Test
    void plainTextIsNotOsm() throws IOException {
        Path p = Files.writeString(dir.resolve("notes.osm"), "hello world, this is not a map\n");
        assertImportFails(p)
                .hasMessageContaining("is not OpenStreetMap data: it starts with the text 'hello world, this is not"
                        + " a map'");
    }

    @Test
    void zipArchiveIsRefusedWithAdviceToUnpack() throws IOException {
        Path p = Files.write(dir.resolve("area.pbf"), new byte[] {'P', 'K', 3, 4, 20, 0, 0, 0});
        assertImportFails(p).hasMessageContaining("it is a zip archive; unzip it");
    }

    @Test
    void xmlThatIsNotOsmIsRefused() throws IOException {
        Path p = Files.writeString(dir.resolve("page.osm"), "<html><body>Not found</body></html>\n");
        assertImportFails(p).hasMessageContaining("is XML but not OSM XML (its root element is not <osm>)");
    }

    @Test
    void gzipOfPlainTextNamesLineAndColumn() throws IOException {
        Path p = Files.write(dir.resolve("text.osm.gz"), gzip("just text\n".getBytes(StandardCharsets.UTF_8)));
        assertImportFails(p).hasMessageContaining("is not well-formed gzip-compressed OSM XML: line 1, column 1:"
                + " Content is not allowed in prolog;");
    }

    @Test
    void truncatedGzipOfTheRealExtractIsReportedAsCutShort() throws IOException {
        byte[] whole = Files.readAllBytes(realData("north-bayreuth.osm.gz"));
        Path p = Files.write(dir.resolve("cut.osm.gz"), Arrays.copyOf(whole, whole.length / 2));
        assertImportFails(p)
                .hasMessageContaining("ends too early or is corrupt (gzip-compressed OSM XML: Unexpected end of ZLIB"
                        + " input stream)")
                .hasMessageContaining("download or export it again");
    }

    @Test
    void truncatedGzipOfASmallFixtureIsReportedAsCutShort() throws IOException {
        byte[] whole = gzip(Files.readAllBytes(fixture("junction-split.osm")));
        Path p = Files.write(dir.resolve("cut.osm.gz"), Arrays.copyOf(whole, whole.length / 2));
        assertImportFails(p).hasMessageContaining("ends too early or is corrupt");
    }

    @Test
    void truncatedBzip2IsRefused() throws IOException {
        byte[] whole = Files.readAllBytes(fixture("junction-split.osm.bz2"));
        Path p = Files.write(dir.resolve("cut.osm.bz2"), Arrays.copyOf(whole, whole.length / 2));
        assertImportFails(p)
                .hasMessageContaining("bzip2-compressed OSM XML")
                .hasMessageContaining("download or export it again");
    }

    @Test
    void mismatchedTagsNameLineAndColumn() throws IOException {
        Path p = Files.writeString(dir.resolve("garbage.osm"), HEADER
                + "  <node id=\"1\" version=\"1\" lat=\"50\" lon=\"11\">\n  <way id=\"2\" version=\"1\"></node>\n"
                + "</osm>\n");
        assertImportFails(p).hasMessageContaining("is not well-formed OSM XML: line 4, column 29: The element type"
                + " \"way\" must be terminated by the matching end-tag \"</way>\"");
    }

    @Test
    void xmlCutShortNamesWhereItEnds() throws IOException {
        Path p = Files.writeString(dir.resolve("cut.osm"),
                HEADER + "  <node id=\"1\" version=\"1\" lat=\"50\" lon=\"11\"/>\n");
        assertImportFails(p).hasMessageContaining("is not well-formed OSM XML: line 4, column 1: XML document"
                + " structures must start and end within the same entity");
    }

    @Test
    void unreadableCoordinateNamesNodeAndPosition() throws IOException {
        Path p = Files.writeString(dir.resolve("badlat.osm"), HEADER
                + "  <node id=\"1\" version=\"1\" lat=\"fifty\" lon=\"11\"/>\n</osm>\n");
        assertImportFails(p).hasMessageContaining("(near line 3, column 50): Node 1: cannot parse the lat attribute"
                + " as a numeric value");
    }

    @Test
    void elementWithoutVersionSaysWhatToAdd() throws IOException {
        Path p = Files.writeString(dir.resolve("draft.osm"), HEADER
                + "  <node id=\"-1\" lat=\"50\" lon=\"11\"/>\n</osm>\n");
        assertImportFails(p).hasMessageContaining("is not valid OSM 0.6 XML (near line 3")
                .hasMessageContaining("add version=\"1\"");
    }

    @Test
    void osmWithoutRoadsIsRefused() throws IOException {
        Path p = Files.writeString(dir.resolve("noroads.osm"), HEADER
                + "  <node id=\"1\" version=\"1\" lat=\"50\" lon=\"11\"/>\n"
                + "  <node id=\"2\" version=\"1\" lat=\"50\" lon=\"11.001\"/>\n"
                + "  <way id=\"3\" version=\"1\"><nd ref=\"1\"/><nd ref=\"2\"/>"
                + "<tag k=\"highway\" v=\"footway\"/></way>\n"
                + "</osm>\n");
        assertImportFails(p).hasMessageContaining("holds 1 ways but no road a vehicle may drive");
    }

    @Test
    void osmWithNothingInItIsRefused() throws IOException {
        Path p = Files.writeString(dir.resolve("nothing.osm"), HEADER + "</osm>\n");
        assertImportFails(p).hasMessageContaining("holds no OSM nodes or ways");
    }

    @Test
    void truncatedPbfIsRefusedNotReadAsASmallerNetwork() throws IOException {
        byte[] pbf = Files.readAllBytes(realData("north-bayreuth.osm.pbf"));
        Path p = Files.write(dir.resolve("cut.osm.pbf"), Arrays.copyOf(pbf, pbf.length / 2));
        assertImportFails(p).hasMessageContaining("is cut short: PBF block 7 starting at byte 346159 runs past the"
                + " end of the file (355782 bytes)");
    }

    @Test
    void corruptedPbfBlockIsRefused() throws IOException {
        byte[] pbf = Files.readAllBytes(realData("north-bayreuth.osm.pbf"));
        for (int i = 2000; i < 2100; i++) {
            pbf[i] ^= 0x5A;
        }
        Path p = Files.write(dir.resolve("flipped.osm.pbf"), pbf);
        assertImportFails(p).hasMessageContaining("cannot read OSM file")
                .hasMessageContaining("as OSM PBF")
                .hasMessageContaining("download or export it again");
    }

    @Test
    void nodesOffTheEarthAreLeftOutWithAWarningEach() throws IOException {
        Path p = Files.writeString(dir.resolve("offearth.osm"), HEADER
                + " <node id=\"1\" version=\"1\" lat=\"50.0\" lon=\"11.5\"/>\n"
                + " <node id=\"2\" version=\"1\" lat=\"50.001\" lon=\"11.5\"/>\n"
                + " <node id=\"3\" version=\"1\" lat=\"999\" lon=\"11.5\"/>\n"
                + " <node id=\"4\" version=\"1\" lat=\"50.0\" lon=\"500\"/>\n"
                + " <node id=\"5\" version=\"1\" lat=\"NaN\" lon=\"11.5\"/>\n"
                + " <node id=\"6\" version=\"1\" lat=\"50.002\" lon=\"11.5\"/>\n"
                + " <way id=\"10\" version=\"1\"><nd ref=\"1\"/><nd ref=\"2\"/><nd ref=\"6\"/>"
                + "<tag k=\"highway\" v=\"residential\"/></way>\n"
                + " <way id=\"11\" version=\"1\"><nd ref=\"2\"/><nd ref=\"3\"/><nd ref=\"4\"/><nd ref=\"5\"/>"
                + "<nd ref=\"6\"/><tag k=\"highway\" v=\"residential\"/></way>\n</osm>\n");
        ImportReport r = OsmImporter.importFile(p, SPEEDS, Progress.NONE).report();
        assertThat(r.warnings()).contains(
                "node 3 has latitude 999.0, longitude 11.5, not a position on earth (latitude -90 .. 90, longitude"
                        + " -180 .. 180); it is left out",
                "node 4 has latitude 50.0, longitude 500.0, not a position on earth (latitude -90 .. 90, longitude"
                        + " -180 .. 180); it is left out",
                "way 11 refers to node 5, whose coordinates are unusable; the way is split there and kept where its"
                        + " nodes are known");
        assertThat(r.warningCount()).isEqualTo(6);
    }

    @Test
    void waysWithoutAnyOfTheirNodesAreRefusedAsACutExtract() throws IOException {
        Path p = Files.writeString(dir.resolve("nonodes.osm"), HEADER
                + " <way id=\"10\" version=\"1\"><nd ref=\"1\"/><nd ref=\"2\"/>"
                + "<tag k=\"highway\" v=\"residential\"/></way>\n"
                + " <way id=\"11\" version=\"1\"><nd ref=\"3\"/><nd ref=\"4\"/>"
                + "<tag k=\"highway\" v=\"primary\"/></way>\n</osm>\n");
        assertImportFails(p).hasMessageContaining("holds 2 road ways, but 4 of their node references point to nodes"
                + " that are missing from the file or have unusable coordinates, and no stretch of two usable nodes"
                + " is left; the extract was probably cut without the nodes of its ways");
    }

    @Test
    void tagWithoutKeyIsIgnoredWithAWarning() throws IOException {
        Path p = Files.writeString(dir.resolve("nokey.osm"), HEADER
                + " <node id=\"1\" version=\"1\" lat=\"50.0\" lon=\"11.5\"/>\n"
                + " <node id=\"2\" version=\"1\" lat=\"50.001\" lon=\"11.5\"/>\n"
                + " <way id=\"10\" version=\"1\"><nd ref=\"1\"/><nd ref=\"2\"/><tag v=\"yes\"/>"
                + "<tag k=\"highway\" v=\"residential\"/></way>\n</osm>\n");
        ImportResult r = OsmImporter.importFile(p, SPEEDS, Progress.NONE);
        assertThat(r.graph().edgeCount()).isEqualTo(2);
        assertThat(r.report().warnings()).containsExactly("way 10: a tag without its k or v attribute is ignored");
    }

    @Test
    void wayWithMoreNodesThanTheLimitIsRefusedNamingTheLimit() throws IOException {
        Path p = Files.writeString(dir.resolve("longway.osm"), HEADER
                + " <way id=\"10\" version=\"1\">\n  <nd ref=\"1\"/><nd ref=\"2\"/><nd ref=\"3\"/><nd ref=\"4\"/>"
                + "\n </way>\n</osm>\n");
        System.setProperty("robustroute.limit.osmWayNodes", "3");
        try {
            assertImportFails(p).hasMessage("OSM file " + p + ": the way at line 4 has too many nodes, more than the"
                    + " limit of 3; if the file is right, raise the limit with -Drobustroute.limit.osmWayNodes=N (for"
                    + " the robustroute launcher in ROBUSTROUTE_JAVA_OPTS)");
        } finally {
            System.clearProperty("robustroute.limit.osmWayNodes");
        }
    }

    @Test
    void externalDtdIsNotFetched() throws IOException {
        // were the DTD read, its garbage would fail the parse; a URL there would be fetched (server-side request)
        Path dtd = Files.writeString(dir.resolve("osm.dtd"), "<!ENTITY % this is not a DTD");
        Path p = Files.writeString(dir.resolve("doctype.osm"), "<?xml version=\"1.0\"?>\n<!DOCTYPE osm SYSTEM \""
                + dtd.toUri() + "\">\n<osm version=\"0.6\">\n"
                + " <node id=\"1\" version=\"1\" lat=\"50.0\" lon=\"11.5\"/>\n"
                + " <node id=\"2\" version=\"1\" lat=\"50.001\" lon=\"11.5\"/>\n"
                + " <way id=\"10\" version=\"1\"><nd ref=\"1\"/><nd ref=\"2\"/>"
                + "<tag k=\"highway\" v=\"residential\"/></way>\n</osm>\n");
        assertThat(OsmImporter.importFile(p, SPEEDS, Progress.NONE).graph().edgeCount()).isEqualTo(2);
    }
}
