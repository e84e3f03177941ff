package org.robustroute.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Random;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The bad inputs of the hardening issue, run as a user runs them: each is refused with exit code 2 and one line
 * that says what is wrong and what to do, or (thread counts) capped to what the machine can use.
 */
class BadInputTest {
    static final Path ROOT = Path.of(System.getProperty("robustroute.root", "."));
    static final Path OSM = ROOT.resolve("../shared/data/north-bayreuth.osm.pbf").normalize();

    @TempDir
    static Path dir;
    static Path graph;

    @BeforeAll
    static void importNorthBayreuth() {
        graph = dir.resolve("nb.rrg");
        CliRun.Run r = CliRun.run("import", "--osm", OSM.toString(), "--out", graph.toString());
        assertThat(r.exit()).as(r.err()).isZero();
    }

    /** Asserts exit code 2 and that the error output is exactly this one line. */
    static void assertRefused(CliRun.Run r, String message) {
        assertThat(r.err().strip()).isEqualTo("error: " + message);
        assertThat(r.exit()).isEqualTo(2);
    }

    @Test
    void directoryGivenAsGraphIsCalledADirectory() throws IOException {
        Path d = Files.createDirectories(dir.resolve("graphs"));
        assertRefused(CliRun.run("info", "--graph", d.toString()), "graph file " + d + " is a directory; give the"
                + " graph file (.rrg) itself, as written by 'robustroute import' or 'robustroute preprocess'");
    }

    @Test
    void notANumberAsLatitudeIsRefusedAsSuch() {
        assertRefused(CliRun.run("route", "--graph", graph.toString(), "--from", "NaN,11.5", "--to",
                DemoCommand.DESTINATION), "--from 'NaN,11.5': latitude and longitude must be numbers in degrees,"
                + " for example 50.03,11.56");
    }

    @Test
    void pointAmongClosedRoadsSaysTheRoadsAreClosed() throws IOException {
        Path nogo = Files.writeString(dir.resolve("nogo.geojson"), "{\"type\": \"FeatureCollection\", \"features\":"
                + " [{\"type\": \"Feature\", \"properties\": {\"mode\": \"no-go\"}, \"geometry\": {\"type\":"
                + " \"Polygon\", \"coordinates\": [[[11.3, 49.9], [11.7, 49.9], [11.7, 50.1], [11.3, 50.1],"
                + " [11.3, 49.9]]]}}]}");
        CliRun.Run r = CliRun.run("route", "--graph", graph.toString(), "--from", DemoCommand.START, "--to",
                DemoCommand.DESTINATION, "--threats", nogo.toString());
        assertThat(r.err().strip()).matches("error: --from 50.0300,11.5700: the nearest roads \\(\\d+ m away\\) are"
                + " closed by a no-go threat zone, and no open road lies within 1000 m; pick another point, vehicle"
                + " or weather");
        assertThat(r.exit()).isEqualTo(2);
    }

    @Test
    void pointAmongTracksTheRainHasSoftenedSaysTheRoadsAreClosedInThisWeather() throws IOException {
        // a soil track (tracktype grade5) 3.3 km long, then a residential street: after rain the soil no longer
        // carries the 15 t truck, and the street is farther than the snap distance from the start
        Path tracks = remoteRoad("track", "<tag k=\"highway\" v=\"track\"/><tag k=\"tracktype\" v=\"grade5\"/>");
        String[] route = {"route", "--graph", tracks.toString(), "--from", "50.0003,11.5010", "--to", "50.0400,11.5050",
            "--weather"};
        CliRun.Run dry = CliRun.run(concat(route, "dry-summer"));
        assertThat(dry.exit()).as(dry.err()).isZero();
        CliRun.Run wet = CliRun.run(concat(route, "after-rain"));
        // the soil figures come from the bearing model (config/soils.yaml); the sentence around them is pinned
        assertThat(wet.err().strip()).matches("error: --from 50\\.0003,11\\.5010: the nearest roads \\(71 m away\\)"
                + " are closed for this vehicle in this weather \\(soil does not carry the vehicle \\(P 0\\.0000\\):"
                + " black-soil at 37\\.5 % moisture: design q_f \\d+ kPa \\(\\d+ kPa at the moisture\\) vs \\d+ kPa"
                + " ground pressure \\(V 0\\.30\\)\\), and no open road lies within 1000 m; pick another point,"
                + " vehicle or weather");
        assertThat(wet.exit()).isEqualTo(2);
    }

