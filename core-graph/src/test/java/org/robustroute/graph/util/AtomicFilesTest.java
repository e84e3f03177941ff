package org.robustroute.graph.util;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.graph.DataException;

class AtomicFilesTest {
    @TempDir
    Path dir;

    private static void write(Path target, String text) {
        AtomicFiles.write(target, "test file", out -> out.write(text.getBytes(StandardCharsets.UTF_8)));
    }

    private String[] names() throws IOException {
        try (Stream<Path> s = Files.list(dir)) {
            return s.map(p -> p.getFileName().toString()).sorted().toArray(String[]::new);
        }
    }

    @Test
    void replacesTheFileAndLeavesNothingElse() throws IOException {
        Path f = dir.resolve("out.json");
        write(f, "one");
        write(f, "two");
        assertThat(Files.readString(f)).isEqualTo("two");
        assertThat(names()).containsExactly("out.json");
    }

    @Test
    void symbolicLinkIsKeptAndTheFileItNamesReplaced() throws IOException {
        Path real = Files.writeString(dir.resolve("real.rrg"), "old");
        Path link = Files.createSymbolicLink(dir.resolve("link.rrg"), real.getFileName());
        write(link, "new");
        assertThat(Files.isSymbolicLink(link)).isTrue();
        assertThat(Files.readString(real)).isEqualTo("new");
        assertThat(names()).containsExactly("link.rrg", "real.rrg");
    }

    @Test
    void danglingSymbolicLinkGetsTheFileItNames() throws IOException {
        Path link = Files.createSymbolicLink(dir.resolve("link.rrg"), Path.of("later.rrg"));
        write(link, "content");
        assertThat(Files.isSymbolicLink(link)).isTrue();
        assertThat(Files.readString(dir.resolve("later.rrg"))).isEqualTo("content");
    }

    @Test
    void fifoIsWrittenToInsteadOfReplaced() throws Exception {
        Path fifo = dir.resolve("pipe");
        assumeTrue(new ProcessBuilder("mkfifo", fifo.toString()).start().waitFor() == 0, "mkfifo available");
        CompletableFuture<String> read = CompletableFuture.supplyAsync(() -> {
            try (InputStream in = Files.newInputStream(fifo)) {
                return new String(in.readAllBytes(), StandardCharsets.UTF_8);
            } catch (IOException e) {
                return e.toString();
            }
        });
        write(fifo, "through the pipe");
        assertThat(read.get(20, TimeUnit.SECONDS)).isEqualTo("through the pipe");
        assertThat(Files.isRegularFile(fifo)).isFalse();
        assertThat(names()).containsExactly("pipe");
    }

    @Test
    void fullDeviceIsWrittenToAndItsErrorIsOneLine() throws Exception {
        // a copy of /dev/full (character device 1,7): the real one is never put at risk by this test
        Path full = dir.resolve("full");
        assumeTrue(new ProcessBuilder("mknod", full.toString(), "c", "1", "7").start().waitFor() == 0,
                "may create device nodes");
        assertThatThrownBy(() -> write(full, "x".repeat(100_000)))
                .isInstanceOf(DataException.class)
                .hasMessage("test file " + full + ": cannot write to it: No space left on device");
        assertThat(Files.isRegularFile(full)).isFalse();
    }

    @Test
    void temporaryFilesOfAnInterruptedWriteAreRemovedByTheNextWrite() throws IOException {
        Path f = dir.resolve("nb.rrg");
        Files.writeString(dir.resolve(".nb.rrg.4711.tmp"), "half a graph");
        Files.writeString(dir.resolve("nb.rrg.815.rrg.tmp"), "half a graph of the old naming");
        Files.writeString(dir.resolve(".other.rrg.4711.tmp"), "another output's");
        Files.writeString(dir.resolve(".nb.rrg.lock"), "12345 678\n");
        write(f, "graph");
        assertThat(names()).containsExactly(".other.rrg.4711.tmp", "nb.rrg");
    }

    @Test
    void secondWriterOfTheSameOutputIsToldItIsBusy() {
        Path f = dir.resolve("report.json");
        AtomicFiles.write(f, "report", out -> {
            assertThatThrownBy(() -> write(f, "second"))
                    .isInstanceOf(DataException.class)
                    .hasMessage("test file " + f + " is being written by another RobustRoute command right now (it"
                            + " holds " + dir.resolve(".report.json.lock") + "); wait for it to finish or choose"
                            + " another output path");
            out.write('1');
        });
        assertThat(f).hasContent("1");
    }

    @Test
    void failedWriteLeavesTheOldFileAndNothingElse() throws IOException {
        Path f = Files.writeString(dir.resolve("out.geojson"), "old");
        assertThatThrownBy(() -> AtomicFiles.write(f, "GeoJSON file", out -> {
            out.write('x');
            throw new IOException("disk gone");
        })).isInstanceOf(DataException.class).hasMessage("GeoJSON file " + f + ": cannot write it: disk gone");
        assertThat(Files.readString(f)).isEqualTo("old");
        assertThat(names()).containsExactly("out.geojson");
    }

    @Test
    void outputThatIsAnInputThroughAnyLinkIsRefused() throws IOException {
        Path in = Files.writeString(dir.resolve("x.osm.pbf"), "osm");
        Path sym = Files.createSymbolicLink(dir.resolve("sym.rrg"), in.getFileName());
        Path hard = Files.createLink(dir.resolve("hard.rrg"), in);
        Files.createDirectories(dir.resolve("sub"));
        for (Path out : new Path[] {in, sym, hard, dir.resolve("sub/../x.osm.pbf")}) {
            assertThatThrownBy(() -> OutputPaths.requireDistinct(out, "--out", in, "--osm"))
                    .isInstanceOf(DataException.class)
                    .hasMessage("--out " + out + " is the same file as --osm " + in + "; writing it would destroy"
                            + " the input: choose another output path");
        }
        OutputPaths.requireDistinct(dir.resolve("new.rrg"), "--out", in, "--osm");
    }

    @Test
    void outputIntoAMissingDirectoryIsRefusedBeforeAnyWork() {
        Path out = dir.resolve("nodir/classes.tif");
        assertThatThrownBy(() -> OutputPaths.requireWritable(out, "--write-classes"))
                .isInstanceOf(DataException.class)
                .hasMessage("--write-classes " + out + ": directory " + dir.resolve("nodir") + " does not exist;"
                        + " create it first or choose another output path");
    }
}
