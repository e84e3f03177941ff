package org.robustroute.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code robustroute bench alternatives} on North Bayreuth, and its errors. */
class BenchAlternativesCommandTest {
    @TempDir
    static Path dir;
    static Path graph;

    @BeforeAll
    static void importNorthBayreuth() {
        assertThat(CommandLineTest.OSM).as("the North Bayreuth data set must lie in ../shared/data").exists();
        graph = dir.resolve("nb.rrg");
        CliRun.Run r = CommandLineTest.run("import", "--osm", CommandLineTest.OSM.toString(), "--out",
                graph.toString());
        assertThat(r.exit()).as(r.err()).isZero();
    }

    @Test
    void printsSuccessQualityAndTimeForBothSettings() {
        CliRun.Run r = CommandLineTest.run("bench", "alternatives", "--graph", graph.toString(),
                "--pairs", "30", "--seed", "7");
        assertThat(r.exit()).as(r.err()).isZero();
        assertThat(r.out()).contains("\"metric\":\"bidijkstra_query_ms\"")
                .contains("\"metric\":\"success\",\"setting\":\"defaults\",\"ranking\":\"PLATEAU\","
                        + "\"max_stretch\":1.4000")
                .contains("\"metric\":\"success\",\"setting\":\"graphhopper\",\"ranking\":\"PLATEAU\","
                        + "\"max_stretch\":1.2500")
                .contains("\"ratio_to_bidijkstra_median\"");
        // the bench checks every alternative against the limits from its edges (AdmissibilityCheck), not from
        // the stretch and sharing the algorithm reports: both settings found alternatives and none breaks a limit
        List<String> quality = r.out().lines().filter(l -> l.contains("\"metric\":\"quality\"")).toList();
        assertThat(quality).hasSize(2);
        for (String line : quality) {
            java.util.regex.Matcher m = java.util.regex.Pattern.compile("\"alternatives\":(\\d+)").matcher(line);
            assertThat(m.find()).as(line).isTrue();
            assertThat(Integer.parseInt(m.group(1))).as(line).isPositive();
            assertThat(line).endsWith("\"inadmissible\":0}");
        }
    }

    @Test
    void customLimitsAreNamedAndBadOnesRefused() {
        CliRun.Run ok = CommandLineTest.run("bench", "alternatives", "--graph", graph.toString(),
                "--pairs", "5", "--max-stretch", "1.6", "--max-share", "0.5");
        assertThat(ok.exit()).as(ok.err()).isZero();
        assertThat(ok.out()).contains("\"setting\":\"custom\",\"ranking\":\"PLATEAU\",\"max_stretch\":1.6000,"
                + "\"max_share\":0.5000");
        CliRun.Run bad = CommandLineTest.run("bench", "alternatives", "--graph", graph.toString(),
                "--max-stretch", "0.9");
        assertThat(bad.exit()).isNotZero();
        assertThat(bad.err().strip()).isEqualTo("error: --max-stretch 0.9 is outside the allowed range 1 .. 10; see"
                + " 'robustroute bench alternatives --help'");
    }

    @Test
    void malformedPairsFileNamesTheLine() throws IOException {
        Path csv = dir.resolve("pairs.csv");
        Files.writeString(csv, "id,lat1,lon1,lat2,lon2\n1,50.03,11.56,49.98,11.49\n2,50.03,11.56\n");
        CliRun.Run r = CommandLineTest.run("bench", "alternatives", "--graph", graph.toString(),
                "--pairs-file", csv.toString());
        assertThat(r.exit()).isNotZero();
        assertThat(r.err()).contains(csv + " line 3: expected id,lat1,lon1,lat2,lon2");
    }
}
