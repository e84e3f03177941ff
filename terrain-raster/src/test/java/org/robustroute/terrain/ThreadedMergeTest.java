package org.robustroute.terrain;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.robustroute.graph.BBox;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphFile;
import org.robustroute.graph.Progress;
import org.robustroute.graph.osm.OsmImporter;
import org.robustroute.graph.osm.RoadConfig;

/**
 * The implicit grid's edges checked on two threads give the graph of the one-thread merge bit for bit, on the
 * real North Bayreuth rasters: the same graph file bytes, the same counts and refusals in the report.
 */
class ThreadedMergeTest {
    /** A part of the study box with the Roter Main, buildings, forest and roads: every kind of refusal. */
    static final BBox BOX = new BBox(11.50, 49.99, 11.55, 50.02);
    static Graph roads;

    @TempDir
    Path dir;

    @BeforeAll
    static void importRoads() {
        roads = OsmImporter.importFile(TestData.shared("north-bayreuth.osm.pbf"), RoadConfig.load(), Progress.NONE)
                .graph();
    }

    @ParameterizedTest
    @ValueSource(ints = {8, 16})
    void twoThreadsGiveTheOneThreadGraphFileBitForBit(int neighbours) throws Exception {
        TerrainParams p = TerrainParams.load(ConfigSource.defaults()).withBbox(BOX).withNeighbours(neighbours);
        Path one = dir.resolve("one.rrg");
        Path two = dir.resolve("two.rrg");
        TerrainMerger.MergeResult a;
        TerrainMerger.MergeResult b;
        try (ElevationSource dem = Rasters.openElevation(TestData.shared("north-bayreuth_srtm3_dem.tif"));
             ClassSource cls = Rasters.openClasses(TestData.shared("north-bayreuth_landclass_las.tif"))) {
            a = TerrainMerger.merge(roads, dem, cls, p, Progress.NONE, TerrainMerger.Representation.GRID, 1);
        }
        try (ElevationSource dem = Rasters.openElevation(TestData.shared("north-bayreuth_srtm3_dem.tif"));
             ClassSource cls = Rasters.openClasses(TestData.shared("north-bayreuth_landclass_las.tif"))) {
            b = TerrainMerger.merge(roads, dem, cls, p, Progress.NONE, TerrainMerger.Representation.GRID, 2);
        }
        assertThat(a.report().terrainEdges()).isGreaterThan(100_000);
        assertThat(b.report().terrainEdges()).isEqualTo(a.report().terrainEdges());
        assertThat(b.report().terrainNodes()).isEqualTo(a.report().terrainNodes());
        assertThat(a.report().rejectedEdges()).isNotEmpty();
        assertThat(b.report().rejectedEdges()).isEqualTo(a.report().rejectedEdges());
        assertThat(b.report().linkEdges()).isEqualTo(a.report().linkEdges());
        GraphFile.write(a.graph(), one, Progress.NONE);
        GraphFile.write(b.graph(), two, Progress.NONE);
        assertThat(Files.size(one)).isGreaterThan(1_000_000);
        assertThat(Files.mismatch(one, two)).as("first differing byte").isEqualTo(-1L);
    }
}
