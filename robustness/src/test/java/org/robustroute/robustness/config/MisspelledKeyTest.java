package org.robustroute.robustness.config;

import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.graph.config.ConfigFixtures;
import org.robustroute.robustness.exposure.ThreatReader;
import org.robustroute.robustness.sim.SimulationConfig;

/** Every robustness config loader refuses a misspelled key with the file, its line and the key meant. */
class MisspelledKeyTest {
    @TempDir
    Path dir;

    private int misspell(String file, String find, String replace) throws IOException {
        return ConfigFixtures.writeChanged(dir, file, find, replace);
    }

    private String unknown(String file, String field, int line, String meant) {
        return dir.resolve(file) + ": unknown field '" + field + "' at line " + line + "; did you mean " + meant
                + "? Allowed fields here: ";
    }

    @Test
    void surfacesNameLineAndSuggestion() throws IOException {
        int line = misspell("surfaces.yaml", "threshold_rain_24h_mm:", "treshold_rain_24h_mm:");
        assertThatThrownBy(() -> ModelSettings.load(new ConfigSource(dir))).isInstanceOf(DataException.class)
                .hasMessageStartingWith(unknown("surfaces.yaml", "wetness.treshold_rain_24h_mm", line,
                        "threshold_rain_24h_mm"));
    }

    @Test
    void iceNamesLineAndSuggestion() throws IOException {
        int line = misspell("ice.yaml", "thickness_sigma_cm:", "thickness_sigma:");
        assertThatThrownBy(() -> ModelSettings.load(new ConfigSource(dir)))
                .hasMessageStartingWith(unknown("ice.yaml", "thickness_sigma", line, "thickness_sigma_cm"));
    }

    @Test
    void robustnessNamesLineAndSuggestion() throws IOException {
        int line = misspell("robustness.yaml", "line_of_sight_step_m:", "line_of_sigth_step_m:");
        assertThatThrownBy(() -> ModelSettings.load(new ConfigSource(dir)))
                .hasMessageStartingWith(unknown("robustness.yaml", "exposure.line_of_sigth_step_m", line,
                        "line_of_sight_step_m"));
    }

    @Test
    void soilsNameLineAndSuggestion() throws IOException {
        int line = misspell("soils.yaml", "top_layer_m:", "top_layer:");
        assertThatThrownBy(() -> SoilCatalog.load(new ConfigSource(dir)))
                .hasMessageStartingWith(unknown("soils.yaml", "top_layer", line, "top_layer_m"));
    }

    @Test
    void vehicleNamesLineAndSuggestion() throws IOException {
        int line = misspell("vehicles/radar-truck.yaml", "tyre_pressure_kpa:", "tire_pressure_kpa:");
        assertThatThrownBy(() -> VehicleLoader.load(new ConfigSource(dir), "radar-truck"))
                .hasMessageStartingWith(unknown("vehicles/radar-truck.yaml", "tire_pressure_kpa", line,
                        "tyre_pressure_kpa"));
    }

    @Test
    void weatherNamesLineAndSuggestion() throws IOException {
        int line = misspell("weather/after-rain.yaml", "rain_24h_mm:", "rain_24_mm:");
        assertThatThrownBy(() -> WeatherLoader.load(new ConfigSource(dir), "after-rain"))
                .hasMessageStartingWith(unknown("weather/after-rain.yaml", "rain_24_mm", line, "rain_24h_mm"));
    }

    @Test
    void simulationNamesLineAndSuggestion() throws IOException {
        int line = misspell(SimulationConfig.FILE, "histogram_bins:", "histogram_bin:");
        assertThatThrownBy(() -> SimulationConfig.load(new ConfigSource(dir)))
                .hasMessageStartingWith(unknown(SimulationConfig.FILE, "histogram_bin", line, "histogram_bins"));
    }

    @Test
    void threatPropertyIsRefusedWithTheFeatureAndSuggestion() {
        String json = "{\"type\": \"FeatureCollection\", \"features\": [{\"type\": \"Feature\", \"geometry\":"
                + " {\"type\": \"Point\", \"coordinates\": [11.5, 50.0]}, \"properties\": {\"kind\": \"radar\","
                + " \"range_m\": 500, \"rate_per_minute\": 1}}]}";
        assertThatThrownBy(() -> new ThreatReader(2).read(new ByteArrayInputStream(json.getBytes(
                StandardCharsets.UTF_8)), "t.geojson")).isInstanceOf(DataException.class)
                .hasMessage("t.geojson: feature 0 (Point): unknown property 'rate_per_minute'; did you mean"
                        + " rate_per_min? Allowed properties: name, kind, range_m, rate_per_min, height_m");
    }

    @Test
    void threatFileWithADuplicatePropertyIsRefusedAtItsLine() {
        String json = "{\"type\": \"FeatureCollection\", \"features\": [{\"type\": \"Feature\",\n\"geometry\":"
                + " {\"type\": \"Point\", \"coordinates\": [11.5, 50.0]},\n\"properties\": {\"kind\": \"radar\","
                + " \"kind\": \"eye-linear\"}}]}";
        assertThatThrownBy(() -> new ThreatReader(2).read(new ByteArrayInputStream(json.getBytes(
                StandardCharsets.UTF_8)), "t.geojson"))
                .hasMessageStartingWith("t.geojson: not valid JSON at line 3, column ")
                .hasMessageEndingWith(": Duplicate field 'kind'");
    }
}
