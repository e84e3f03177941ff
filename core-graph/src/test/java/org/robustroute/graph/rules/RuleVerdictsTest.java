package org.robustroute.graph.rules;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Progress;
import org.robustroute.graph.osm.ImportWarnings;
import org.robustroute.graph.osm.OsmRoadReader;
import org.robustroute.graph.osm.RoadConfig;

/** Access verdicts per vehicle on testdata/osm/access.osm (one way per access case). */
class RuleVerdictsTest {
    static final Graph G = new OsmRoadReader(RoadConfig.load(), new ImportWarnings(), Progress.NONE)
            .read(Path.of(System.getProperty("robustroute.root"), "testdata", "osm", "access.osm")).build();

    static byte verdict(VehicleProfile v, long way) {
        RuleVerdicts r = new RuleVerdicts(G, v);
        for (int e = 0; e < G.edgeCount(); e++) {
            if (G.osmWayId(e) == way) {
                return r.verdict(e);
            }
        }
        throw new AssertionError("no way " + way);
    }

    @Test
    void truckCountsAsHgvGoodsAndMotorVehicle() {
        VehicleProfile t = Profiles.truck(15, 2.9);
        assertThat(t.accessChain()).containsExactly("hgv", "goods", "motor_vehicle", "vehicle", "access");
        assertThat(verdict(t, 400)).isEqualTo(RuleVerdicts.OPEN);
        assertThat(verdict(t, 401)).as("private").isEqualTo(RuleVerdicts.CLOSED);
        assertThat(verdict(t, 402)).as("motor_vehicle=no").isEqualTo(RuleVerdicts.CLOSED);
        assertThat(verdict(t, 403)).as("motorcar=no binds cars only").isEqualTo(RuleVerdicts.OPEN);
        assertThat(verdict(t, 404)).as("access=no, motor_vehicle=yes").isEqualTo(RuleVerdicts.OPEN);
        assertThat(verdict(t, 405)).as("vehicle=private").isEqualTo(RuleVerdicts.CLOSED);
        assertThat(verdict(t, 407)).isEqualTo(RuleVerdicts.DESTINATION);
        assertThat(verdict(t, 410)).as("motor_vehicle=private").isEqualTo(RuleVerdicts.CLOSED);
        assertThat(verdict(t, 411)).as("forestry track").isEqualTo(RuleVerdicts.CLOSED);
    }

    @Test
    void permitsOpenPrivateAndForestryWaysOnlyForTheVehicleHoldingThem() {
        assertThat(verdict(Profiles.truckWith(AccessValue.PRIVATE), 401)).isEqualTo(RuleVerdicts.OPEN);
        assertThat(verdict(Profiles.truckWith(AccessValue.PRIVATE), 411)).isEqualTo(RuleVerdicts.CLOSED);
        assertThat(verdict(Profiles.truckWith(AccessValue.FORESTRY), 411)).isEqualTo(RuleVerdicts.OPEN);
        assertThat(Profiles.truckWith(AccessValue.FORESTRY).accessChain().get(0)).isEqualTo("forestry");
    }

    @Test
    void carIsBoundByMotorcar() {
        assertThat(verdict(Profiles.car(), 403)).isEqualTo(RuleVerdicts.CLOSED);
        assertThat(verdict(Profiles.car(), 400)).isEqualTo(RuleVerdicts.OPEN);
    }

    @Test
    void explainNamesTheTagTheValueAndTheWay() {
        RuleVerdicts r = new RuleVerdicts(G, Profiles.truck(15, 2.9));
        for (int e = 0; e < G.edgeCount(); e++) {
            if (G.osmWayId(e) == 410) {
                assertThat(r.explain(e)).isEqualTo("motor_vehicle=private for truck on way 410");
            }
        }
    }
}
