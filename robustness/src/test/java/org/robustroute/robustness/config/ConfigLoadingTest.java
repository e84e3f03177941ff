package org.robustroute.robustness.config;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.robustness.TestConfig;
import org.robustroute.robustness.Vehicle;
import org.robustroute.robustness.Weather;
import org.robustroute.robustness.index.CombinationMethod;
import org.robustroute.robustness.model.FrictionSurface;
import org.robustroute.robustness.model.Wetness;

class ConfigLoadingTest {
    @TempDir
    Path tmp;

    private Path write(String name, String text) throws IOException {
        Path p = tmp.resolve(name);
        Files.createDirectories(p.getParent());
        Files.writeString(p, text);
        return p;
    }

    /** A config directory that is the repository's config with one file replaced. */
    private ConfigSource overriding(String relative, String text) throws IOException {
        for (String f : new String[]{"surfaces.yaml", "soils.yaml", "ice.yaml", "robustness.yaml"}) {
            Files.copy(TestConfig.root().resolve("config").resolve(f), tmp.resolve(f));
        }
        write(relative, text);
        return new ConfigSource(tmp);
    }

    @Test
    void defaultRadarTruckHasTheFieldsOfModelsSection3() {
        Vehicle v = VehicleLoader.load(TestConfig.source(), "radar-truck");
        assertThat(v.massKg()).isEqualTo(15000);
        assertThat(v.axleLoadsKg()).containsExactly(5000, 5000, 5000);
        assertThat(v.kind()).isEqualTo(Vehicle.Kind.WHEELED);
        assertThat(v.pressureModel()).isEqualTo(Vehicle.PressureModel.MMP);
        assertThat(v.comHeightM()).isEqualTo(1.45);
        assertThat(v.trackWidthM()).isEqualTo(2.5);
        assertThat(v.topSpeedKmh()).isEqualTo(90);
        assertThat(v.offRoadSpeedKmh()).isEqualTo(30);
        assertThat(v.passable(2)).isTrue();
        assertThat(v.passable(3)).isTrue();
        assertThat(v.passable(11)).isTrue();
        assertThat(v.speedFactor(4)).isLessThan(v.speedFactor(2));
        assertThat(v.passable(5)).isFalse();
        assertThat(v.passable(6)).isFalse();
        // Larminie MMP of the 15 t 6x6 with the membrane deflection 34.95 mm: 1119.25 kPa (see SoilModelsTest)
        assertThat(v.contactPressure(TestConfig.settings().mmp()).pressureKpa()).isCloseTo(1119.25, within(0.01));
    }

    @Test
    void trackedVehicleLoadsByName() {
        Vehicle v = VehicleLoader.load(TestConfig.source(), "tracked-carrier");
        assertThat(v.kind()).isEqualTo(Vehicle.Kind.TRACKED);
        // Rowland MMP: 1.26 * 120.62 kN / (2 * 5 * 0.38 m * sqrt(0.152 m * 0.61 m)) = 131.35 kPa
        assertThat(v.contactPressure(TestConfig.settings().mmp()).pressureKpa()).isCloseTo(131.35, within(0.01));
        assertThat(v.passable(5)).isTrue();
    }

    @Test
    void vehicleLoadsFromAFilePath() throws IOException {
        String text = Files.readString(TestConfig.root().resolve("config/vehicles/radar-truck.yaml"))
                .replace("name: radar-truck", "name: my-truck");
        Path p = write("my.yaml", text);
        assertThat(VehicleLoader.load(TestConfig.source(), p.toString()).name()).isEqualTo("my-truck");
    }

    @Test
    void weatherPresetsOfModelsSection10() {
        Weather dry = WeatherLoader.load(TestConfig.source(), "dry-summer");
        assertThat(dry.seasonMoisturePct()).isEqualTo(18);
        assertThat(dry.rain24hMm()).isZero();
        assertThat(dry.temperatureC()).isEqualTo(20);
        Weather rain = WeatherLoader.load(TestConfig.source(), "after-rain");
        assertThat(rain.seasonMoisturePct()).isEqualTo(26);
        assertThat(rain.rain24hMm()).isEqualTo(15);
        assertThat(rain.temperatureC()).isEqualTo(12);
        Weather frozen = WeatherLoader.load(TestConfig.source(), "frozen");
        assertThat(frozen.temperatureC()).isEqualTo(-8);
        assertThat(frozen.daysBelowZero()).isEqualTo(10);
        assertThat(frozen.iceThicknessCm()).isEqualTo(70);
    }

