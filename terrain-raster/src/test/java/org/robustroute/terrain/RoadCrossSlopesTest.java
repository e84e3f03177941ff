package org.robustroute.terrain;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Path;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.EdgeFlags;
import org.robustroute.graph.EdgeKind;
import org.robustroute.graph.GeoMath;
import org.robustroute.graph.Graph;
import org.robustroute.graph.LasClass;
import org.robustroute.graph.Progress;
import org.robustroute.graph.osm.OsmImporter;

/**
 * Road cross-slopes (MODELS.md section 3) on testdata/osm/bridge-tunnel.osm over a generated plane that rises 10 %
 * to the north: the east-west roads read a 10 % cross-slope where the DEM is fine enough to show the road (2 m
 * pixels), none where it is not, and bridges and tunnels never read one.
 */
class RoadCrossSlopesTest {
    private static final double PIX = 2.0e-5;   // about 1.4 m x 2.2 m
    private static final double TILT = 0.10;

    @TempDir
    static Path dir;
    static Graph roads;
    static Path demFile;
    static Path classes;

    @BeforeAll
    static void rasters() {
        demFile = TestRasters.wgs84(dir, "tilted.tif", GeoTiffWriter.SampleType.FLOAT32, RoadGradesTest.BOX, PIX,
                Double.NaN, (lon, lat) -> 100 + TILT * (lat - 50.0) * GeoMath.metresPerDegreeLat());
        classes = TestRasters.wgs84(dir, "classes.tif", GeoTiffWriter.SampleType.UINT8, RoadGradesTest.BOX,
                RoadGradesTest.PIX, Double.NaN, (lo, la) -> LasClass.GROUND);
        roads = OsmImporter.importFile(TestData.root().resolve("testdata/osm/bridge-tunnel.osm"),
                ConfigSource.defaults(), Progress.NONE).graph();
    }

    private static Graph merge(double maxPixelM) {
        TerrainParams p = TerrainParams.load(ConfigSource.defaults()).withSpacing(20).withBbox(RoadGradesTest.BOX)
                .withRoadCrossSlopeMaxDemPixel(maxPixelM);
        try (ElevationSource dem = Rasters.openElevation(demFile); ClassSource c = Rasters.openClasses(classes)) {
            return TerrainMerger.merge(roads, dem, c, p, Progress.NONE).graph();
        }
    }

    /** @return the share of the edge's direction that runs east-west: |cos| of its bearing from east */
    private static double eastWest(Graph g, int e) {
        double kx = GeoMath.metresPerDegreeLon(g.lat(g.source(e)));
        double dx = (g.lon(g.target(e)) - g.lon(g.source(e))) * kx;
        double dy = (g.lat(g.target(e)) - g.lat(g.source(e))) * GeoMath.metresPerDegreeLat();
        return Math.abs(dx) / Math.hypot(dx, dy);
    }

    @Test
    void aFineDemGivesEastWestRoadsTheTiltAndStructuresNone() {
        assertThat(TerrainParams.load(ConfigSource.defaults()).roadCrossSlopeMaxDemPixelM()).isEqualTo(5);
        Graph g = merge(5);
        int checked = 0;
        for (int e = 0; e < g.edgeCount(); e++) {
            if (!g.isEdge(e)) {
                continue;
            }
            if (g.edgeKind(e) != EdgeKind.ROAD) {
                continue;
            }
            if (g.hasFlag(e, EdgeFlags.BRIDGE) || g.hasFlag(e, EdgeFlags.TUNNEL)) {
                assertThat(g.crossSlope(e)).as("structure edge %d", e).isNaN();
            } else if (g.pointCount(e) == 2 && eastWest(g, e) > 0.999) {
                assertThat((double) g.crossSlope(e)).as("east-west road edge %d", e).isCloseTo(TILT, within(0.002));
                checked++;
            }
        }
        assertThat(checked).as("east-west road edges checked").isGreaterThanOrEqualTo(4);
    }

    @Test
    void aDemCoarserThanTheLimitLeavesRoadCrossSlopesUnknown() {
        Graph g = merge(1);
        for (int e = 0; e < g.edgeCount(); e++) {
            if (!g.isEdge(e)) {
                continue;
            }
            if (g.edgeKind(e) == EdgeKind.ROAD) {
                assertThat(g.crossSlope(e)).as("road edge %d", e).isNaN();
            }
        }
        assertThat(g.metadata()).containsEntry("terrain.road_cross_slope_max_dem_pixel_m", "1");
    }
}
