package org.robustroute.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class TrafficabilityCommandTest {
    static final Path ROOT = Path.of(System.getProperty("robustroute.root", "."));


    static CliRun.Run run(String... args) {
        return CliRun.run(args);
    }

    private static String config() {
        return ROOT.resolve("config").toString();
    }

    @Test
    void defaultTruckInDrySummer() {
        CliRun.Run r = run("trafficability", "--config", config());
        assertThat(r.exit()).as(r.err()).isZero();
        // Larminie's MMP of the 6x6 (the default pressure model), see SoilModelsTest
        assertThat(r.out()).contains("vehicle radar-truck: wheeled, 15000 kg, ground pressure 1119.2 kPa over a 0.370 m"
                        + " contact (mmp)")
                .contains("tipping angle 40.8 deg, ice needed 65.5 cm")
                .contains("weather dry-summer")
                // asphalt: atan(0.75) = 36.9 deg dry, atan(0.45) = 24.2 deg wet
                .containsPattern("asphalt\\s+0\\.75\\s+36\\.9\\s+0\\.45\\s+24\\.2\\s+36\\.9 deg as asphalt")
                .contains("soil black-soil: now 18.0 % moisture")
                .contains("bearing: terzaghi criterion, reliability form, an edge closes below P 0.05")
                .contains("soil black-soil: now 18.0 % moisture (saturation 39.2 %), frost depth 0 cm")
                // the edge threshold 0.05 is crossed at 29.45 % (BearingModelTest)
                .contains("stops carrying radar-truck at 29.45 % moisture (Terzaghi, P below 0.05)")
                // both criteria: the cone index one from the soil's RCI(w) against the truck's VCI1 (BearingModelTest)
                .contains("stops carrying radar-truck at 31.97 % moisture (cone index, RCI vs VCI 310 kPa, P below 0.05)")
                .contains("soil gypseous-soil");
    }

    @Test
    void frozenWeatherShowsSnowOffRoadAndFrozenGround() {
        CliRun.Run r = run("trafficability", "--config", config(), "--weather", "frozen", "--vehicle", "tracked-carrier");
        assertThat(r.exit()).as(r.err()).isZero();
        // Rowland's MMP of the tracks; 10 days at -8 C freeze 4 cm * sqrt(80) = 36 cm deep, below the 30 cm
        // bearing depth: frozen ground carries with 3000 kPa
        assertThat(r.out()).contains("vehicle tracked-carrier: tracked, 12300 kg, ground pressure 131.3 kPa")
                .contains("ground frozen")
                .containsPattern("offroad .* 8\\.5 deg as snow")
                .contains("soil black-soil: now 25.0 % moisture (saturation 39.2 %) (frozen), frost depth 36 cm, q_f 3000"
                        + " kPa, P 1.000 -> open");
    }

    @Test
    void badWeatherFileIsOneLineWithoutStackTrace(@TempDir Path tmp) throws Exception {
        Path w = tmp.resolve("w.yaml");
        Files.writeString(w, "season_moisture_pct: 20\nrain_24h_mm: -2\ntemperature_c: 5\n");
        CliRun.Run r = run("trafficability", "--config", config(), "--weather", w.toString());
        assertThat(r.exit()).isEqualTo(2);
        assertThat(r.err().strip()).isEqualTo("error: " + w + ": field 'rain_24h_mm' is -2, outside the allowed"
                + " range 0 .. 500 mm");
    }

    @Test
    void unknownVehicleIsNamed() {
        CliRun.Run r = run("trafficability", "--config", config(), "--vehicle", "hovercraft");
        assertThat(r.exit()).isEqualTo(2);
        assertThat(r.err()).startsWith("error: unknown vehicle 'hovercraft'").doesNotContain("Exception");
    }
}
