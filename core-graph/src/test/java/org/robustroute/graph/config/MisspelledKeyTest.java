package org.robustroute.graph.config;

import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.graph.alt.AlternativeConfig;
import org.robustroute.graph.osm.RoadConfig;
import org.robustroute.graph.routing.RoutingConfig;

/** Every core-graph config loader refuses a misspelled key with the file, its line and the key meant. */
class MisspelledKeyTest {
    @TempDir
    Path dir;

    private int misspell(Path dir, String file, String find, String replace) throws IOException {
        return ConfigFixtures.writeChanged(dir, file, find, replace);
    }

    @Test
    void routingConfigNamesLineAndSuggestion() throws IOException {
        int line = misspell(dir, RoutingConfig.FILE, "top_speed_kmh:", "top_sped_kmh:");
        assertThatThrownBy(() -> RoutingConfig.load(new ConfigSource(dir))).isInstanceOf(DataException.class)
                .hasMessageStartingWith(dir.resolve(RoutingConfig.FILE) + ": unknown field 'top_sped_kmh' at line "
                        + line + "; did you mean top_speed_kmh? Allowed fields here: algorithm, top_speed_kmh,");
    }

    @Test
    void alternativeConfigNamesLineAndSuggestion() throws IOException {
        int line = misspell(dir, AlternativeConfig.FILE, "max_candidate_checks:", "max_candidate_check:");
        assertThatThrownBy(() -> AlternativeConfig.load(new ConfigSource(dir))).isInstanceOf(DataException.class)
                .hasMessageStartingWith(dir.resolve(AlternativeConfig.FILE) + ": unknown field 'max_candidate_check'"
                        + " at line " + line + "; did you mean max_candidate_checks?");
    }

    @Test
    void roadConfigNamesLineAndSuggestionInsideAHighwayClass() throws IOException {
        int line = misspell(dir, RoadConfig.FILE, "{ speed_kmh: 70 }", "{ sped_kmh: 70 }");
        String expected = dir.resolve(RoadConfig.FILE) + ": unknown field 'highways.primary.sped_kmh' at line " + line
                + "; did you mean speed_kmh? Allowed fields here: speed_kmh, default_surface";
        assertThatThrownBy(() -> RoadConfig.load(new ConfigSource(dir))).isInstanceOf(DataException.class)
                .hasMessage(expected);
        assertThatThrownBy(() -> RoadConfig.loadSurfaces(new ConfigSource(dir))).hasMessage(expected);
    }

    @Test
    void misspelledHighwayClassIsSuggestedTheClass() throws IOException {
        int line = misspell(dir, RoadConfig.FILE, "secondary:", "secundary:");
        assertThatThrownBy(() -> RoadConfig.load(new ConfigSource(dir)))
                .hasMessageStartingWith(dir.resolve(RoadConfig.FILE) + ": unknown field 'highways.secundary' at line "
                        + line + "; did you mean secondary? Allowed fields here: motorway,");
    }
}
