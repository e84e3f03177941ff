package org.robustroute.app.sim;

import org.robustroute.app.cli.CliRun;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.graph.EdgeAttributes;
import org.robustroute.graph.GraphBuilder;
import org.robustroute.graph.GraphFile;
import org.robustroute.graph.NodeKind;
import org.robustroute.graph.RoadClass;

/**
 * {@code robustroute simulate} and {@code bench simulate} end to end on a small river town written as a graph file
 * (x east, y north in metres; all streets two-way residential at 50 km/h, the parallel street D-E at 30 km/h):
 * <pre>
 *   A(0,400) ---- B(500,400)
 *   |             |
 *   D(0,300) ---- E(500,300) ------------ F(2000,300)
 *                 | bridge                | far bridge
 *                 G(500,0) --- H(1000,0) -- K(2000,0)
 *                              | spur
 *                              T(1000,-300)
 * </pre>
 */
class SimulateCommandTest {
    static final Path ROOT = Path.of(System.getProperty("robustroute.root", "."));
    static final double LAT0 = 50.0;
    static final double LON0 = 11.5;
    static final double DLAT = 1 / 111_195.0;
    static final double DLON = 1 / (111_195.0 * Math.cos(Math.toRadians(LAT0)));
    static final String FROM = ll(0, 400);
    static final String TO = ll(1000, -300);
    static final ObjectMapper JSON = new ObjectMapper();

    @TempDir
    static Path dir;
    static Path graph;


    static String ll(double x, double y) {
        return (LAT0 + y * DLAT) + "," + (LON0 + x * DLON);
    }

    static CliRun.Run run(String... args) {
        return CliRun.run(args);
    }

    static CliRun.Run simulate(String... extra) {
        List<String> args = new ArrayList<>(List.of("simulate", "--graph", graph.toString(), "--from", FROM, "--to", TO,
                "--config", ROOT.resolve("config").toString()));
        args.addAll(List.of(extra));
        return run(args.toArray(new String[0]));
    }

    @BeforeAll
    static void town() {
        GraphBuilder b = new GraphBuilder();
        int a = node(b, 0, 400);
        int bb = node(b, 500, 400);
        int d = node(b, 0, 300);
        int e = node(b, 500, 300);
        int f = node(b, 2000, 300);
        int g = node(b, 500, 0);
        int h = node(b, 1000, 0);
        int k = node(b, 2000, 0);
        int t = node(b, 1000, -300);
        int[][] streets = {{a, bb, 50}, {a, d, 50}, {d, e, 30}, {bb, e, 50}, {e, g, 50}, {e, f, 50}, {f, k, 50},
                {g, h, 50}, {h, k, 50}, {h, t, 50}};
        for (int i = 0; i < streets.length; i++) {
            EdgeAttributes at = new EdgeAttributes();
            at.roadClass = RoadClass.RESIDENTIAL;
            at.speedKmh = streets[i][2];
            at.osmWayId = 100 + i;
            b.addEdge(streets[i][0], streets[i][1], at, null);
            b.addEdge(streets[i][1], streets[i][0], at, null);
        }
        graph = dir.resolve("town.rrg");
        GraphFile.write(b.build(), graph);
    }

    static int node(GraphBuilder b, double x, double y) {
        return b.addNode(LAT0 + y * DLAT, LON0 + x * DLON, Float.NaN, NodeKind.ROAD);
    }

