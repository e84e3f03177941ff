package org.robustroute.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The commands end to end on the North Bayreuth data, as a user runs them, and their errors. */
class CommandLineTest {
    static final Path ROOT = Path.of(System.getProperty("robustroute.root", "."));
    static final Path DATA = ROOT.resolve("../shared/data").normalize();
    static final Path OSM = DATA.resolve("north-bayreuth.osm.pbf");

    @TempDir
    static Path dir;
    static Path graph;


    static CliRun.Run run(String... args) {
        return CliRun.run(args);
    }

    @BeforeAll
    static void importNorthBayreuth() {
        assertThat(OSM).as("the North Bayreuth data set must lie in ../shared/data").exists();
        graph = dir.resolve("nb.rrg");
        CliRun.Run r = run("import", "--osm", OSM.toString(), "--out", graph.toString());
        assertThat(r.exit()).as(r.err()).isZero();
        // 2462 junctions and 71 turn-state copies of those that turn restrictions and barriers pass
        assertThat(r.out()).contains("2533 nodes").contains("turn restrictions: read 40").contains("wrote");
    }

    @Test
    void infoPrintsCountsBoxAndSourceChecksum() {
        CliRun.Run r = run("info", "--graph", graph.toString());
        assertThat(r.exit()).isZero();
        assertThat(r.out()).contains("nodes: 2533 (road 2462, terrain 0, turn-state copies 71)")
                .contains("road rules: 75 distinct rules on 380 edges")
                .contains("    turn restrictions: read 40, not_applied 5, applied 35")
                .doesNotContain("rules.restriction.read = 40")
                .contains("source.osm.sha256 = ff9ef030cd5d2eeef466496e93668599024399721aa847a1bb2f9fd010439391");
    }

    @Test
    void routeAcrossTheRoterMainTakesACarBridgeAndWritesGeoJsonAndGpx() throws IOException {
        Path gj = dir.resolve("r.geojson");
        Path gpx = dir.resolve("r.gpx");
        CliRun.Run r = run("route", "--graph", graph.toString(), "--from", DemoCommand.START, "--to", DemoCommand.DESTINATION,
                "--geojson", gj.toString(), "--gpx", gpx.toString());
        assertThat(r.exit()).as(r.err()).isZero();
        assertThat(r.out()).contains("(bridge)").contains("KU 18");
        assertThat(Files.readString(gj)).contains("\"LineString\"");
        assertThat(Files.readString(gpx)).contains("<trkpt");
    }

    @Test
    void everyAlgorithmPrintsTheSameRoute() {
        String first = null;
        for (String alg : new String[]{"dijkstra", "bidijkstra", "astar", "biastar", "alt", "bialt"}) {
            CliRun.Run r = run("route", "--graph", graph.toString(), "--from", "50.04,11.59", "--to", "49.975,11.49",
                    "--algorithm", alg);
            assertThat(r.exit()).as(r.err()).isZero();
            String body = r.out().substring(r.out().indexOf(':'));      // drop "route (fastest, NAME)"
            body = body.replaceAll("\\d+ nodes settled", "");
            if (first == null) {
                first = body;
            }
            assertThat(body).isEqualTo(first);
        }
    }

    @Test
    void viaPointMakesTheRouteLonger() {
        CliRun.Run direct = run("route", "--graph", graph.toString(), "--from", DemoCommand.START, "--to",
                DemoCommand.DESTINATION, "--weighting", "shortest");
        CliRun.Run via = run("route", "--graph", graph.toString(), "--from", DemoCommand.START, "--to",
                DemoCommand.DESTINATION, "--via", "50.0,11.58", "--weighting", "shortest");
        assertThat(direct.exit()).isZero();
        assertThat(via.exit()).isZero();
        assertThat(km(via.out())).isGreaterThan(km(direct.out()));
    }

    private static double km(String out) {
        java.util.regex.Matcher m = java.util.regex.Pattern.compile("\\): ([0-9.]+) km").matcher(out);
        assertThat(m.find()).as(out).isTrue();
        return Double.parseDouble(m.group(1));
    }

