package org.robustroute.graph.rules;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;

/** config/access.yaml: the packaged defaults, and one clear message per malformed setting. */
class AccessConfigTest {
    @TempDir
    Path dir;

    static final String GOOD = """
            categories: {access: "", vehicle: access, motor_vehicle: vehicle, hgv: motor_vehicle}
            limits: {maxweight: [vehicle], "maxweight:hgv": [hgv]}
            maxheight_default_m: 4.0
            barriers: {passable: [gate], closed: [bollard], unknown_passable: false}
            """;

    AccessConfig load(String yaml) throws IOException {
        Files.writeString(dir.resolve("access.yaml"), yaml);
        return AccessConfig.load(new ConfigSource(dir));
    }

    @Test
    void packagedDefaultsGiveATruckItsChainAndBindMaxweightHgv() {
        VehicleProfile t = Profiles.truck(15, 2.9);
        assertThat(t.limits()).contains(LimitKind.MAXWEIGHT, LimitKind.MAXWEIGHT_HGV, LimitKind.MAXHEIGHT);
        assertThat(Profiles.car().limits()).doesNotContain(LimitKind.MAXWEIGHT_HGV);
        assertThat(Profiles.CONFIG.barrierPassable("lift_gate", t)).isTrue();
        assertThat(Profiles.CONFIG.barrierPassable("bollard", t)).isFalse();
        assertThat(Profiles.CONFIG.barrierPassable("something_new", t)).as("unknown_passable: false").isFalse();
    }

    @Test
    void aGoodFileLoads() throws IOException {
        assertThat(load(GOOD).defaultHeightM()).isEqualTo(4.0);
    }

    @Test
    void categoryFallingBackToAnUnknownOneIsNamed() throws IOException {
        assertThatThrownBy(() -> load(GOOD.replace("hgv: motor_vehicle", "hgv: lorry")))
                .isInstanceOf(DataException.class)
                .hasMessageEndingWith("access.yaml: field 'categories.hgv' falls back to 'lorry', which is no category"
                        + " of this list");
    }

    @Test
    void unknownLimitTagIsNamedWithTheKnownOnes() throws IOException {
        assertThatThrownBy(() -> load(GOOD.replace("maxweight: [vehicle]", "maxmass: [vehicle]")))
                .isInstanceOf(DataException.class)
                .hasMessageContaining("field 'limits.maxmass' is no limit tag RobustRoute reads; known: maxweight,");
    }

    @Test
    void barrierInBothListsIsRefused() throws IOException {
        assertThatThrownBy(() -> load(GOOD.replace("closed: [bollard]", "closed: [bollard, gate]")))
                .isInstanceOf(DataException.class)
                .hasMessageEndingWith("field 'barriers.closed' lists 'gate', which 'passable' lists too; name it once");
    }

    @Test
    void defaultHeightOutOfRangeIsRefused() throws IOException {
        assertThatThrownBy(() -> load(GOOD.replace("maxheight_default_m: 4.0", "maxheight_default_m: 40")))
                .isInstanceOf(DataException.class)
                .hasMessageContaining("field 'maxheight_default_m' is 40, outside the allowed range 1 .. 10 m");
    }
}
