package org.robustroute.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code route --vehicle --weather --threats} on a merged North Bayreuth graph (part of the study area). */
class RouteConditionsCommandTest {
    static final Path ROOT = Path.of(System.getProperty("robustroute.root", "."));
    static final Path DATA = ROOT.resolve("../shared/data").normalize();
    // the two points of ConditionsNorthBayreuthTest: the dry route cuts across fields
    static final String FROM = "50.00682,11.55284";
    static final String TO = "50.01682,11.52331";

    @TempDir
    static Path dir;
    static Path graph;

    @BeforeAll
    static void preprocessPartOfNorthBayreuth() {
        assertThat(DATA.resolve("north-bayreuth.osm.pbf")).as("the North Bayreuth data set must lie in %s", DATA)
                .exists();
        graph = dir.resolve("nb-part.rrg");
        CliRun.Run r = TrafficabilityCommandTest.run("preprocess",
                "--osm", DATA.resolve("north-bayreuth.osm.pbf").toString(),
                "--dem", DATA.resolve("north-bayreuth_srtm3_dem.tif").toString(),
                "--classes", DATA.resolve("north-bayreuth_landclass_las.tif").toString(),
                "--bbox", "11.52,49.99,11.56,50.02", "--out", graph.toString(),
                "--config", ROOT.resolve("config").toString());
        assertThat(r.exit()).as(r.err()).isZero();
    }

    private static CliRun.Run route(String... extra) {
        String[] base = {"route", "--graph", graph.toString(), "--from", FROM, "--to", TO, "--config",
                ROOT.resolve("config").toString()};
        String[] args = new String[base.length + extra.length];
        System.arraycopy(base, 0, args, 0, base.length);
        System.arraycopy(extra, 0, args, base.length, extra.length);
        return TrafficabilityCommandTest.run(args);
    }

    @Test
    void weatherChangesTheRouteAndItsIndex() {
        CliRun.Run dry = route("--weather", "dry-summer");
        CliRun.Run wet = route("--weather", "after-rain");
        assertThat(dry.exit()).as(dry.err()).isZero();
        assertThat(wet.exit()).as(wet.err()).isZero();
        // dry fields at 18 % carry the truck with design q_f 5 times its MMP: the route is certain
        assertThat(dry.out()).contains("conditions(radar-truck, dry-summer)").contains("robustness index 1.000")
                .contains("bearing").contains("slope").contains("exposure");
        assertThat(wet.out()).contains("conditions(radar-truck, after-rain)").contains("robustness index");
        // dry ground carries the truck across the fields; wet ground does not, so the wet route keeps to roads
        assertThat(offRoadM(dry.out())).isGreaterThan(100);
        assertThat(offRoadM(wet.out())).isZero();
        assertThat(km(wet.out())).isGreaterThan(km(dry.out()));
        // calibrated bearing (MODELS.md section 1): the dry fields carry with design q_f 5 times the MMP, P 1 - 2e-8
        // per unit, so the dry route across them is as certain as the wet route on roads
        assertThat(factor(dry.out(), "bearing")).isEqualTo(1.0);
        assertThat(factor(wet.out(), "bearing")).isEqualTo(1.0);
        assertThat(factor(dry.out(), "success probability")).isEqualTo(1.0);
        assertThat(factor(wet.out(), "success probability")).isEqualTo(1.0);
    }

    /** @return the metres of the "off-road" lines of a printed route */
    private static double offRoadM(String out) {
        double m = 0;
        java.util.regex.Matcher x = java.util.regex.Pattern.compile("(?m)^\\s+off-road\\s+([0-9.]+) (k?m)$")
                .matcher(out);
        while (x.find()) {
            m += Double.parseDouble(x.group(1)) * (x.group(2).equals("km") ? 1000 : 1);
        }
        return m;
    }

    /** @return the route length of the first line, {@code route (...): 3.45 km, ...}, in km */
    private static double km(String out) {
        java.util.regex.Matcher x = java.util.regex.Pattern.compile("\\): ([0-9.]+) (k?m),").matcher(out);
        assertThat(x.find()).as(out).isTrue();
        return Double.parseDouble(x.group(1)) / (x.group(2).equals("km") ? 1 : 1000);
    }

    /** @return the value printed after the name, as in {@code bearing   0.913} or {@code robustness index 0.970} */
    private static double factor(String out, String name) {
        java.util.regex.Matcher x = java.util.regex.Pattern.compile("(?m)^\\s*" + name + "\\s+([0-9.]+)")
                .matcher(out);
        assertThat(x.find()).as(name + " in " + out).isTrue();
        return Double.parseDouble(x.group(1));
    }

    @Test
    void defaultRouteUnderConditionsIsTheFastestReachingTheTargetAndShowsItsSuccessProbability() throws Exception {
        Path out = dir.resolve("default.geojson");
        CliRun.Run r = route("--weather", "dry-summer", "--geojson", out.toString());
        assertThat(r.exit()).as(r.err()).isZero();
        assertThat(r.out()).contains("route (conditions(radar-truck, dry-summer), robust enough):")
                .containsPattern("success probability 1\\.000 reaches the target 0\\.90")
                .containsPattern("success probability 1\\.000, robustness index 1\\.000");
        String json = java.nio.file.Files.readString(out);
        assertThat(json).contains("\"success_probability\"").contains("\"robustness_index\"")
                .contains("\"target_success_probability\"");
    }

    @Test
    void minSuccessOutsideZeroToOneIsOneLine() {
        CliRun.Run r = route("--weather", "dry-summer", "--min-success", "1.5");
        assertThat(r.exit()).isEqualTo(2);
        assertThat(r.err().strip()).isEqualTo("error: --min-success 1.5 is outside the allowed range 0 .. 1; see 'robustroute route --help'");
    }

    @Test
    void threatsAndVehicleByFile() {
        CliRun.Run r = route("--vehicle", ROOT.resolve("config/vehicles/tracked-carrier.yaml")
                .toString(), "--threats", ROOT.resolve("testdata/threats/bayreuth-study-area-threats.geojson").toString());
        assertThat(r.exit()).as(r.err()).isZero();
        assertThat(r.out()).contains("conditions(tracked-carrier, dry-summer)").contains("exposure");
    }

    @Test
    void badThreatFileIsOneLine() {
        CliRun.Run r = route("--threats", dir.resolve("missing.geojson").toString());
        assertThat(r.exit()).isEqualTo(2);
        assertThat(r.err().strip()).isEqualTo("error: threat file " + dir.resolve("missing.geojson") + " not found");
    }

    @Test
    void benchWeightingPrintsOneJsonLinePerFigure() {
        CliRun.Run r = TrafficabilityCommandTest.run("bench", "weighting", "--graph",
                graph.toString(), "--rounds", "1", "--weather", "dry-summer", "after-rain", "--threats",
                ROOT.resolve("testdata/threats/bayreuth-study-area-threats.geojson").toString(), "--config",
                ROOT.resolve("config").toString());
        assertThat(r.exit()).as(r.err()).isZero();
        String[] lines = r.out().strip().split("\\R");
        assertThat(lines).hasSize(4);
        assertThat(lines[0]).startsWith("{\"bench\":\"weighting\",\"metric\":\"build_ms\",\"value\":")
                .contains("\"weather\":\"dry-summer\"");
        assertThat(lines[2]).contains("build_with_threats_ms");
        assertThat(lines[3]).contains("weight_read_ns");
    }
}