    /**
     * Imports a way of 3.3 km with these tags, then a residential street on to 50.04,11.51: a start near the way's
     * south end lies farther than the snap distance from the street.
     */
    private static Path remoteRoad(String name, String tags) throws IOException {
        Path osm = Files.writeString(dir.resolve(name + ".osm"), "<?xml version=\"1.0\"?>\n<osm version=\"0.6\">\n"
                + " <node id=\"1\" version=\"1\" lat=\"50.0000\" lon=\"11.5000\"/>\n"
                + " <node id=\"2\" version=\"1\" lat=\"50.0100\" lon=\"11.5000\"/>\n"
                + " <node id=\"3\" version=\"1\" lat=\"50.0200\" lon=\"11.5000\"/>\n"
                + " <node id=\"4\" version=\"1\" lat=\"50.0300\" lon=\"11.5000\"/>\n"
                + " <node id=\"5\" version=\"1\" lat=\"50.0400\" lon=\"11.5000\"/>\n"
                + " <node id=\"6\" version=\"1\" lat=\"50.0400\" lon=\"11.5100\"/>\n"
                + " <way id=\"10\" version=\"1\"><nd ref=\"1\"/><nd ref=\"2\"/><nd ref=\"3\"/><nd ref=\"4\"/>"
                + tags + "</way>\n"
                + " <way id=\"11\" version=\"1\"><nd ref=\"4\"/><nd ref=\"5\"/><nd ref=\"6\"/>"
                + "<tag k=\"highway\" v=\"residential\"/></way>\n</osm>\n");
        Path graph = dir.resolve(name + ".rrg");
        CliRun.Run imported = CliRun.run("import", "--osm", osm.toString(), "--out", graph.toString());
        assertThat(imported.exit()).as(imported.err()).isZero();
        return graph;
    }

    @Test
    void pointAmongRoadsTheRulesCloseSaysWhichRule() throws IOException {
        Path light = remoteRoad("light", "<tag k=\"highway\" v=\"unclassified\"/><tag k=\"maxweight\" v=\"7.5\"/>");
        CliRun.Run r = CliRun.run("route", "--graph", light.toString(), "--from", "50.0003,11.5010", "--to",
                "50.0400,11.5050");
        assertRefused(r, "--from 50.0003,11.5010: the nearest roads (71 m away) are closed to this vehicle by its road"
                + " rules (maxweight 7.5 t < vehicle 15 t on way 10), and no open road lies within 1000 m; pick another"
                + " point, vehicle or weather");
    }

    private static String[] concat(String[] a, String b) {
        String[] out = java.util.Arrays.copyOf(a, a.length + 1);
        out[a.length] = b;
        return out;
    }

    @Test
    void missingConfigDirectoryIsRefused() {
        Path none = dir.resolve("no-config");
        assertRefused(CliRun.run("route", "--config", none.toString(), "--graph", graph.toString(), "--from",
                DemoCommand.START, "--to", DemoCommand.DESTINATION), "config directory " + none + " (--config) does"
                + " not exist; give the directory that holds your overriding YAML files (such as roads.yaml or"
                + " vehicles/NAME.yaml), or leave --config out to use the packaged defaults");
    }

    @Test
    void fileGivenAsConfigDirectoryIsRefused() {
        CliRun.Run r = CliRun.run("route", "--config", graph.toString(), "--graph", graph.toString(), "--from",
                DemoCommand.START, "--to", DemoCommand.DESTINATION);
        assertThat(r.err()).startsWith("error: config directory " + graph + " (--config) is a file, not a directory;");
        assertThat(r.exit()).isEqualTo(2);
    }

    @Test
    void missingPairsFileIsNamedBeforeAnyBenchmarkRuns() {
        Path nope = dir.resolve("fx/nope.csv");
        CliRun.Run r = CliRun.run("bench", "routing", "--graph", graph.toString(), "--pairs-file", nope.toString());
        assertRefused(r, "pairs file " + nope + " does not exist; give a CSV file with lines id,lat1,lon1,lat2,lon2");
        assertThat(r.out()).isEmpty();
    }

