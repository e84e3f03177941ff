package org.robustroute.terrain;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.graph.DataException;

/** GeoTIFF output goes through the atomic writer: a failed write leaves the old file and nothing else. */
class GeoTiffWriterTest {
    @TempDir
    Path dir;

    private static GeoTiffWriter writer() {
        return new GeoTiffWriter(4, 3, GeoTiffWriter.SampleType.UINT8).georeference(4326, 11.5, 50.0, 0.001, 0.001);
    }

    @Test
    void missingDirectoryIsNamedBeforeAnyWork() {
        Path out = dir.resolve("nope").resolve("classes.tif");
        assertThatThrownBy(() -> writer().write(out, new double[12])).isInstanceOf(DataException.class)
                .hasMessage("GeoTIFF file " + out + ": cannot write it, directory " + dir.resolve("nope")
                        + " does not exist; create it first or choose another output path");
    }

    @Test
    void failingSourceLeavesTheOldFileAndNoTemporaryFile() throws IOException {
        Path out = dir.resolve("classes.tif");
        writer().write(out, new double[] {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12});
        byte[] before = Files.readAllBytes(out);
        assertThatThrownBy(() -> writer().write(out, (x0, y0, w, h, buf) -> {
            throw new IllegalStateException("source failed");
        })).hasMessage("source failed");
        assertThat(Files.readAllBytes(out)).isEqualTo(before);
        try (Stream<Path> files = Files.list(dir)) {
            assertThat(files.map(p -> p.getFileName().toString())).containsExactly("classes.tif");
        }
    }
}
