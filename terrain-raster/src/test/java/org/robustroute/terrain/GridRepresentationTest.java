package org.robustroute.terrain;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphBuilder;
import org.robustroute.graph.Progress;
import org.robustroute.graph.TerrainCells;

/** The implicit terrain grid generates the nodes, edges and attributes the edge records of the same merge hold. */
class GridRepresentationTest {
    @TempDir
    static Path dir;
    static Path dem;
    static Path classes;

    @BeforeAll
    static void write() {
        classes = TestRasters.wgs84(dir, "classes.tif", GeoTiffWriter.SampleType.UINT8, TerrainMergerTest.BOX,
                TerrainMergerTest.PIX, Double.NaN, TerrainMergerTest::ground);
        dem = TestRasters.wgs84(dir, "dem.tif", GeoTiffWriter.SampleType.INT16, TerrainMergerTest.BOX,
                TerrainMergerTest.PIX, -32768, TerrainMergerTest::height);
    }

    static Graph merge(int neighbours, TerrainMerger.Representation r) {
        try (ElevationSource e = Rasters.openElevation(dem); ClassSource c = Rasters.openClasses(classes)) {
            return TerrainMerger.merge(TerrainMergerTest.roads(), e, c,
                    TerrainMergerTest.params().withNeighbours(neighbours), Progress.NONE, r).graph();
        }
    }

    @ParameterizedTest
    @ValueSource(ints = {8, 16})
    void gridTurnedIntoRecordsEqualsTheMergeIntoRecords(int neighbours) {
        Graph records = merge(neighbours, TerrainMerger.Representation.EDGE_RECORDS);
        Graph grid = merge(neighbours, TerrainMerger.Representation.GRID);
        TerrainCells cells = grid.terrainCells();
        assertThat(cells).isNotNull();
        assertThat(records.terrainCells()).isNull();
        // the hole in the DEM and the building leave cells without a node
        assertThat(grid.liveNodeCount()).isEqualTo(records.nodeCount()).isLessThan(grid.nodeCount());
        assertThat(grid.liveEdgeCount()).isEqualTo(records.edgeCount()).isLessThan(grid.edgeCount());
        Graph back = GraphBuilder.from(grid).build();
        assertThat(back.nodeCount()).isEqualTo(records.nodeCount());
        assertThat(back.edgeCount()).isEqualTo(records.edgeCount());
        for (int n = 0; n < records.nodeCount(); n++) {
            assertThat(back.lat(n)).as("lat of node %d", n).isEqualTo(records.lat(n));
            assertThat(back.lon(n)).as("lon of node %d", n).isEqualTo(records.lon(n));
            assertThat(Float.floatToIntBits(back.elevation(n))).as("height of node %d", n)
                    .isEqualTo(Float.floatToIntBits(records.elevation(n)));
            assertThat(back.nodeKind(n)).isEqualTo(records.nodeKind(n));
        }
        for (int e = 0; e < records.edgeCount(); e++) {
            String at = "edge " + e;
            assertThat(back.source(e)).as(at).isEqualTo(records.source(e));
            assertThat(back.target(e)).as(at).isEqualTo(records.target(e));
            assertThat(back.length(e)).as(at).isEqualTo(records.length(e));
            assertThat(Float.floatToIntBits(back.grade(e))).as(at).isEqualTo(Float.floatToIntBits(records.grade(e)));
            assertThat(Float.floatToIntBits(back.crossSlope(e))).as(at)
                    .isEqualTo(Float.floatToIntBits(records.crossSlope(e)));
            assertThat(back.landClass(e)).as(at).isEqualTo(records.landClass(e));
            assertThat(back.flags(e)).as(at).isEqualTo(records.flags(e));
            assertThat(back.edgeKind(e)).as(at).isEqualTo(records.edgeKind(e));
            assertThat(back.surface(e)).as(at).isEqualTo(records.surface(e));
            assertThat(back.roadClass(e)).as(at).isEqualTo(records.roadClass(e));
        }
        // in-edges: every live edge once, at its target, in the records' order of sources
        int[] buf = new int[grid.maxDegree()];
        int[] backBuf = new int[back.maxDegree()];
        int[] map = new int[grid.nodeCount()];
        for (int n = 0, k = 0; n < grid.nodeCount(); n++) {
            map[n] = grid.isNode(n) ? k++ : -1;
        }
        for (int n = 0; n < grid.nodeCount(); n++) {
            if (!grid.isNode(n)) {
                assertThat(grid.outEdges(n, buf)).isZero();
                continue;
            }
            int k = grid.inEdges(n, buf);
            int kb = back.inEdges(map[n], backBuf);
            assertThat(k).as("in-degree of node %d", n).isEqualTo(kb);
            for (int i = 0; i < k; i++) {
                assertThat(grid.target(buf[i])).isEqualTo(n);
                assertThat(map[grid.source(buf[i])]).isEqualTo(back.source(backBuf[i]));
                assertThat(grid.length(buf[i])).isEqualTo(back.length(backBuf[i]));
                assertThat(grid.isEdge(buf[i])).isTrue();
                assertThat(grid.target(grid.reverseEdge(buf[i]))).isEqualTo(grid.source(buf[i]));
            }
        }
        assertThat(grid.maxDegree()).isGreaterThanOrEqualTo(back.maxDegree());
        assertThat(grid.bounds()).isEqualTo(records.bounds());
    }
}
