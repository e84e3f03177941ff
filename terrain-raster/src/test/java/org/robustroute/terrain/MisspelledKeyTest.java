package org.robustroute.terrain;

import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.graph.config.ConfigFixtures;

/** The terrain config loaders refuse a misspelled key with the file, its line and the key meant. */
class MisspelledKeyTest {
    @TempDir
    Path dir;

    private int misspell(String file, String find, String replace) throws IOException {
        return ConfigFixtures.writeChanged(dir, file, find, replace);
    }

    @Test
    void terrainParamsNameLineAndSuggestion() throws IOException {
        int line = misspell(TerrainParams.FILE, "link_radius_diagonals:", "link_radius_diagonal:");
        assertThatThrownBy(() -> TerrainParams.load(new ConfigSource(dir))).isInstanceOf(DataException.class)
                .hasMessageStartingWith(dir.resolve(TerrainParams.FILE) + ": unknown field 'link_radius_diagonal' at"
                        + " line " + line + "; did you mean link_radius_diagonals? Allowed fields here: spacing_m,");
    }

    @Test
    void landcoverNamesTheStepLineAndSuggestion() throws IOException {
        int line = misspell(OsmLandcover.FILE, "    all_touched: true", "    all_touch: true");
        assertThatThrownBy(() -> OsmLandcover.load(new ConfigSource(dir))).isInstanceOf(DataException.class)
                .hasMessageMatching("\\Q" + dir.resolve(OsmLandcover.FILE) + ": unknown field 'steps[\\E\\d+"
                        + "\\Q].all_touch' at line " + line + "; did you mean all_touched? Allowed fields here: class,"
                        + " geometry, all_touched, tags, exclude\\E");
    }
}
