package org.robustroute.terrain;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.graph.BBox;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.graph.EdgeKind;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphBuilder;
import org.robustroute.graph.LasClass;
import org.robustroute.graph.NodeKind;
import org.robustroute.graph.Progress;

/** Ground no class raster covers gets the default class, and its share of the area is reported. */
class DefaultClassesTest {
    static final BBox BOX = TerrainMergerTest.BOX;
    /** The class raster covers the west half of the box (plus the test rasters' 4-pixel margin). */
    static final BBox WEST = new BBox(BOX.minLon(), BOX.minLat(), 11.503, BOX.maxLat());
    /** North of this the class raster says 1, unclassified. */
    static final double UNCLASSIFIED_NORTH_OF = 50.003;

    @TempDir
    static Path dir;
    static Path dem;
    static Path classes;

    @BeforeAll
    static void write() {
        double px = TerrainMergerTest.PIX;
        classes = TestRasters.wgs84(dir, "west.tif", GeoTiffWriter.SampleType.UINT8, WEST, px, Double.NaN,
                (lo, la) -> la > UNCLASSIFIED_NORTH_OF ? LasClass.UNCLASSIFIED : LasClass.GROUND);
        dem = TestRasters.wgs84(dir, "dem.tif", GeoTiffWriter.SampleType.INT16, BOX, px, -32768, (lo, la) -> 100);
    }

    private static TerrainPreprocessor.Outcome run(int defaultClass) {
        Graph roads = new GraphBuilder().build();
        TerrainParams p = TerrainParams.load(ConfigSource.defaults()).withSpacing(20).withBbox(BOX);
        return TerrainPreprocessor.run(roads, null, List.of(dem), List.of(classes), p, Double.NaN, null,
                defaultClass, ConfigSource.defaults(), Progress.NONE);
    }

    private static int terrainNodesEastOf(Graph g, double lon) {
        int n = 0;
        for (int v = 0; v < g.nodeCount(); v++) {
            if (!g.isNode(v)) {
                continue;
            }
            if (g.nodeKind(v) == NodeKind.TERRAIN && g.lon(v) > lon) {
                n++;
            }
        }
        return n;
    }

    @Test
    void groundOutsideTheRasterAndUnclassifiedGroundGetTheDefaultClass() {
        TerrainPreprocessor.Outcome o = run(LasClass.LOW_VEGETATION);
        Graph g = o.merge().graph();
        double east = 11.5036;
        assertThat(terrainNodesEastOf(g, east)).isGreaterThan(100);
        int eastEdges = 0;
        int northEdges = 0;
        for (int e = 0; e < g.edgeCount(); e++) {
            if (!g.isEdge(e)) {
                continue;
            }
            if (g.edgeKind(e) != EdgeKind.TERRAIN) {
                continue;
            }
            int s = g.source(e);
            int t = g.target(e);
            if (g.lon(s) > east && g.lon(t) > east) {
                assertThat(g.landClass(e)).isEqualTo(LasClass.LOW_VEGETATION);
                eastEdges++;
            } else if (g.lat(s) > UNCLASSIFIED_NORTH_OF + 0.0002 && g.lat(t) > UNCLASSIFIED_NORTH_OF + 0.0002
                    && g.lon(s) < 11.502 && g.lon(t) < 11.502) {
                assertThat(g.landClass(e)).isEqualTo(LasClass.LOW_VEGETATION);
                northEdges++;
            }
        }
        assertThat(eastEdges).isGreaterThan(100);
        assertThat(northEdges).isGreaterThan(20);
        // covered: the west part with its margin, south of the unclassified strip
        double margin = 4 * TerrainMergerTest.PIX;
        double coveredLon = (WEST.maxLon() + margin - BOX.minLon()) / (BOX.maxLon() - BOX.minLon());
        double coveredLat = (UNCLASSIFIED_NORTH_OF - BOX.minLat()) / (BOX.maxLat() - BOX.minLat());
        assertThat(o.defaultClassShare()).isCloseTo(1 - coveredLon * coveredLat, within(0.02));
    }

    @Test
    void withoutADefaultUncoveredGroundStaysWithoutTerrainNodes() {
        TerrainPreprocessor.Outcome o = run(TerrainPreprocessor.NO_DEFAULT_CLASS);
        assertThat(terrainNodesEastOf(o.merge().graph(), 11.5036)).isZero();
        assertThat(o.defaultClassShare()).isZero();
    }

    @Test
    void anUnknownDefaultClassIsRefusedNamingTheFix() {
        assertThatThrownBy(() -> run(7)).isInstanceOf(DataException.class).hasMessage("--default-class 7 is not"
                + " a known class of config/terrain.yaml other than 1 (unclassified); use one of its known_classes,"
                + " e.g. 3 for low vegetation");
    }
}
