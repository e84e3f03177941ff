package org.robustroute.terrain;

import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;

/** The terrain config loaders refuse a misspelled key with the file, its line and the key meant. */
class MisspelledKeyTest {
    @TempDir
    Path dir;

    /** Writes the packaged file with {@code find} replaced; @return the line of the replaced text */
    private int misspell(String file, String find, String replace) throws IOException {
        String text;
        try (InputStream in = ConfigSource.defaults().open(file)) {
            text = new String(in.readAllBytes(), StandardCharsets.UTF_8);
        }
        int at = text.indexOf(find);
        Files.writeString(dir.resolve(file), text.substring(0, at) + replace + text.substring(at + find.length()));
        return 1 + (int) text.substring(0, at).chars().filter(c -> c == '\n').count();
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