    @Test
    void binaryPairsFileIsNotText() throws IOException {
        byte[] junk = new byte[3000];
        new Random(3).nextBytes(junk);
        Path bin = Files.write(dir.resolve("bin.csv"), junk);
        assertRefused(CliRun.run("bench", "routing", "--graph", graph.toString(), "--pairs-file", bin.toString()),
                "pairs file " + bin + " is not text (not UTF-8); give a CSV file with lines id,lat1,lon1,lat2,lon2");
    }

    @Test
    void osmExtractGivenAsGraphSaysWhatItIs() {
        assertRefused(CliRun.run("info", "--graph", OSM.toString()), "graph file " + OSM + ": not a RobustRoute"
                + " graph file (wrong magic): it is an OSM PBF extract, which 'robustroute import --osm FILE --out"
                + " GRAPH.rrg' turns into a graph");
    }

    @Test
    void graphGivenAsOsmExtractSaysWhatItIs() throws IOException {
        Path copy = Files.copy(graph, dir.resolve("graph.osm.pbf"));
        CliRun.Run r = CliRun.run("import", "--osm", copy.toString(), "--out", dir.resolve("w.rrg").toString());
        assertThat(r.err()).contains("error: OSM file " + copy + " is not OpenStreetMap data: it starts with the"
                + " bytes of a RobustRoute graph file (.rrg), which belongs to --graph.");
        assertThat(r.exit()).isEqualTo(2);
    }

    @Test
    void graphGivenAsElevationSaysWhatItIs() throws IOException {
        Path dem = Files.copy(graph, dir.resolve("dem.tif"));
        CliRun.Run r = CliRun.run("preprocess", "--osm", OSM.toString(), "--dem", dem.toString(), "--classes",
                dem.toString(), "--out", dir.resolve("w2.rrg").toString());
        assertRefused(r, dem + " is neither a GeoTIFF nor an SRTM .hgt file: it is a RobustRoute graph file"
                + " (.rrg), which belongs to --graph");
    }

    @Test
    void hundredThousandSimulationThreadsRunOnTheProcessorsThereAre() {
        CliRun.Run r = CliRun.run("simulate", "--graph", graph.toString(), "--from", DemoCommand.START, "--to",
                DemoCommand.DESTINATION, "--threads", "100000", "--spacing", "2000", "--out",
                dir.resolve("threads.json").toString());
        assertThat(r.exit()).as(r.err()).isZero();
        assertThat(dir.resolve("threads.json")).exists();
    }

    @Test
    void importOverItsOwnInputIsRefusedAndTheInputKept() throws IOException {
        Path osm = Files.copy(OSM, dir.resolve("own.osm.pbf"));
        byte[] before = Files.readAllBytes(osm);
        assertRefused(CliRun.run("import", "--osm", osm.toString(), "--out", osm.toString()), "--out " + osm
                + " is the same file as --osm " + osm + "; writing it would destroy the input: choose another output"
                + " path");
        Path link = Files.createSymbolicLink(dir.resolve("own-link.rrg"), osm);
        assertRefused(CliRun.run("import", "--osm", osm.toString(), "--out", link.toString()), "--out " + link
                + " is the same file as --osm " + osm + "; writing it would destroy the input: choose another output"
                + " path");
        assertThat(Files.readAllBytes(osm)).isEqualTo(before);
    }

    @Test
    void importThroughASymbolicLinkKeepsTheLink() throws IOException {
        Path link = Files.createSymbolicLink(dir.resolve("current.rrg"), Path.of("v2.rrg"));
        CliRun.Run r = CliRun.run("import", "--osm", OSM.toString(), "--out", link.toString());
        assertThat(r.exit()).as(r.err()).isZero();
        assertThat(Files.isSymbolicLink(link)).isTrue();
        assertThat(Files.size(dir.resolve("v2.rrg"))).isEqualTo(Files.size(graph));
    }

    @Test
    void importToAFullDeviceSaysSoAndLeavesTheDevice() throws Exception {
        // a copy of /dev/full (character device 1,7), so the real one is never at risk
        Path full = dir.resolve("full");
        org.junit.jupiter.api.Assumptions.assumeTrue(new ProcessBuilder("mknod", full.toString(), "c", "1", "7")
                .start().waitFor() == 0, "may create device nodes");
        CliRun.Run r = CliRun.run("import", "--osm", OSM.toString(), "--out", full.toString());
        assertThat(r.err()).endsWith("error: graph file " + full + ": cannot write to it: No space left on device"
                + System.lineSeparator());
        assertThat(r.exit()).isEqualTo(2);
        assertThat(Files.isRegularFile(full)).isFalse();
    }