    @Test
    void simulateWritesTheReportTheGeoJsonAndTheHistogram() throws IOException {
        Path report = dir.resolve("report.json");
        Path geo = dir.resolve("sim.geojson");
        Path png = dir.resolve("hist.png");
        CliRun.Run r = simulate("--out", report.toString(), "--geojson", geo.toString(), "--histogram", png.toString(),
                "--threads", "2");
        assertThat(r.exit()).as(r.err()).isZero();
        assertThat(r.out()).contains("roadblock simulation: discovered model, radius 30 m, a point every 50 m")
                .contains("best: 1.70 km");

        JsonNode root = JSON.readTree(report.toFile());
        assertThat(root.get("settings").get("model").asText()).isEqualTo("discovered");
        assertThat(root.get("settings").get("tolerance_s").asDouble()).isEqualTo(900);
        JsonNode route = root.get("routes").get(0);
        assertThat(route.get("label").asText()).isEqualTo("best");
        assertThat(route.get("samples")).hasSize(35);
        JsonNode stats = route.get("statistics");
        assertThat(stats.get("points").asInt()).isEqualTo(35);
        assertThat(stats.get("cut_points").asInt()).isPositive();
        assertThat(stats.get("reroutability").asDouble()).isBetween(0.5, 1.0);
        assertThat(stats.get("histogram").get("counts")).hasSize(20);
        JsonNode index = route.get("robustness_index");
        assertThat(index.get("factors").get(0).get("name").asText()).isEqualTo("reroute");
        assertThat(index.get("value").asDouble()).isEqualTo(stats.get("reroutability").asDouble());
        // a cut is flagged, never a large number
        JsonNode cut = null;
        JsonNode bridge = null;
        for (JsonNode s : route.get("samples")) {
            if (s.get("cut").asBoolean()) {
                cut = s;
            }
            double along = s.get("along_m").asDouble();
            if (along > 700 && along < 800) {
                bridge = s;
            }
        }
        assertThat(cut).isNotNull();
        assertThat(cut.get("penalty_s").isNull()).isTrue();
        assertThat(cut.get("colour").isNull()).isTrue();
        assertThat(cut.get("colour_hex").asText()).isEqualTo("#e000e0");
        assertThat(bridge.get("penalty_s").asDouble()).isBetween(140.0, 150.0);
        assertThat(bridge.get("closed_edges")).hasSize(2);
        JsonNode stretch = route.get("stretches").get(bridge.get("stretch").asInt());
        assertThat(stretch.get("detour").get("coordinates").size()).isGreaterThan(3);
        assertThat(root.get("worst_finite_penalty_s").asDouble()).isGreaterThanOrEqualTo(
                bridge.get("penalty_s").asDouble());

        JsonNode fc = JSON.readTree(geo.toFile());
        assertThat(fc.get("type").asText()).isEqualTo("FeatureCollection");
        int stretches = 0;
        int detours = 0;
        for (JsonNode f : fc.get("features")) {
            assertThat(f.get("geometry").get("type").asText()).isEqualTo("LineString");
            assertThat(f.get("geometry").get("coordinates").size()).isGreaterThanOrEqualTo(2);
            String kind = f.get("properties").get("kind").asText();
            if (kind.equals("stretch")) {
                stretches++;
                assertThat(f.get("properties").has("colour")).isTrue();
                // the exported stroke is the colour the map layer gives the same penalty and worst
                JsonNode p = f.get("properties");
                double penalty = p.get("cut").asBoolean() ? Double.POSITIVE_INFINITY : p.get("penalty_s").asDouble();
                java.awt.Color layer = org.robustroute.app.gui.layer.PenaltyColours.of(penalty,
                        root.get("worst_finite_penalty_s").asDouble());
                assertThat(p.get("stroke").asText()).isEqualTo(
                        String.format("#%02x%02x%02x", layer.getRed(), layer.getGreen(), layer.getBlue()));
            } else {
                assertThat(kind).isEqualTo("detour");
                detours++;
            }
        }
        assertThat(stretches).isEqualTo(route.get("stretches").size());
        assertThat(detours).isPositive();

        BufferedImage img = ImageIO.read(png.toFile());
        assertThat(img.getWidth()).isEqualTo(900);
        assertThat(img.getHeight()).isEqualTo(500);
        try (var files = Files.list(dir)) {
            assertThat(files.map(p -> p.getFileName().toString())).noneMatch(n -> n.endsWith(".tmp"));
        }
    }

    @Test
    void weatherAndVehicleSelectTheConditionsModel() throws IOException {
        Path report = dir.resolve("wet.json");
        CliRun.Run r = simulate("--weather", "after-rain", "--vehicle", "radar-truck", "--out", report.toString());
        assertThat(r.exit()).as(r.err()).isZero();
        JsonNode root = JSON.readTree(report.toFile());
        assertThat(root.get("weighting").asText()).isEqualTo("conditions(radar-truck, after-rain)");
        JsonNode factors = root.get("routes").get(0).get("robustness_index").get("factors");
        List<String> names = new ArrayList<>();
        factors.forEach(f -> names.add(f.get("name").asText()));
        assertThat(names).contains("slope", "bearing", "reroute");
        assertThat(Files.getPosixFilePermissions(report)).contains(
                java.nio.file.attribute.PosixFilePermission.OTHERS_READ);
        CliRun.Run bad = simulate("--weather", "monsoon", "--out", report.toString());
        assertThat(bad.exit()).isEqualTo(2);
        assertThat(bad.err()).startsWith("error: ").contains("monsoon");
    }

    @Test
    void randomSamplingReportsTheMeanWithAConfidenceInterval() throws IOException {
        Path report = dir.resolve("random.json");
        CliRun.Run r = simulate("--random", "300", "--seed", "7", "--model", "known", "--out", report.toString());
        assertThat(r.exit()).as(r.err()).isZero();
        assertThat(r.out()).contains("300 random points per route (seed 7)").contains("mean penalty 95 % CI: ");
        JsonNode root = JSON.readTree(report.toFile());
        assertThat(root.get("settings").get("sampling").asText()).isEqualTo("random");
        assertThat(root.get("settings").get("model").asText()).isEqualTo("known");
        JsonNode ci = root.get("routes").get(0).get("statistics").get("mean_penalty_ci95_s");
        double mean = root.get("routes").get(0).get("statistics").get("mean_penalty_s").asDouble();
        assertThat(ci.get(0).asDouble()).isLessThan(mean);
        assertThat(ci.get(1).asDouble()).isGreaterThan(mean);
    }