    @Test
    void paretoFrontStartsWithTheFastestRouteAndNeedsNoViaPoints() {
        CliRun.Run r = run("route", "--graph", graph.toString(), "--from", DemoCommand.START, "--to", DemoCommand.DESTINATION,
                "--pareto", "--weather", "after-rain");
        assertThat(r.exit()).as(r.err()).isZero();
        assertThat(r.out()).startsWith("fastest: ").contains("route(s) on the time vs robustness front")
                .contains("success probability");
        CliRun.Run withVia = run("route", "--graph", graph.toString(), "--from", DemoCommand.START, "--to",
                DemoCommand.DESTINATION, "--pareto", "--via", "50.0,11.58");
        assertThat(withVia.exit()).isEqualTo(2);
        assertThat(withVia.err()).contains("--pareto cannot be combined with --via or --alternatives");
    }

    @Test
    void missingGraphFileIsOneLineWithWhatToDo() {
        CliRun.Run r = run("info", "--graph", dir.resolve("nope.rrg").toString());
        assertThat(r.exit()).isEqualTo(2);
        assertThat(r.err().trim()).isEqualTo("error: graph file " + dir.resolve("nope.rrg")
                + " does not exist; build one with 'robustroute import' or 'robustroute preprocess'");
    }

    @Test
    void malformedCoordinatesNameTheOption() {
        CliRun.Run r = run("route", "--graph", graph.toString(), "--from", "50.03;11.57", "--to", "49.98,11.50");
        assertThat(r.exit()).isEqualTo(2);
        assertThat(r.err().trim()).isEqualTo(
                "error: --from '50.03;11.57' must be LAT,LON in degrees, for example 50.03,11.56");
        CliRun.Run swapped = run("route", "--graph", graph.toString(), "--from", "95.0,11.57", "--to", "49.98,11.50");
        assertThat(swapped.err()).contains("latitude must be in -90..90");
    }

    @Test
    void pointFarFromEveryRoadIsRefused() {
        CliRun.Run r = run("route", "--graph", graph.toString(), "--from", "50.03,11.57", "--to", "48.0,11.0");
        assertThat(r.exit()).isEqualTo(2);
        assertThat(r.err()).startsWith("error: --to 48.0,11.0 is farther than 1000 m from every usable edge");
        assertThat(r.err()).doesNotContain("Exception");
    }

    @Test
    void exportOfABoxHoldsOnlyThatPartWithTravelTimes() throws IOException {
        Path gj = dir.resolve("part.geojson");
        CliRun.Run r = run("export", "--graph", graph.toString(), "--geojson", gj.toString(), "--bbox",
                "11.55,50.00,11.57,50.02");
        assertThat(r.exit()).as(r.err()).isZero();
        com.fasterxml.jackson.databind.JsonNode root = new com.fasterxml.jackson.databind.ObjectMapper()
                .readTree(gj.toFile());
        assertThat(root.get("features").size()).isBetween(20, 2000);
        for (com.fasterxml.jackson.databind.JsonNode f : root.get("features")) {
            if ("node".equals(f.get("properties").get("feature").asText())) {
                double lon = f.get("geometry").get("coordinates").get(0).asDouble();
                double lat = f.get("geometry").get("coordinates").get(1).asDouble();
                assertThat(lon).isBetween(11.55, 11.57);
                assertThat(lat).isBetween(50.00, 50.02);
            } else {
                assertThat(f.get("properties").has("time_s")).isTrue();
            }
        }
    }

    @Test
    void badBboxIsExplained() {
        CliRun.Run r = run("export", "--graph", graph.toString(), "--geojson", dir.resolve("x.geojson").toString(),
                "--bbox", "11.57,50.0,11.55");
        assertThat(r.exit()).isEqualTo(2);
        assertThat(r.err().trim()).isEqualTo(
                "error: bounding box '11.57,50.0,11.55' must be MINLON,MINLAT,MAXLON,MAXLAT (four numbers, degrees)");
        assertThat(dir.resolve("x.geojson")).doesNotExist();
    }

    @Test
    void demoWithoutDataSaysWhereItLooked() {
        CliRun.Run r = run("demo", "--data", dir.resolve("empty").toString(), "--out", dir.resolve("d").toString());
        assertThat(r.exit()).isEqualTo(2);
        assertThat(r.err()).contains("the North Bayreuth data set was not found; looked in [" + dir.resolve("empty"))
                .contains("Pass --data DIR or set ROBUSTROUTE_DATA");
    }

