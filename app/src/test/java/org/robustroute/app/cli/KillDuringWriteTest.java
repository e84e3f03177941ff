package org.robustroute.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.app.Main;
import org.robustroute.graph.GraphFile;

/**
 * {@code kill -9} of a command at a random moment (a child JVM run from the test class path): the previous output
 * stays a complete file (the old one, or the new one if the kill came after the move), and the next run of the
 * command removes the temporary file and the lock the killed one left.
 */
class KillDuringWriteTest {
    static final Path ROOT = Path.of(System.getProperty("robustroute.root", "."));
    static final Path DATA = ROOT.resolve("../shared/data").normalize();
    static final Path OSM = DATA.resolve("north-bayreuth.osm.pbf");

    @TempDir
    Path dir;

    /** Seeded: the kill moments differ between the commands but are the same from run to run. */
    private final Random random = new Random(20261215);

    /** Starts the command in a child JVM, kills it after a random delay in [minMs, maxMs), returns its exit. */
    private int killAtRandom(int minMs, int maxMs, String... args) throws Exception {
        List<String> cmd = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-Xmx512m", "-cp", System.getProperty("java.class.path"), Main.class.getName()));
        cmd.addAll(List.of(args));
        Process p = new ProcessBuilder(cmd).redirectErrorStream(true).redirectOutput(dir.resolve("child.log")
                .toFile()).start();
        boolean ended = p.waitFor(minMs + random.nextInt(maxMs - minMs), TimeUnit.MILLISECONDS);
        if (!ended) {
            p.destroyForcibly();    // SIGKILL: no shutdown hook, no finally block runs
            p.waitFor(30, TimeUnit.SECONDS);
        }
        return p.exitValue();
    }

    private List<String> leftovers(Path in) throws IOException {
        try (Stream<Path> s = Files.list(in)) {
            return s.map(f -> f.getFileName().toString()).filter(n -> n.endsWith(".tmp") || n.endsWith(".lock"))
                    .toList();
        }
    }

    @Test
    void killedImportLeavesTheOldGraphAndTheNextImportCleansUp() throws Exception {
        Path out = dir.resolve("nb.rrg");
        assertThat(CliRun.run("import", "--osm", OSM.toString(), "--out", out.toString()).exit()).isZero();
        int nodes = GraphFile.read(out).nodeCount();
        killAtRandom(1500, 5000, "import", "--osm", OSM.toString(), "--out", out.toString());
        assertThat(GraphFile.read(out).nodeCount()).as("complete graph after the kill").isEqualTo(nodes);
        // a kill during the write leaves its temporary file, which the next write of the same output removes
        Files.writeString(dir.resolve(".nb.rrg.123456789.tmp"), "what a killed import leaves");
        assertThat(CliRun.run("import", "--osm", OSM.toString(), "--out", out.toString()).exit()).isZero();
        assertThat(leftovers(dir)).isEmpty();
    }

    @Test
    void killedSimulationLeavesTheOldReportAndTheNextRunCleansUp() throws Exception {
        Path graph = dir.resolve("nb.rrg");
        assertThat(CliRun.run("import", "--osm", OSM.toString(), "--out", graph.toString()).exit()).isZero();
        Path report = dir.resolve("report.json");
        String[] args = {"simulate", "--graph", graph.toString(), "--from", DemoCommand.START, "--to",
            DemoCommand.DESTINATION, "--spacing", "200", "--out", report.toString()};
        assertThat(CliRun.run(args).exit()).isZero();
        killAtRandom(1500, 6000, args);
        assertThat(new ObjectMapper().readTree(report.toFile()).isObject()).as("complete JSON after the kill")
                .isTrue();
        assertThat(CliRun.run(args).exit()).isZero();
        assertThat(leftovers(dir)).isEmpty();
    }

    @Test
    void killedPreprocessLeavesTheOldGraphAndTheNextRunCleansUp() throws Exception {
        Path out = dir.resolve("merged.rrg");
        String[] args = {"preprocess", "--osm", OSM.toString(), "--dem",
            DATA.resolve("north-bayreuth_srtm3_dem.tif").toString(), "--classes",
            DATA.resolve("north-bayreuth_landclass_las.tif").toString(), "--spacing", "400", "--out", out.toString()};
        CliRun.Run first = CliRun.run(args);
        assertThat(first.exit()).as(first.err()).isZero();
        int nodes = GraphFile.read(out).nodeCount();
        killAtRandom(2000, 8000, args);
        assertThat(GraphFile.read(out).nodeCount()).as("complete graph after the kill").isEqualTo(nodes);
        assertThat(CliRun.run(args).exit()).isZero();
        assertThat(leftovers(dir)).isEmpty();
    }
}