    @Test
    void classesIntoAMissingDirectoryAreRefusedBeforeAnyWork() {
        Path out = dir.resolve("nodir/classes.tif");
        CliRun.Run r = CliRun.run("preprocess", "--osm", OSM.toString(), "--classes-from-osm", "--dem",
                ROOT.resolve("../shared/data/north-bayreuth_srtm3_dem.tif").normalize().toString(), "--write-classes",
                out.toString(), "--out", dir.resolve("pp.rrg").toString());
        assertRefused(r, "--write-classes " + out + ": directory " + dir.resolve("nodir") + " does not exist;"
                + " create it first or choose another output path");
    }

    @Test
    void twoOutputsOfOneFileAreRefused() {
        Path same = dir.resolve("route.out");
        assertRefused(CliRun.run("route", "--graph", graph.toString(), "--from", DemoCommand.START, "--to",
                DemoCommand.DESTINATION, "--geojson", same.toString(), "--gpx", same.toString()), "--gpx " + same
                + " is the same file as --geojson " + same + "; give each output its own path");
    }

    @Test
    void binaryPairsFileIsRefusedBeforeTheGraphIsImportedOrRead() throws IOException {
        byte[] junk = new byte[3000];
        new Random(5).nextBytes(junk);
        Path bin = Files.write(dir.resolve("early-bin.csv"), junk);
        String notText = "pairs file " + bin + " is not text (not UTF-8); give a CSV file with lines"
                + " id,lat1,lon1,lat2,lon2";
        // no such graph: were the graph read first, the refusal would name the graph instead
        Path noGraph = dir.resolve("not-written.rrg");
        for (String bench : new String[] {"routing", "alternatives"}) {
            assertRefused(CliRun.run("bench", bench, "--graph", noGraph.toString(), "--pairs-file", bin.toString()),
                    notText);
        }
        // with --osm, the import (and its import_s figure on standard output) would come first
        CliRun.Run r = CliRun.run("bench", "routing", "--osm", OSM.toString(), "--pairs-file", bin.toString());
        assertRefused(r, notText);
        assertThat(r.out()).isEmpty();
    }

    @Test
    void pairsFileWithAnUnusablePointIsRefusedBeforeTheGraphIsRead() throws IOException {
        Path csv = Files.writeString(dir.resolve("nan-pairs.csv"), "id,lat1,lon1,lat2,lon2\n1,50.03,11.56,49.98,11.49"
                + "\n2,NaN,11.56,49.98,11.49\n");
        assertRefused(CliRun.run("bench", "routing", "--graph", dir.resolve("not-written.rrg").toString(),
                "--pairs-file", csv.toString()), csv + " line 3 'NaN,11.56': latitude and longitude must be numbers"
                + " in degrees, for example 50.03,11.56");
    }

    @Test
    void pairsFileLargerThanTheLimitIsRefusedBeforeItIsRead() throws IOException {
        Path big = Files.write(dir.resolve("big.csv"), new byte[(3 << 20) / 2]);
        System.setProperty("robustroute.limit.pairsFileMb", "1");
        try {
            assertRefused(CliRun.run("bench", "routing", "--graph", graph.toString(), "--pairs-file", big.toString()),
                    "pairs file " + big + " has 1.5 MiB, more than the limit of 1 MiB; if the file is right, raise"
                            + " the limit with -Drobustroute.limit.pairsFileMb=N (for the robustroute launcher in"
                            + " ROBUSTROUTE_JAVA_OPTS)");
        } finally {
            System.clearProperty("robustroute.limit.pairsFileMb");
        }
    }

    @Test
    void absurdTopSpeedInRoutingYamlIsRefused() throws IOException {
        Path cfg = Files.createDirectories(dir.resolve("fast-config"));
        Files.writeString(cfg.resolve("routing.yaml"), "algorithm: bidijkstra\ntop_speed_kmh: 1e308\n"
                + "offroad_speed_kmh: 30\nsnap_max_distance_m: 1000\n");
        assertRefused(CliRun.run("route", "--config", cfg.toString(), "--graph", graph.toString(), "--from",
                DemoCommand.START, "--to", DemoCommand.DESTINATION), cfg.resolve("routing.yaml") + ": field"
                + " 'top_speed_kmh' is 1.0E308, outside the allowed range 1 .. 300 km/h");
    }
}
