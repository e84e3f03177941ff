package org.robustroute.app.gui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.app.gui.map.LatLon;
import org.robustroute.graph.DataException;
import org.robustroute.robustness.Weather;
import org.robustroute.robustness.exposure.PointThreat;
import org.robustroute.robustness.exposure.ThreatKind;
import org.robustroute.robustness.exposure.ThreatZone;
import org.robustroute.robustness.exposure.Threats;
import org.robustroute.robustness.model.Wetness;

class PlanFileTest {
    @TempDir
    Path tmp;

    static Plan plan() {
        Threats threats = new Threats(List.of(new PointThreat("radar 1", ThreatKind.RADAR, 50.01, 11.52, 800, 1.5, 2)),
                List.of(new ThreatZone("no-go 1", ThreatZone.Mode.NO_GO, 0, java.util.Collections.singletonList(
                    new double[][]{{50.0, 50.01, 50.01}, {11.5, 11.5, 11.51}}))), "drawn in the GUI");
        return new Plan(Path.of("/data/north-bayreuth.rrg"), "ab".repeat(32), new LatLon(49.995, 11.493),
                new LatLon(50.03, 11.57), "radar-truck",
                new Weather("after-rain", 28, 15, 12, 0, 0, Wetness.Model.THRESHOLD), threats, true,
                List.of(new Plan.Route("A", 0x1E88E5, List.of(new LatLon(49.995, 11.493), new LatLon(50.03, 11.57))),
                        new Plan.Route("B", 0x8E24AA, List.of(new LatLon(49.995, 11.493), new LatLon(50.01, 11.53),
                                new LatLon(50.03, 11.57)))));
    }

    @Test
    void aWrittenPlanReadsBackFieldForField() {
        Path f = tmp.resolve("p.rrplan");
        Plan p = plan();
        PlanFile.write(p, f);
        Plan q = PlanFile.read(f);
        assertThat(q.graphFile()).isEqualTo(p.graphFile());
        assertThat(q.graphSha256()).isEqualTo(p.graphSha256());
        assertThat(q.start()).isEqualTo(p.start());
        assertThat(q.destination()).isEqualTo(p.destination());
        assertThat(q.vehicle()).isEqualTo("radar-truck");
        assertThat(q.weather()).isEqualTo(p.weather());
        assertThat(q.threats().points()).isEqualTo(p.threats().points());
        assertThat(q.threats().zones()).hasSize(1);
        assertThat(q.threats().zones().get(0).rings().get(0)[1]).containsExactly(11.5, 11.5, 11.51);
        assertThat(q.simulated()).isTrue();
        assertThat(q.routes()).isEqualTo(p.routes());
    }

    @Test
    void aPlanWithoutEndPointsOrConditionsReadsBackAsNulls() {
        Path f = tmp.resolve("empty.rrplan");
        PlanFile.write(new Plan(Path.of("/g.rrg"), "00", null, null, null, null, Threats.NONE, false, List.of()), f);
        Plan q = PlanFile.read(f);
        assertThat(q.start()).isNull();
        assertThat(q.weather()).isNull();
        assertThat(q.vehicle()).isNull();
        assertThat(q.routes()).isEmpty();
    }

    @Test
    void anotherVersionIsRefusedWithBothNumbers() throws Exception {
        Path f = tmp.resolve("v2.rrplan");
        PlanFile.write(plan(), f);
        Files.writeString(f, Files.readString(f).replace("\"version\" : 1", "\"version\" : 2"));
        assertThatThrownBy(() -> PlanFile.read(f)).isInstanceOf(DataException.class)
                .hasMessage("plan file " + f + ": unexpected version 2, this program reads version 1; save the plan "
                        + "again with this version");
    }

    @Test
    void aMissingCheckpointCoordinateIsNamedByItsField() throws Exception {
        Path f = tmp.resolve("bad.rrplan");
        PlanFile.write(plan(), f);
        String json = Files.readString(f);
        int b = json.indexOf("\"label\" : \"B\"");
        int lon = json.indexOf("\"lon\"", json.indexOf("\"checkpoints\"", b));
        Files.writeString(f, json.substring(0, lon) + "\"lng\"" + json.substring(lon + 5));
        assertThatThrownBy(() -> PlanFile.read(f)).isInstanceOf(DataException.class)
                .hasMessage("plan file " + f + ", field routes[1].checkpoints[0].lon: missing; fix the file or save "
                        + "the plan again");
    }

    @Test
    void anUnknownThreatKindIsNamed() throws Exception {
        Path f = tmp.resolve("kind.rrplan");
        PlanFile.write(plan(), f);
        Files.writeString(f, Files.readString(f).replace("\"kind\" : \"radar\"", "\"kind\" : \"laser\""));
        assertThatThrownBy(() -> PlanFile.read(f)).hasMessage("plan file " + f + ", field threats.points[0].kind: "
                + "unknown threat kind 'laser'; fix the file or save the plan again");
    }

    @Test
    void brokenJsonIsReportedWithItsLine() throws Exception {
        Path f = tmp.resolve("broken.rrplan");
        Files.writeString(f, "{\n  \"format\": \"robustroute-plan\",\n  \"version\": 1,\n  oops\n}");
        assertThatThrownBy(() -> PlanFile.read(f)).isInstanceOf(DataException.class)
                .hasMessageStartingWith("plan file " + f + " is not valid JSON (line 4, column");
    }

    @Test
    void aFileOfAnotherFormatIsRefused() throws Exception {
        Path f = tmp.resolve("other.rrplan");
        Files.writeString(f, "{\"type\": \"FeatureCollection\"}");
        assertThatThrownBy(() -> PlanFile.read(f)).hasMessage("file " + f + " is not a RobustRoute plan (no "
                + "\"format\": \"robustroute-plan\"): open a .rrplan file saved by RobustRoute");
    }
}
