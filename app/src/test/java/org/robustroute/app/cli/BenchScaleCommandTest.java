package org.robustroute.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.graph.BBox;
import org.robustroute.graph.GeoMath;

/** {@code robustroute bench scale} on a small area (the large ones belong to the benchmark, not the tests). */
class BenchScaleCommandTest {
    @TempDir
    Path dir;

    @Test
    void printsOneLinePerAreaWithCellsBytesAndQueryFigures() {
        CliRun.Run r = CommandLineTest.run("bench", "scale", "--areas", "1.5", "--pairs", "5",
                "--algorithms", "bidijkstra,bialt", "--tmp", dir.toString());
        assertThat(r.exit()).as(r.err()).isZero();
        String[] lines = r.out().strip().split("\n");
        assertThat(lines).hasSize(1);
        assertThat(lines[0]).startsWith("{\"bench\":\"scale\",\"metric\":\"area\",\"area_km2\":1.5000,")
                .contains("\"cells\":").contains("\"file_bytes_per_cell\":").contains("\"memory_bytes_per_cell\":")
                .contains("\"preprocess_s\":").contains("\"peak_heap_mb\":").contains("\"load_ms_median\":")
                .contains("\"bidijkstra_query_ms_median\":").contains("\"bidijkstra_found\":5")
                .contains("\"default_class_share\":0.0000").contains("\"landmarks\":32,")
                .contains("\"bialt_uses_landmarks\":true").contains("\"bialt_found\":5");
        // 1.5 km2 at 20 m: about 62 x 62 cells
        assertThat(lines[0]).containsPattern("\"cells\":3[6-9][0-9]{2},");
        assertThat(Files.exists(dir.resolve("scale-2.rrg"))).isTrue();
        // the implicit grid: 26.1 bytes per cell with 8 neighbours (4 height, 1 node bit, 2 flag bytes, 4 x 1 class,
        // 4 x 4 cross-slope), and every terrain edge is generated, not stored
        assertThat(lines[0]).contains("\"representation\":\"grid\"").contains("\"grid_bytes_per_cell\":26.1")
                .containsPattern("\"file_bytes_per_cell\":[0-9]{1,3}\\.");

        // the preprocessing split into its phases, in order, adding up to preprocess_s
        // (on two or more cores the grid's edges are checked on two threads, a phase of their own)
        String[] phases = Runtime.getRuntime().availableProcessors() > 1
                ? new String[]{"setup", "terrain_rows", "terrain_edges", "links", "assembling_graph", "landmark_metric",
                        "landmarks", "writing_graph_file"}
                : new String[]{"setup", "terrain_rows", "links", "assembling_graph", "landmark_metric", "landmarks",
                        "writing_graph_file"};
        double sum = 0;
        int at = -1;
        for (String ph : phases) {
            String key = "\"phase_" + ph + "_s\":";
            assertThat(lines[0].indexOf(key)).as(ph).isGreaterThan(at);
            at = lines[0].indexOf(key);
            sum += number(lines[0], "phase_" + ph + "_s");
            assertThat(lines[0]).contains("\"phase_" + ph + "_cpu_s\":");
        }
        assertThat(sum).isCloseTo(number(lines[0], "preprocess_s"), org.assertj.core.api.Assertions.within(0.01));
    }

    @Test
    void edgeRecordsAreTheFirstRoundsRepresentationForComparison() {
        CliRun.Run r = CommandLineTest.run("bench", "scale", "--areas", "1.5", "--pairs", "3",
                "--algorithms", "bidijkstra", "--tmp", dir.toString(), "--representation", "edges");
        assertThat(r.exit()).as(r.err()).isZero();
        assertThat(r.out()).contains("\"representation\":\"edges\"").contains("\"grid_bytes_per_cell\":0.0000")
                .containsPattern("\"file_bytes_per_cell\":[0-9]{3,4}\\.");
        assertThat(Files.exists(dir.resolve("scale-2-edges.rrg"))).isTrue();
        CliRun.Run bad = CommandLineTest.run("bench", "scale", "--areas", "1.5", "--representation", "rows");
        assertThat(bad.exit()).isNotZero();
        assertThat(bad.err()).contains("--representation: 'rows' is neither grid nor edges");
    }

