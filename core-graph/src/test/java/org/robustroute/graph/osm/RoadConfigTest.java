package org.robustroute.graph.osm;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.graph.RoadClass;
import org.robustroute.graph.RoadSpeeds;
import org.robustroute.graph.Surface;

class RoadConfigTest {
    @TempDir
    Path dir;

    RoadSpeeds loadOverride(String yaml) throws IOException {
        Files.writeString(dir.resolve("roads.yaml"), yaml);
        return RoadConfig.load(new ConfigSource(dir));
    }

    @Test
    void packagedDefaultsListEveryDrivableClassWithASpeed() {
        RoadSpeeds s = RoadConfig.load(new ConfigSource(null));
        for (RoadClass c : RoadClass.values()) {
            if (c != RoadClass.NONE) {
                assertThat(s.isDrivable(c)).as("%s drivable", c).isTrue();
                assertThat(s.speedKmh(c)).as("%s speed", c).isBetween(5.0, 130.0);
            }
        }
        assertThat(s.isDrivable(RoadClass.NONE)).isFalse();
        assertThat(s.countryCodeKmh("DE:urban")).isEqualTo(50.0);
        assertThat(s.countryCodeKmh("DE:rural")).isEqualTo(100.0);
        assertThat(s.countryCodeKmh("DE:motorway")).isEqualTo(130.0);
        assertThat(s.countryCodeKmh("DE:living_street")).isEqualTo(7.0);
        assertThat(s.countryCodeKmh("AT:rural")).isEqualTo(100.0);
        assertThat(s.countryCodeKmh("CH:rural")).isEqualTo(80.0);
        assertThat(s.countryCodeKmh("none")).isEqualTo(130.0);
    }

    @Test
    void overrideDirectoryWinsAndMayLeaveClassesOut() throws IOException {
        RoadSpeeds s = loadOverride("highways:\n  primary: { speed_kmh: 77 }\n");
        assertThat(s.speedKmh(RoadClass.PRIMARY)).isEqualTo(77.0);
        assertThat(s.isDrivable(RoadClass.TRACK)).isFalse();
        assertThat(s.countryCodes()).isEmpty();
    }

    @Test
    void unknownHighwayClassNamesFileAndField() {
        assertThatThrownBy(() -> loadOverride("highways:\n  footway: { speed_kmh: 5 }\n"))
                .isInstanceOf(DataException.class)
                .hasMessageContaining(dir.resolve("roads.yaml").toString())
                .hasMessageContaining(": unknown field 'highways.footway' at line 2; allowed fields here: motorway,");
    }

    @Test
    void missingSpeedNamesTheField() {
        assertThatThrownBy(() -> loadOverride("highways:\n  primary: { default_surface: asphalt }\n"))
                .isInstanceOf(DataException.class)
                .hasMessageContaining(": missing field 'highways.primary.speed_kmh' (1 .. 300 km/h)");
        assertThatThrownBy(() -> loadOverride("highways:\n  primary: { speed: 50 }\n"))
                .isInstanceOf(DataException.class)
                .hasMessageContaining(": unknown field 'highways.primary.speed' at line 2; did you mean speed_kmh?");
    }

    @Test
    void nonNumericSpeedIsRefused() {
        assertThatThrownBy(() -> loadOverride("highways:\n  primary: { speed_kmh: fast }\n"))
                .isInstanceOf(DataException.class)
                .hasMessageContaining("field 'highways.primary.speed_kmh' must be a number (1 .. 300 km/h), got"
                        + " 'fast'");
    }

    @Test
    void negativeOrHugeSpeedIsRefused() {
        assertThatThrownBy(() -> loadOverride("highways:\n  primary: { speed_kmh: -5 }\n"))
                .hasMessageContaining("field 'highways.primary.speed_kmh' is -5, outside the allowed range 1 .. 300"
                        + " km/h");
        assertThatThrownBy(() -> loadOverride("highways:\n  primary: { speed_kmh: 50 }\n"
                + "implicit_maxspeed_kmh:\n  \"DE:urban\": 5000\n"))
                .hasMessageContaining("field 'implicit_maxspeed_kmh.DE:urban' is 5000, outside the allowed range 1"
                        + " .. 300 km/h");
    }

    @Test
    void missingHighwaysSectionIsRefused() {
        assertThatThrownBy(() -> loadOverride("implicit_maxspeed_kmh:\n  none: 130\n"))
                .isInstanceOf(DataException.class)
                .hasMessageContaining("field 'highways' is missing or empty");
    }

    @Test
    void yamlSyntaxErrorNamesLine() {
        assertThatThrownBy(() -> loadOverride("highways:\n  primary: { speed_kmh: 50\n  secondary: [\n"))
                .isInstanceOf(DataException.class)
                .hasMessageContaining(dir.resolve("roads.yaml") + ": not valid YAML at line 3, column 12: ");
    }

