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
import org.robustroute.robustness.sim.PenaltyModel;
import org.robustroute.robustness.sim.SimulationConfig;
import org.robustroute.robustness.sim.SimulationSettings;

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
                new Plan.Simulation(75, 40, 1234567890123L, 25, 600, PenaltyModel.KNOWN),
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
        assertThat(q.simulation()).isEqualTo(new Plan.Simulation(75, 40, 1234567890123L, 25, 600,
                PenaltyModel.KNOWN));
        assertThat(q.routes()).isEqualTo(p.routes());
    }

    @Test
    void aPlanWithoutEndPointsOrConditionsReadsBackAsNulls() {
        Path f = tmp.resolve("empty.rrplan");
        PlanFile.write(new Plan(Path.of("/g.rrg"), "00", null, null, null, null, Threats.NONE, false, null,
                List.of()), f);
        Plan q = PlanFile.read(f);
        assertThat(q.start()).isNull();
        assertThat(q.weather()).isNull();
        assertThat(q.vehicle()).isNull();
        assertThat(q.routes()).isEmpty();
        assertThat(q.simulation()).isNull();
    }

    @Test
    void theStoredSimulationSettingsGoOverTheMachinesOwn() {
        SimulationSettings base = SimulationConfig.load(GuiTestSupport.config());
        SimulationSettings s = new Plan.Simulation(75, 40, 99, 25, 600, PenaltyModel.KNOWN).over(base);
        assertThat(s.spacingM()).isEqualTo(75);
        assertThat(s.randomPoints()).isEqualTo(40);
        assertThat(s.seed()).isEqualTo(99);
        assertThat(s.radiusM()).isEqualTo(25);
        assertThat(s.toleranceS()).isEqualTo(600);
        assertThat(s.model()).isEqualTo(PenaltyModel.KNOWN);
        assertThat(s.threads()).isEqualTo(base.threads());
        assertThat(s.method()).isEqualTo(base.method());
        assertThat(Plan.Simulation.of(s)).isEqualTo(new Plan.Simulation(75, 40, 99, 25, 600, PenaltyModel.KNOWN));
    }

    /** A plan as version 1 wrote it (before the simulation settings were stored). */
    static final String VERSION_1 = """
            {
              "format" : "robustroute-plan",
              "version" : 1,
              "graph" : {"path" : "/data/north-bayreuth.rrg", "sha256" : "%s"},
              "start" : {"lat" : 49.995, "lon" : 11.493},
              "destination" : {"lat" : 50.03, "lon" : 11.57},
              "vehicle" : "radar-truck",
              "weather" : {"name" : "dry-summer", "season_moisture_pct" : 18.0, "rain_24h_mm" : 0.0,
                           "temperature_c" : 22.0, "days_below_zero" : 0.0, "ice_thickness_cm" : 0.0,
                           "wetness_model" : null},
              "threats" : {"points" : [], "zones" : []},
              "simulated" : true,
              "routes" : [{"label" : "A", "colour" : "#1e88e5",
                           "checkpoints" : [{"lat" : 49.995, "lon" : 11.493}, {"lat" : 50.03, "lon" : 11.57}]}]
            }
            """.formatted("cd".repeat(32));

    @Test
    void aVersion1PlanStillOpensWithoutSimulationSettings() throws Exception {
        Path f = tmp.resolve("old.rrplan");
        Files.writeString(f, VERSION_1);
        Plan q = PlanFile.read(f);
        assertThat(q.graphSha256()).isEqualTo("cd".repeat(32));
        assertThat(q.weather().name()).isEqualTo("dry-summer");
        assertThat(q.simulated()).isTrue();
        assertThat(q.simulation()).as("version 1 stored no simulation settings").isNull();
        assertThat(q.routes()).hasSize(1);
        assertThat(q.routes().get(0).checkpoints()).containsExactly(new LatLon(49.995, 11.493),
                new LatLon(50.03, 11.57));
    }

    @Test
    void aPlanIsWrittenAsVersion2WithItsSimulationSettings() throws Exception {
        Path f = tmp.resolve("v2.rrplan");
        PlanFile.write(plan(), f);
        String json = Files.readString(f).replaceAll("\\s+", " ");
        assertThat(json).contains("\"version\" : 2").contains("\"simulation\" : { \"spacing_m\" : 75.0, "
                + "\"random_points\" : 40, \"random_seed\" : 1234567890123, \"radius_m\" : 25.0, "
                + "\"tolerance_s\" : 600.0, \"model\" : \"known\" }");
    }

    @Test
    void aBadSimulationSettingIsNamedByItsField() throws Exception {
        Path f = tmp.resolve("sim.rrplan");
        PlanFile.write(plan(), f);
        String json = Files.readString(f);
        Files.writeString(f, json.replace("\"spacing_m\" : 75.0", "\"spacing_m\" : -5"));
        assertThatThrownBy(() -> PlanFile.read(f)).hasMessage("plan file " + f + ", field simulation.spacing_m: "
                + "-5.0 m is not allowed; use a positive distance; fix the file or save the plan again");
        Files.writeString(f, json.replace("\"model\" : \"known\"", "\"model\" : \"psychic\""));
        assertThatThrownBy(() -> PlanFile.read(f)).hasMessage("plan file " + f + ", field simulation.model: "
                + "unknown penalty model 'psychic'; use discovered or known; fix the file or save the plan again");
        Files.writeString(f, json.replace("\"random_points\" : 40", "\"random_points\" : 2.5"));
        assertThatThrownBy(() -> PlanFile.read(f)).hasMessage("plan file " + f + ", field simulation.random_points: "
                + "2.5 is not allowed; use a whole number 0 or more; fix the file or save the plan again");
    }

    @Test
    void aNewerVersionIsRefusedWithTheVersionsRead() throws Exception {
        Path f = tmp.resolve("v3.rrplan");
        PlanFile.write(plan(), f);
        Files.writeString(f, Files.readString(f).replace("\"version\" : 2", "\"version\" : 3"));
        assertThatThrownBy(() -> PlanFile.read(f)).isInstanceOf(DataException.class)
                .hasMessage("plan file " + f + ": unexpected version 3, this program reads versions 1 to 2; open it "
                        + "with the RobustRoute that saved it, or save the plan again");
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
