package org.robustroute.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A weight limit on the real data: the Historische Brücke (way 257617427, maxweight 12) over the Roter Main carries
 * a 6 t vehicle but not the 15 t radar truck, which takes the B 85 instead; the route says which limit it passed,
 * with the margin, also when it is the default robust route of {@code route --weather}.
 */
class WeightLimitRouteNorthBayreuthTest {
    private static final Path ROOT = TrafficabilityCommandTest.ROOT;
    private static final String FROM = "49.97915,11.5198";
    private static final String TO = "49.97900,11.5208";

    @TempDir
    static Path dir;
    static Path graph;
    static Path light;

    @BeforeAll
    static void importRoadsAndWriteALightVehicle() throws IOException {
        graph = dir.resolve("nb-roads.rrg");
        CliRun.Run r = CliRun.run("import", "--osm",
                ROOT.resolve("../shared/data/north-bayreuth.osm.pbf").normalize().toString(), "--out", graph.toString());
        assertThat(r.exit()).as(r.err()).isZero();
        light = dir.resolve("van.yaml");
        String truck = Files.readString(ROOT.resolve("config/vehicles/radar-truck.yaml"));
        Files.writeString(light, truck.replaceFirst("(?m)^name: .*$", "name: van")
                .replaceFirst("(?m)^mass_kg: .*$", "mass_kg: 6000")
                .replaceFirst("(?m)^axle_loads_kg: .*$", "axle_loads_kg: [2000, 2000, 2000]"));
    }

    private static CliRun.Run route(String vehicle) {
        return CliRun.run("route", "--graph", graph.toString(), "--from", FROM, "--to", TO, "--vehicle", vehicle,
                "--weather", "dry-summer", "--config", ROOT.resolve("config").toString());
    }

    @Test
    void theTruckAvoidsTheTwelveTonneBridgeThatASixTonneVanCrossesAndSaysSo() {
        CliRun.Run truck = route("radar-truck");
        assertThat(truck.exit()).as(truck.err()).isZero();
        assertThat(truck.out()).doesNotContain("Historische Brücke").contains("B 85 Kulmbacher Straße");
        CliRun.Run van = route(light.toString());
        assertThat(van.exit()).as(van.err()).isZero();
        assertThat(van.out()).contains("robust enough").contains("Historische Brücke")
                .contains("road rules on the route for van:")
                .contains("Historische Brücke: maxweight 12 t, vehicle 6 t");
    }
}