    @Test
    void packagedSurfaceMappingFollowsModelsSection4() {
        SurfaceRules r = RoadConfig.loadSurfaces(new ConfigSource(null));
        assertThat(r.surface("paved", RoadClass.PRIMARY)).isEqualTo(Surface.ASPHALT);
        assertThat(r.surface("asphalt", RoadClass.TRACK)).isEqualTo(Surface.ASPHALT);
        assertThat(r.surface("concrete", RoadClass.PRIMARY)).isEqualTo(Surface.CONCRETE);
        assertThat(r.surface("concrete:plates", RoadClass.PRIMARY)).isEqualTo(Surface.CONCRETE);
        assertThat(r.surface("gravel", RoadClass.RESIDENTIAL)).isEqualTo(Surface.GRAVEL);
        assertThat(r.surface("compacted", RoadClass.TRACK)).isEqualTo(Surface.GRAVEL);
        assertThat(r.surface("fine_gravel", RoadClass.TRACK)).isEqualTo(Surface.GRAVEL);
        for (String soil : new String[] {"unpaved", "ground", "dirt", "grass"}) {
            assertThat(r.surface(soil, RoadClass.SERVICE)).as(soil).isEqualTo(Surface.OFFROAD);
        }
        assertThat(r.surface(null, RoadClass.TRACK)).as("track without surface").isEqualTo(Surface.OFFROAD);
        assertThat(r.surface("unknown_value", RoadClass.TRACK)).isEqualTo(Surface.OFFROAD);
        assertThat(r.surface(null, RoadClass.RESIDENTIAL)).isEqualTo(Surface.ASPHALT);
        assertThat(r.surface("Asphalt ", RoadClass.TRACK)).as("case and blanks").isEqualTo(Surface.ASPHALT);
    }

    @Test
    void trackWithoutSurfaceTakesItsTracktypeAndSurfaceWins() {
        SurfaceRules r = RoadConfig.loadSurfaces(new ConfigSource(null));
        // grade1 firm (paved-like), grade2 gravel, grade3 mixed (gravel friction, soil with less moisture effect),
        // grade4 and grade5 soil
        assertThat(r.surface(null, "grade1", RoadClass.TRACK)).isEqualTo(Surface.ASPHALT);
        assertThat(r.surface(null, "grade2", RoadClass.TRACK)).isEqualTo(Surface.GRAVEL);
        assertThat(r.surface(null, "grade3", RoadClass.TRACK)).isEqualTo(Surface.MIXED);
        assertThat(r.surface(null, "grade4", RoadClass.TRACK)).isEqualTo(Surface.OFFROAD);
        assertThat(r.surface(null, "Grade5 ", RoadClass.TRACK)).isEqualTo(Surface.OFFROAD);
        // surface says what the ground is and wins; an unknown tracktype gives the class default
        assertThat(r.surface("grass", "grade1", RoadClass.TRACK)).isEqualTo(Surface.OFFROAD);
        assertThat(r.surface("asphalt", "grade5", RoadClass.TRACK)).isEqualTo(Surface.ASPHALT);
        assertThat(r.surface(null, "grade9", RoadClass.TRACK)).isEqualTo(Surface.OFFROAD);
        assertThat(r.surface("unknown_value", "grade2", RoadClass.TRACK)).isEqualTo(Surface.GRAVEL);
    }

    @Test
    void unknownTracktypeCategoryNamesFileAndField() {
        assertThatThrownBy(() -> {
            Files.writeString(dir.resolve("roads.yaml"), "highways:\n  primary: { speed_kmh: 50 }\n"
                    + "osm_surfaces:\n  asphalt: [paved]\nosm_track_types:\n  grade1: tarmac\n");
            RoadConfig.loadSurfaces(new ConfigSource(dir));
        }).isInstanceOf(DataException.class)
                .hasMessageContaining(dir.resolve("roads.yaml").toString())
                .hasMessageContaining("field 'osm_track_types.grade1' is 'tarmac'; allowed values: asphalt, concrete,"
                        + " gravel, offroad");
    }

    @Test
    void unknownSurfaceCategoryNamesFileAndField() {
        assertThatThrownBy(() -> {
            Files.writeString(dir.resolve("roads.yaml"), "highways:\n  primary: { speed_kmh: 50 }\n"
                    + "osm_surfaces:\n  tarmac: [asphalt]\n");
            RoadConfig.loadSurfaces(new ConfigSource(dir));
        }).isInstanceOf(DataException.class)
                .hasMessageContaining(dir.resolve("roads.yaml").toString())
                .hasMessageContaining(": unknown field 'osm_surfaces.tarmac' at line 4; allowed fields here: asphalt,"
                        + " concrete, gravel, offroad");
    }

    @Test
    void surfaceListedUnderTwoCategoriesIsRefused() {
        assertThatThrownBy(() -> {
            Files.writeString(dir.resolve("roads.yaml"), "highways:\n  primary: { speed_kmh: 50 }\n"
                    + "osm_surfaces:\n  asphalt: [paved]\n  gravel: [paved]\n");
            RoadConfig.loadSurfaces(new ConfigSource(dir));
        }).hasMessageContaining("field 'osm_surfaces.gravel' lists surface 'paved' that is also listed under"
                + " osm_surfaces.asphalt; list it once");
    }

    @Test
    void badDefaultSurfaceAndMissingSectionAreRefused() {
        assertThatThrownBy(() -> {
            Files.writeString(dir.resolve("roads.yaml"), "highways:\n  track: { speed_kmh: 15, default_surface: mud }\n"
                    + "osm_surfaces:\n  asphalt: [paved]\n");
            RoadConfig.loadSurfaces(new ConfigSource(dir));
        }).hasMessageContaining("field 'highways.track.default_surface' is 'mud'; allowed values: asphalt,"
                + " concrete, gravel, offroad");
        assertThatThrownBy(() -> {
            Files.writeString(dir.resolve("roads.yaml"), "highways:\n  track: { speed_kmh: 15 }\n");
            RoadConfig.loadSurfaces(new ConfigSource(dir));
        }).hasMessageContaining("field 'osm_surfaces' is missing");
    }
}