    @Test
    void reuseLoadsTheKeptGraphFileAndLandmarksAreComputedAgainOnRequest() throws Exception {
        CliRun.Run first = CommandLineTest.run("bench", "scale", "--areas", "1.5", "--pairs", "3",
                "--algorithms", "bidijkstra", "--tmp", dir.toString());
        assertThat(first.exit()).as(first.err()).isZero();
        Path file = dir.resolve("scale-2.rrg");
        long written = Files.getLastModifiedTime(file).toMillis();
        CliRun.Run r = CommandLineTest.run("bench", "scale", "--areas", "1.5", "--pairs", "5", "--reuse",
                "--landmarks", "3", "--algorithms", "bidijkstra,alt", "--tmp", dir.toString());
        assertThat(r.exit()).as(r.err()).isZero();
        String line = r.out().strip();
        assertThat(line).contains("\"reused\":true").doesNotContain("preprocess_s").contains("\"landmarks\":3,")
                .contains("\"landmarks_recomputed_s\":").containsPattern("\"cells\":3[6-9][0-9]{2},")
                .contains("\"alt_found\":5").containsPattern("\"alt_speedup_vs_bidijkstra\":[0-9.]+,")
                .doesNotContain("bidijkstra_speedup");
        // the settled share is alt's mean over bidijkstra's, both printed on the same line
        double alt = number(line, "alt_settled_mean");
        double bidi = number(line, "bidijkstra_settled_mean");
        assertThat(number(line, "alt_settled_share_of_bidijkstra")).isCloseTo(alt / bidi,
                org.assertj.core.api.Assertions.within(1e-3));
        assertThat(Files.getLastModifiedTime(file).toMillis()).isEqualTo(written);
        CliRun.Run other = CommandLineTest.run("bench", "scale", "--areas", "1.5", "--spacing", "25", "--reuse",
                "--tmp", dir.toString());
        assertThat(other.exit()).isNotZero();
        assertThat(other.err().strip()).isEqualTo("error: --reuse: " + file + " was built at a grid spacing of 20 m,"
                + " this run asks for 25.0 m; delete the file or run without --reuse");
    }

    @Test
    void reuseWithoutAFolderIsRefused() {
        CliRun.Run r = CommandLineTest.run("bench", "scale", "--areas", "1.5", "--reuse");
        assertThat(r.exit()).isNotZero();
        assertThat(r.err().strip()).isEqualTo("error: --reuse needs --tmp DIR, the folder that keeps the graph files");
    }

    private static double number(String line, String key) {
        java.util.regex.Matcher m = java.util.regex.Pattern.compile("\"" + key + "\":([0-9.]+)").matcher(line);
        assertThat(m.find()).as(key).isTrue();
        return Double.parseDouble(m.group(1));
    }

    @Test
    void areasAreSquaresAboutTheStudyBoxCentre() {
        BBox b = BenchScaleCommand.square(2500);
        double w = (b.maxLon() - b.minLon()) * GeoMath.metresPerDegreeLon((b.minLat() + b.maxLat()) / 2);
        double h = (b.maxLat() - b.minLat()) * GeoMath.metresPerDegreeLat();
        assertThat(w).isBetween(49_900.0, 50_100.0);
        assertThat(h).isBetween(49_900.0, 50_100.0);
        assertThat((b.minLon() + b.maxLon()) / 2).isBetween(11.54, 11.545);
    }

    @Test
    void aNonPositiveAreaIsRefused() {
        CliRun.Run r = CommandLineTest.run("bench", "scale", "--areas", "0", "--tmp", dir.toString());
        assertThat(r.exit()).isNotZero();
        assertThat(r.err().strip()).isEqualTo("error: --areas 0 is outside the allowed range 1 .. 100000 km2; see"
                + " 'robustroute bench scale --help'");
    }
}