    @Test
    void fastAndNaiveReportsAgree() throws IOException {
        Path fast = dir.resolve("fast.json");
        Path naive = dir.resolve("naive.json");
        assertThat(simulate("--out", fast.toString(), "--spacing", "20").exit()).isZero();
        assertThat(simulate("--out", naive.toString(), "--spacing", "20", "--method", "naive").exit()).isZero();
        JsonNode a = JSON.readTree(fast.toFile()).get("routes").get(0).get("samples");
        JsonNode b = JSON.readTree(naive.toFile()).get("routes").get(0).get("samples");
        assertThat(a).hasSize(b.size());
        for (int i = 0; i < a.size(); i++) {
            assertThat(a.get(i).get("cut").asBoolean()).isEqualTo(b.get(i).get("cut").asBoolean());
            if (!a.get(i).get("cut").asBoolean()) {
                assertThat(a.get(i).get("penalty_s").asDouble()).isCloseTo(b.get(i).get("penalty_s").asDouble(),
                        org.assertj.core.api.Assertions.within(1e-3));
            }
        }
    }

    @Test
    void badOptionsGiveOneLineErrors() {
        CliRun.Run model = simulate("--out", dir.resolve("x.json").toString(), "--model", "psychic");
        assertThat(model.exit()).isEqualTo(2);
        assertThat(model.err().strip()).isEqualTo("error: unknown penalty model 'psychic'; use discovered or known");
        CliRun.Run both = simulate("--out", dir.resolve("x.json").toString(), "--spacing", "20", "--random", "10");
        assertThat(both.exit()).isEqualTo(2);
        assertThat(both.err()).contains("mutually exclusive");
        Path missing = dir.resolve("no-such-dir").resolve("r.json");
        CliRun.Run out = simulate("--out", missing.toString());
        assertThat(out.exit()).isEqualTo(2);
        // checked before the simulation runs
        assertThat(out.err().strip()).isEqualTo("error: --out " + missing + ": directory " + missing.getParent()
                + " does not exist; create it first or choose another output path");
        CliRun.Run radius = simulate("--out", dir.resolve("x.json").toString(), "--radius", "-3");
        assertThat(radius.err().strip()).isEqualTo(
                "error: --radius -3 is outside the allowed range 0 .. 10000 m; see 'robustroute simulate --help'");
    }

    @Test
    void benchSimulatePrintsJsonLinesAndTheMethodsAgree() {
        CliRun.Run r = run("bench", "simulate", "--graph", graph.toString(), "--from", FROM, "--to", TO, "--repeat", "1",
                "--config", ROOT.resolve("config").toString());
        assertThat(r.exit()).as(r.err()).isZero();
        List<String> lines = r.out().lines().toList();
        assertThat(lines).allMatch(l -> l.startsWith("{\"bench\":\"simulate\""));
        assertThat(lines).anyMatch(l -> l.contains("\"metric\":\"penalties_agree\",\"value\":true"));
        assertThat(lines).anyMatch(l -> l.contains("\"metric\":\"speedup\""));
        assertThat(lines).anyMatch(l -> l.contains("\"metric\":\"fast_threads_s\",\"threads\":2"));
    }

    @Test
    void alternativesAreSimulatedEachWithItsOwnPointsAndFigures() throws IOException {
        Path report = dir.resolve("alternatives.json");
        // from F to G the two bridges give two routes of 1800 m each, sharing no street: E-G and the far bridge F-K
        CliRun.Run r = run("simulate", "--graph", graph.toString(), "--from", ll(2000, 300), "--to", ll(500, 0),
                "--config", ROOT.resolve("config").toString(), "--alternatives", "2", "--out", report.toString());
        assertThat(r.exit()).as(r.err()).isZero();
        JsonNode routes = JSON.readTree(report.toFile()).get("routes");
        List<String> labels = new ArrayList<>();
        routes.forEach(x -> labels.add(x.get("label").asText()));
        assertThat(labels).as(r.out()).containsExactly("best", "alternative 1");
        double bestCost = routes.get(0).get("cost_s").asDouble();
        for (JsonNode x : routes) {
            assertThat(x.get("cost_s").asDouble()).isCloseTo(bestCost, org.assertj.core.api.Assertions.within(1.0));
            assertThat(x.get("length_m").asDouble()).isCloseTo(1800, org.assertj.core.api.Assertions.within(20.0));
            // a point every 50 m along the route's own length
            double lengthM = x.get("length_m").asDouble();
            assertThat(x.get("points").asInt()).isEqualTo((int) Math.max(1, Math.ceil(lengthM / 50 - 1e-9)));
            assertThat(x.get("samples")).hasSize(x.get("points").asInt());
            assertThat(r.out()).contains(x.get("label").asText() + ": ");
        }
        // half way (925 m along) one route runs on F-E, 300 m north of the other on K-H: different bridges
        assertThat(routes.get(0).get("samples").get(18).get("lat").asDouble())
                .isNotEqualTo(routes.get(1).get("samples").get(18).get("lat").asDouble());
    }
}