    @Test
    void modelSettingsLoadWithTheDefaults() {
        ModelSettings s = TestConfig.settings();
        assertThat(s.friction().dry(FrictionSurface.ASPHALT)).isEqualTo(0.75);
        assertThat(s.friction().wet(FrictionSurface.OFFROAD)).isEqualTo(0.40);
        assertThat(s.wetness().model()).isEqualTo(Wetness.Model.THRESHOLD);
        assertThat(s.combination().method()).isEqualTo(CombinationMethod.GEOMETRIC_MEAN);
        assertThat(s.combination().weight("reroute")).isEqualTo(1);
        assertThat(s.goldAKgPerCm2()).isEqualTo(3.5);
        assertThat(s.soils().soilFor(2).name()).isEqualTo("black-soil");
        assertThat(s.soils().soils()).containsKeys("black-soil", "red-soil", "gypseous-soil");
    }

    @Test
    void negativeRainIsRefusedWithFileFieldAndRange() throws IOException {
        Path p = write("w.yaml", "season_moisture_pct: 20\nrain_24h_mm: -3\ntemperature_c: 10\n");
        assertThatThrownBy(() -> WeatherLoader.load(TestConfig.source(), p.toString()))
                .isInstanceOf(DataException.class)
                .hasMessage(p + ": field 'rain_24h_mm' is -3, outside the allowed range 0 .. 500 mm");
    }

    @Test
    void moistureOverHundredIsRefused() throws IOException {
        Path p = write("w.yaml", "season_moisture_pct: 120\nrain_24h_mm: 0\ntemperature_c: 10\n");
        assertThatThrownBy(() -> WeatherLoader.load(TestConfig.source(), p.toString()))
                .hasMessage(p + ": field 'season_moisture_pct' is 120, outside the allowed range 0 .. 100 %");
    }

    @Test
    void negativeIceIsRefused() throws IOException {
        Path p = write("w.yaml", "season_moisture_pct: 20\nrain_24h_mm: 0\ntemperature_c: -10\n"
                + "ice_thickness_cm: -1\n");
        assertThatThrownBy(() -> WeatherLoader.load(TestConfig.source(), p.toString()))
                .hasMessage(p + ": field 'ice_thickness_cm' is -1, outside the allowed range 0 .. 1000 cm");
    }

    @Test
    void missingFieldIsNamedWithItsRange() throws IOException {
        Path p = write("w.yaml", "season_moisture_pct: 20\ntemperature_c: 10\n");
        assertThatThrownBy(() -> WeatherLoader.load(TestConfig.source(), p.toString()))
                .hasMessage(p + ": missing field 'rain_24h_mm' (0 .. 500 mm)");
    }

    @Test
    void misspelledFieldIsRefusedNotIgnored() throws IOException {
        Path p = write("w.yaml", "season_moisture_pct: 20\nrain_24h: 3\nrain_24h_mm: 0\ntemperature_c: 10\n");
        assertThatThrownBy(() -> WeatherLoader.load(TestConfig.source(), p.toString()))
                .hasMessageStartingWith(p + ": unknown field 'rain_24h' at line 2; did you mean rain_24h_mm? Allowed"
                        + " fields here: name, season_moisture_pct, rain_24h_mm");
    }

    @Test
    void badWeatherFromTheDialogIsRefused() {
        Weather w = new Weather("x", 20, -1, 10, 0, 0, null);
        assertThatThrownBy(() -> WeatherLoader.validate(w))
                .hasMessage("weather field 'rain_24h_mm' is -1, outside the allowed range 0 .. 500 mm");
    }

    @Test
    void unknownPresetSaysWhereItLooked() {
        assertThatThrownBy(() -> WeatherLoader.load(TestConfig.source(), "monsoon"))
                .isInstanceOf(DataException.class)
                .hasMessageStartingWith("unknown weather preset 'monsoon': config file 'weather/monsoon.yaml' not"
                        + " found")
                .hasMessageEndingWith("; give a name of a file in config/weather/ or the path of a YAML file");
    }

    @Test
    void vehicleWithoutMassIsRefused() throws IOException {
        String text = Files.readString(TestConfig.root().resolve("config/vehicles/radar-truck.yaml"))
                .replace("mass_kg: 15000", "");
        Path p = write("v.yaml", text);
        assertThatThrownBy(() -> VehicleLoader.load(TestConfig.source(), p.toString()))
                .hasMessage(p + ": missing field 'mass_kg' (100 .. 200000 kg)");
    }

