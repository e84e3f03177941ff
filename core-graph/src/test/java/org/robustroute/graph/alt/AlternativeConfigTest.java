package org.robustroute.graph.alt;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;

class AlternativeConfigTest {
    @TempDir
    Path dir;

    @Test
    void packagedDefaultsAreTheDocumentedOnes() {
        assertThat(AlternativeConfig.load(new ConfigSource(null))).isEqualTo(AlternativeParams.defaults());
    }

    @Test
    void outOfRangeShareIsRefusedWithFileAndValue() throws IOException {
        String yaml = Files.readString(Path.of(System.getProperty("robustroute.root"), "config",
                AlternativeConfig.FILE)).replace("max_share: 0.6", "max_share: 1.6");
        Files.writeString(dir.resolve(AlternativeConfig.FILE), yaml);
        assertThatThrownBy(() -> AlternativeConfig.load(new ConfigSource(dir))).isInstanceOf(DataException.class)
                .hasMessage(dir.resolve(AlternativeConfig.FILE) + ": max share must be between 0 and 1 (0.6 = at "
                        + "most 60 % of a route's length in common), got 1.6");
    }

    @Test
    void missingAndUnknownFieldsAreNamed() throws IOException {
        Files.writeString(dir.resolve(AlternativeConfig.FILE), "max_stretch: 1.4\n");
        assertThatThrownBy(() -> AlternativeConfig.load(new ConfigSource(dir)))
                .hasMessage(dir.resolve(AlternativeConfig.FILE) + ": missing field 'ranking' (one of plateau, cost)");
        Files.writeString(dir.resolve(AlternativeConfig.FILE), "max_strech: 1.4\n");
        assertThatThrownBy(() -> AlternativeConfig.load(new ConfigSource(dir)))
                .hasMessageStartingWith(dir.resolve(AlternativeConfig.FILE) + ": unknown field 'max_strech'");
    }
}
