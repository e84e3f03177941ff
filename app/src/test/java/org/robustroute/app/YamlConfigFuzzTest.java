package org.robustroute.app;

import com.code_intelligence.jazzer.junit.DictionaryEntries;
import com.code_intelligence.jazzer.junit.FuzzTest;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.Consumer;
import org.junit.jupiter.api.Timeout;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.graph.alt.AlternativeConfig;
import org.robustroute.graph.fuzz.FuzzChecks;
import org.robustroute.graph.osm.RoadConfig;
import org.robustroute.graph.routing.RoutingConfig;
import org.robustroute.robustness.config.ModelSettings;
import org.robustroute.robustness.config.SoilCatalog;
import org.robustroute.robustness.config.VehicleLoader;
import org.robustroute.robustness.config.WeatherLoader;
import org.robustroute.robustness.sim.SimulationConfig;
import org.robustroute.terrain.OsmLandcover;
import org.robustroute.terrain.TerrainParams;

/**
 * Coverage-guided fuzzing of every YAML config file's loader: any input in place of a config file gives settings
 * or a one-line refusal, within the time limit. The first line of an input ({@code # roads.yaml}) says which file
 * it stands for, so that the seeds (the packaged files with that line) keep their loader while mutated; without
 * such a line the input's length picks one. {@code mvn test -Pfuzz -pl app -am -Dfuzz.test=YamlConfigFuzzTest}
 * fuzzes.
 */
class YamlConfigFuzzTest {
    /** Config file (relative to the config directory) and the loader that reads it. */
    private static final Map<String, Consumer<ConfigSource>> LOADERS = new LinkedHashMap<>();

    static {
        LOADERS.put("roads.yaml", cs -> {
            RoadConfig.load(cs);
            RoadConfig.loadSurfaces(cs);
        });
        LOADERS.put("routing.yaml", RoutingConfig::load);
        LOADERS.put("alternatives.yaml", AlternativeConfig::load);
        LOADERS.put("simulation.yaml", SimulationConfig::load);
        LOADERS.put("terrain.yaml", TerrainParams::load);
        LOADERS.put("landcover.yaml", OsmLandcover::load);
        LOADERS.put("soils.yaml", SoilCatalog::load);
        LOADERS.put("surfaces.yaml", ModelSettings::load);
        LOADERS.put("ice.yaml", ModelSettings::load);
        LOADERS.put("robustness.yaml", ModelSettings::load);
        LOADERS.put("vehicles/fuzz.yaml", cs -> VehicleLoader.load(cs, "fuzz"));
        LOADERS.put("weather/fuzz.yaml", cs -> WeatherLoader.load(cs, "fuzz"));
    }

    private static final List<String> FILES = List.copyOf(LOADERS.keySet());

    @FuzzTest
    @Timeout(30)
    @DictionaryEntries({": ", "  - ", "[", "]", "{", "}", "#", ".nan", ".inf", "-.inf", "~", "null", "&a",
        "*a", "<<: *a", "!!binary", "!!str", "---", "...", "'", "\"", "|", ">", "0x1F", "1e308", "yes", "no"})
    void configFileGivesSettingsOrARefusal(byte[] data) {
        String file = FILES.get(data.length % FILES.size());
        int eol = indexOf(data, (byte) '\n');
        if (data.length > 2 && data[0] == '#' && eol > 0) {
            String named = new String(data, 1, eol - 1, StandardCharsets.UTF_8).trim();
            file = LOADERS.containsKey(named) ? named : file;
        }
        Path dir = FuzzChecks.emptyDirectory("config");
        try {
            Files.createDirectories(dir.resolve(file).getParent());
            Files.write(dir.resolve(file), data);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        try {
            LOADERS.get(file).accept(new ConfigSource(dir));
        } catch (DataException e) {
            FuzzChecks.assertRefusal(e);
        }
    }

    private static int indexOf(byte[] b, byte c) {
        for (int i = 0; i < b.length; i++) {
            if (b[i] == c) {
                return i;
            }
        }
        return -1;
    }
}