    @Test
    void axleLoadsMustAddUpToTheMass() throws IOException {
        String text = Files.readString(TestConfig.root().resolve("config/vehicles/radar-truck.yaml"))
                .replace("[5000, 5000, 5000]", "[5000, 5000, 4000]");
        Path p = write("v.yaml", text);
        assertThatThrownBy(() -> VehicleLoader.load(TestConfig.source(), p.toString()))
                .hasMessage(p + ": field 'axle_loads_kg' sums to 14000 kg but mass_kg is 15000 kg; the loads must"
                        + " add up to the mass (within 1 %)");
    }

    @Test
    void buildingsAreNeverPassable() throws IOException {
        String text = Files.readString(TestConfig.root().resolve("config/vehicles/radar-truck.yaml"))
                .replace("  2: 1.0 ", "  6: 1.0 ");
        Path p = write("v.yaml", text);
        assertThatThrownBy(() -> VehicleLoader.load(TestConfig.source(), p.toString()))
                .hasMessage(p + ": field 'land_classes.6' lists buildings, which no vehicle can drive through;"
                        + " remove it");
    }

    @Test
    void unknownSoilUnderALandClassIsRefused() throws IOException {
        String text = Files.readString(TestConfig.root().resolve("config/soils.yaml"))
                .replace("  3: black-soil", "  3: peat");
        ConfigSource src = overriding("soils.yaml", text);
        assertThatThrownBy(() -> ModelSettings.load(src))
                .hasMessage(tmp.resolve("soils.yaml") + ": field 'land_class_soil.3' names unknown soil 'peat';"
                        + " known soils: black-soil, red-soil, gypseous-soil");
    }

    @Test
    void unknownSurfaceIsRefused() throws IOException {
        String text = Files.readString(TestConfig.root().resolve("config/surfaces.yaml"))
                .replace("  ice:", "  mud:      { mu_dry: 0.3, mu_wet: 0.2 }\n  ice:");
        ConfigSource src = overriding("surfaces.yaml", text);
        assertThatThrownBy(() -> ModelSettings.load(src))
                .hasMessage(tmp.resolve("surfaces.yaml") + ": unknown field 'friction.mud' at line 9; allowed fields"
                        + " here: asphalt, concrete, gravel, offroad, snow, ice");
    }

    @Test
    void wetFrictionAboveDryIsRefused() throws IOException {
        String text = Files.readString(TestConfig.root().resolve("config/surfaces.yaml"))
                .replace("{ mu_dry: 0.75, mu_wet: 0.45 }", "{ mu_dry: 0.75, mu_wet: 0.9 }");
        ConfigSource src = overriding("surfaces.yaml", text);
        assertThatThrownBy(() -> ModelSettings.load(src))
                .hasMessage(tmp.resolve("surfaces.yaml") + ": field 'friction.asphalt.mu_wet' is 0.9, outside the"
                        + " allowed range 0.01 .. 0.75 (at most mu_dry)");
    }

    @Test
    void tableSoilPointsMustIncreaseInMoisture() throws IOException {
        String text = Files.readString(TestConfig.root().resolve("config/soils.yaml"))
                .replace("- [20, 95, 32]", "- [5, 95, 32]");
        ConfigSource src = overriding("soils.yaml", text);
        assertThatThrownBy(() -> ModelSettings.load(src))
                .hasMessage(tmp.resolve("soils.yaml") + ": field 'soils.red-soil.points[1]' has moisture 5 %, not"
                        + " above the previous point's 10 %; list points by increasing moisture");
    }

    @Test
    void brokenYamlNamesTheLine() throws IOException {
        Path p = write("w.yaml", "season_moisture_pct: 20\nrain_24h_mm: [0\n");
        assertThatThrownBy(() -> WeatherLoader.load(TestConfig.source(), p.toString()))
                .hasMessageStartingWith(p + ": not valid YAML at line");
    }

    @Test
    void weatherMayChooseTheContinuousWetnessModel() throws IOException {
        Path p = write("w.yaml", "season_moisture_pct: 20\nrain_24h_mm: 4\ntemperature_c: 10\n"
                + "wetness_model: continuous\n");
        assertThat(WeatherLoader.load(TestConfig.source(), p.toString()).wetnessModel())
                .isEqualTo(Wetness.Model.CONTINUOUS);
        Path bad = write("b.yaml", "season_moisture_pct: 20\nrain_24h_mm: 4\ntemperature_c: 10\n"
                + "wetness_model: soggy\n");
        assertThatThrownBy(() -> WeatherLoader.load(TestConfig.source(), bad.toString()))
                .hasMessage(bad + ": field 'wetness_model' is 'soggy'; allowed values: threshold, continuous");
    }

