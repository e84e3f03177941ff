package org.robustroute.graph.osm;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatCode;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.zip.Deflater;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.graph.DataException;
import org.robustroute.graph.Progress;

/**
 * A PBF blob's claimed decompressed size (raw_size), which osmosis allocates as one array before inflating, is
 * checked against {@code robustroute.limit.pbfBlobMb} before osmosis sees the file.
 */
class PbfBlobSizeTest {
    @TempDir
    Path dir;

    @Test
    void blobClaimingGigabytesIsRefusedNamingTheLimit() throws IOException {
        Path p = Files.write(dir.resolve("huge.osm.pbf"), pbf(Integer.MAX_VALUE));
        assertThatThrownBy(() -> OsmImporter.importFile(p, OsmImporterMalformedInputTest.SPEEDS, Progress.NONE))
                .isInstanceOf(DataException.class)
                .hasMessage("OSM file " + p + ": PBF block 1 at byte 45 claims 2048.0 MiB once decompressed, more"
                        + " than the limit of 32 MiB; if the file is right, raise the limit with"
                        + " -Drobustroute.limit.pbfBlobMb=N (for the robustroute launcher in ROBUSTROUTE_JAVA_OPTS)");
    }

    @Test
    void limitIsTheSystemPropertyWhenSet() throws IOException {
        Path p = Files.write(dir.resolve("two.osm.pbf"), pbf(2 << 20));
        assertThatCode(() -> PbfStructure.check(p)).doesNotThrowAnyException();
        System.setProperty("robustroute.limit.pbfBlobMb", "1");
        try {
            assertThatThrownBy(() -> PbfStructure.check(p)).isInstanceOf(DataException.class)
                    .hasMessageStartingWith("OSM file " + p + ": PBF block 1 at byte 45 claims 2.0 MiB once"
                            + " decompressed, more than the limit of 1 MiB;");
        } finally {
            System.clearProperty("robustroute.limit.pbfBlobMb");
        }
    }

    @Test
    void negativeClaimedSizeIsRefusedAsDamage() throws IOException {
        Path p = Files.write(dir.resolve("negative.osm.pbf"), pbf(-5));
        assertThatThrownBy(() -> PbfStructure.check(p)).isInstanceOf(DataException.class)
                .hasMessage("OSM file " + p + " is damaged: PBF block 1 at byte 45: its blob claims a negative"
                        + " decompressed size (-5 bytes); download or export it again.");
    }

    @Test
    void blobWithoutAClaimedSizeIsLeftToTheDecoder() throws IOException {
        // a raw (uncompressed) blob needs no raw_size; the frame is fine, so the check passes it
        ByteArrayOutputStream blob = new ByteArrayOutputStream();
        bytesField(blob, 1, "whatever".getBytes(StandardCharsets.US_ASCII));
        Path p = Files.write(dir.resolve("raw.osm.pbf"), block("OSMHeader", blob.toByteArray()));
        assertThatCode(() -> PbfStructure.check(p)).doesNotThrowAnyException();
        assertThat(Files.size(p)).isPositive();
    }

    /**
     * @return a PBF file of two blocks: a valid header block (required feature OsmSchema-V0.6, its true size), then
     *     a data block whose zlib blob claims {@code rawSize} bytes
     */
    private static byte[] pbf(int rawSize) throws IOException {
        ByteArrayOutputStream header = new ByteArrayOutputStream();
        bytesField(header, 4, "OsmSchema-V0.6".getBytes(StandardCharsets.US_ASCII));
        byte[] first = block("OSMHeader", zlibBlob(header.toByteArray(), header.size()));
        byte[] second = block("OSMData", zlibBlob(new byte[16], rawSize));
        assertThat(first).hasSize(45);
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        out.write(first);
        out.write(second);
        return out.toByteArray();
    }

    private static byte[] zlibBlob(byte[] content, int rawSize) {
        Deflater d = new Deflater();
        d.setInput(content);
        d.finish();
        byte[] buf = new byte[256];
        int n = d.deflate(buf);
        d.end();
        ByteArrayOutputStream blob = new ByteArrayOutputStream();
        varint(blob, 2 << 3);
        varint(blob, rawSize);
        bytesField(blob, 3, java.util.Arrays.copyOf(buf, n));
        return blob.toByteArray();
    }

    private static byte[] block(String type, byte[] blob) throws IOException {
        ByteArrayOutputStream header = new ByteArrayOutputStream();
        bytesField(header, 1, type.getBytes(StandardCharsets.US_ASCII));
        varint(header, 3 << 3);
        varint(header, blob.length);
        byte[] h = header.toByteArray();
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        out.write(new byte[] {0, 0, (byte) (h.length >> 8), (byte) h.length});
        out.write(h);
        out.write(blob);
        return out.toByteArray();
    }

    private static void bytesField(ByteArrayOutputStream out, int field, byte[] b) {
        varint(out, field << 3 | 2);
        varint(out, b.length);
        out.write(b, 0, b.length);
    }

    /** Writes a protobuf varint; a negative int32 is sign-extended to ten bytes, as protobuf encodes it. */
    private static void varint(ByteArrayOutputStream out, long v) {
        while ((v & ~0x7FL) != 0) {
            out.write((int) (v & 0x7F) | 0x80);
            v >>>= 7;
        }
        out.write((int) v);
    }
}
