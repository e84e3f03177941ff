package org.robustroute.graph.osm;

import static org.assertj.core.api.Assertions.assertThat;

import crosby.binary.file.BlockOutputStream;
import crosby.binary.osmosis.OsmosisSerializer;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Random;
import java.util.logging.Level;
import java.util.logging.Logger;
import java.util.zip.GZIPOutputStream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.openstreetmap.osmosis.xml.common.CompressionMethod;
import org.openstreetmap.osmosis.xml.v0_6.XmlReader;
import org.robustroute.graph.DataException;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Progress;
import org.robustroute.graph.RoadSpeeds;

/**
 * Damaged files (seeded random byte flips, cuts and insertions) give either a graph or a {@link DataException}:
 * never any other exception, which the command line would show as a stack trace.
 */
class OsmFuzzTest {
    static final RoadSpeeds SPEEDS = RoadConfig.load();
    /** The serializer warns once per block that the hand-written fixtures carry no timestamps; kept referenced. */
    static final Logger SERIALIZER_LOG = Logger.getLogger("crosby.binary.osmosis.OsmosisSerializer");

    static {
        SERIALIZER_LOG.setLevel(Level.SEVERE);
    }

    @TempDir
    Path dir;

    static Path fixture(String name) {
        return Path.of(System.getProperty("robustroute.root"), "testdata", "osm", name);
    }

    /** Writes the fixture as PBF with osmosis' own serializer. */
    Path asPbf(String fixture) throws IOException {
        Path out = dir.resolve(fixture + ".pbf");
        try (OutputStream os = Files.newOutputStream(out)) {
            OsmosisSerializer ser = new OsmosisSerializer(new BlockOutputStream(os));
            ser.setUseDense(true);
            XmlReader reader = new XmlReader(fixture(fixture).toFile(), false, CompressionMethod.None);
            reader.setSink(ser);
            reader.run();
        }
        return out;
    }

    @Test
    void pbfWrittenByOsmosisGivesTheSameGraphAsTheXml() throws IOException {
        for (String f : new String[] {"junction-split.osm", "roundabout.osm", "attributes.osm", "islands.osm"}) {
            Graph fromPbf = OsmImporter.importFile(asPbf(f), SPEEDS, Progress.NONE).graph();
            Graph fromXml = OsmImporter.importFile(fixture(f), SPEEDS, Progress.NONE).graph();
            GraphAssertions.assertSameGraph(fromPbf, fromXml);
        }
    }

    @Test
    void damagedXmlGzipAndPbfGiveAGraphOrADataException() throws IOException {
        byte[] xml = Files.readAllBytes(fixture("attributes.osm"));
        ByteArrayOutputStream bos = new ByteArrayOutputStream();
        try (OutputStream gz = new GZIPOutputStream(bos)) {
            gz.write(xml);
        }
        byte[][] originals = {xml, bos.toByteArray(), Files.readAllBytes(asPbf("attributes.osm")),
            Files.readAllBytes(fixture("junction-split.osm.bz2"))};
        String[] names = {"f.osm", "f.osm.gz", "f.osm.pbf", "f.osm.bz2"};
        Random rnd = new Random(7);
        int graphs = 0;
        int refused = 0;
        for (int round = 0; round < 400; round++) {
            int which = round % originals.length;
            byte[] b = damage(originals[which], rnd);
            Path p = Files.write(dir.resolve(round + "-" + names[which]), b);
            try {
                Graph g = OsmImporter.importFile(p, SPEEDS, Progress.NONE).graph();
                assertThat(g.edgeCount()).isPositive();
                graphs++;
            } catch (DataException e) {
                assertThat(e.getMessage()).as("round %d", round).contains(p.toString());
                refused++;
            } catch (RuntimeException | Error e) {
                throw new AssertionError("round " + round + " (" + names[which] + ") threw " + e, e);
            }
        }
        assertThat(refused).as("most damage is noticed").isGreaterThan(100);
        assertThat(graphs + refused).isEqualTo(400);
    }

    static byte[] damage(byte[] original, Random rnd) {
        byte[] b = original.clone();
        switch (rnd.nextInt(3)) {
            case 0:
                for (int i = 0, n = 1 + rnd.nextInt(8); i < n; i++) {
                    b[rnd.nextInt(b.length)] ^= (byte) (1 + rnd.nextInt(255));
                }
                return b;
            case 1:
                return java.util.Arrays.copyOf(b, rnd.nextInt(b.length));
            default:
                int at = rnd.nextInt(b.length);
                byte[] junk = new byte[1 + rnd.nextInt(16)];
                rnd.nextBytes(junk);
                byte[] r = new byte[b.length + junk.length];
                System.arraycopy(b, 0, r, 0, at);
                System.arraycopy(junk, 0, r, at, junk.length);
                System.arraycopy(b, at, r, at + junk.length, b.length - at);
                return r;
        }
    }
}