    @Test
    void coneIndexCriterionNeedsEverySoilsConeIndexAndTheVehicleCone(@org.junit.jupiter.api.io.TempDir Path d)
            throws IOException {
        org.robustroute.graph.ConfigSource cs = TestConfig.copyOfConfig(d);
        Path r = d.resolve("robustness.yaml");
        Files.writeString(r, Files.readString(r).replace("bearing_criterion: terzaghi", "bearing_criterion: cone_index"));
        ModelSettings s = ModelSettings.load(cs);
        assertThat(s.bearingCriterion()).isEqualTo(org.robustroute.robustness.model.BearingCriterion.CONE_INDEX);
        assertThat(s.soils().properties().get("black-soil").coneIndex().source()).startsWith("ILLUSTRATIVE");
        // a soil without its cone index is named
        Path soils = d.resolve("soils.yaml");
        String text = Files.readString(soils);
        int at = text.indexOf("    cone_index:");
        int end = text.indexOf("points:", at);
        end = text.indexOf('\n', end) + 1;
        Files.writeString(soils, text.substring(0, at) + text.substring(end));
        assertThatThrownBy(() -> ModelSettings.load(cs)).hasMessage(soils + ": soil 'black-soil' has no cone_index,"
                + " which bearing_criterion: cone_index of robustness.yaml needs; give its points or choose terzaghi");
        // a vehicle without its cone index is named
        Path v = write("novci.yaml", Files.readString(TestConfig.root().resolve("config/vehicles/radar-truck.yaml"))
                .replaceAll("vehicle_cone_index_kpa: 310", "# no vci"));
        Vehicle nv = VehicleLoader.load(TestConfig.source(), v.toString());
        assertThatThrownBy(() -> new org.robustroute.robustness.BearingModel(TestConfig.settings()
                .withBearingCriterion(org.robustroute.robustness.model.BearingCriterion.CONE_INDEX), nv))
                .hasMessageStartingWith("vehicle 'radar-truck' has no vehicle_cone_index_kpa");
    }

    @Test
    void coneIndexWithoutSourceIsRefused(@org.junit.jupiter.api.io.TempDir Path d) throws IOException {
        org.robustroute.graph.ConfigSource cs = TestConfig.copyOfConfig(d);
        Path soils = d.resolve("soils.yaml");
        String text = Files.readString(soils);
        int at = text.indexOf("      source:");
        int end = text.indexOf("      points:", at);
        Files.writeString(soils, text.substring(0, at) + text.substring(end));
        assertThatThrownBy(() -> ModelSettings.load(cs)).hasMessage(soils + ": field 'soils.black-soil.cone_index."
                + "source' is missing; name where the cone index points come from");
    }

    @Test
    void mellgrenPressureModelFromConfig() throws IOException {
        String text = Files.readString(TestConfig.root().resolve("config/vehicles/radar-truck.yaml"))
                .replace("pressure_model: mmp ", "pressure_model: mellgren ");
        Vehicle v = VehicleLoader.load(TestConfig.source(), write("m.yaml", text).toString());
        // 24517 N per wheel / (0.55 m * 0.37 m) = 120.47 kPa over the tyre width
        assertThat(v.contactPressure(TestConfig.settings().mmp()).pressureKpa()).isCloseTo(120.47, within(0.01));
        assertThat(v.contactPressure(TestConfig.settings().mmp()).widthM()).isEqualTo(0.37);
    }

    @Test
    void combinationMethodComesFromConfig() throws IOException {
        String text = Files.readString(TestConfig.root().resolve("config/robustness.yaml"))
                .replace("method: geometric_mean", "method: minimum");
        ConfigSource src = overriding("robustness.yaml", text);
        assertThat(ModelSettings.load(src).combination().method()).isEqualTo(CombinationMethod.MINIMUM);
        String bad = text.replace("method: minimum", "method: average");
        Files.writeString(tmp.resolve("robustness.yaml"), bad);
        assertThatThrownBy(() -> ModelSettings.load(src))
                .hasMessage(tmp.resolve("robustness.yaml") + ": field 'combination.method' is 'average'; allowed"
                        + " values: product, geometric_mean, minimum");
    }
}