    @Test
    void routeAlternativesAreAdmissibleAndWrittenWithTheirFigures() throws IOException {
        Path gj = dir.resolve("alt.geojson");
        CliRun.Run r = run("route", "--graph", graph.toString(), "--from", DemoCommand.START, "--to",
                DemoCommand.DESTINATION, "--alternatives", "2", "--geojson", gj.toString());
        assertThat(r.exit()).as(r.err()).isZero();
        java.util.regex.Matcher m = java.util.regex.Pattern.compile(
                "(?m)^(best|alternative \\d): [^,]+, [^,]+, stretch ([0-9.]+), sharing with best (\\d+) %")
                .matcher(r.out());
        List<String> labels = new java.util.ArrayList<>();
        while (m.find()) {
            labels.add(m.group(1));
            double stretch = Double.parseDouble(m.group(2));
            int sharing = Integer.parseInt(m.group(3));
            if (m.group(1).equals("best")) {
                assertThat(stretch).isEqualTo(1.0);
                assertThat(sharing).isEqualTo(100);
            } else {
                assertThat(stretch).isGreaterThan(1.0).isLessThanOrEqualTo(1.4);
                assertThat(sharing).isLessThanOrEqualTo(60);
            }
        }
        assertThat(labels).containsExactly("best", "alternative 1", "alternative 2");
        assertThat(r.out()).contains("2 alternative(s) within stretch 1.40 and sharing 0.60");
        com.fasterxml.jackson.databind.JsonNode fc = new com.fasterxml.jackson.databind.ObjectMapper()
                .readTree(gj.toFile());
        assertThat(fc.get("features")).hasSize(3);
        assertThat(fc.get("features").get(2).get("properties").get("label").asText()).isEqualTo("alternative 2");
        assertThat(fc.get("features").get(2).get("properties").get("stretch").asDouble()).isBetween(1.0, 1.4);
    }

    @Test
    void benchRoutingPrintsTheGraphAndEveryAlgorithmOnTheSamePairs() throws IOException {
        CliRun.Run r = run("bench", "routing", "--graph", graph.toString(), "--pairs", "20", "--seed", "3");
        assertThat(r.exit()).as(r.err()).isZero();
        com.fasterxml.jackson.databind.ObjectMapper json = new com.fasterxml.jackson.databind.ObjectMapper();
        java.util.Map<String, com.fasterxml.jackson.databind.JsonNode> figure = new java.util.HashMap<>();
        java.util.Map<String, Double> settled = new java.util.HashMap<>();
        java.util.Set<Integer> found = new java.util.HashSet<>();
        for (String line : r.out().strip().split("\\R")) {
            com.fasterxml.jackson.databind.JsonNode n = json.readTree(line);
            assertThat(n.get("bench").asText()).isEqualTo("routing");
            figure.put(n.get("metric").asText(), n);
            if (n.get("metric").asText().equals("settled_nodes_mean")) {
                settled.put(n.get("algorithm").asText(), n.get("value").asDouble());
                found.add(n.get("found").asInt());
            } else if (n.get("metric").asText().startsWith("query_ms")) {
                assertThat(n.get("pairs").asInt()).isEqualTo(20);
            }
        }
        assertThat(figure.get("nodes").get("value").asInt()).isEqualTo(2533);
        int edges = figure.get("edges").get("value").asInt();
        assertThat(figure.get("file_bytes_per_edge").get("value").asDouble())
                .isCloseTo((double) Files.size(graph) / edges, org.assertj.core.api.Assertions.within(1e-3));
        assertThat(settled).containsOnlyKeys("dijkstra", "bidijkstra", "astar", "biastar", "alt", "bialt");
        // an imported road graph has no landmarks: alt searches as astar, bialt as bidijkstra
        assertThat(settled.get("alt")).isEqualTo(settled.get("astar"));
        assertThat(settled.get("bialt")).isEqualTo(settled.get("bidijkstra"));
        // every algorithm finds the same pairs routable, and A*'s heuristic settles no more than Dijkstra
        assertThat(found).hasSize(1);
        assertThat(found.iterator().next()).isPositive();
        assertThat(settled.get("astar")).isLessThanOrEqualTo(settled.get("dijkstra"));
    }
}
