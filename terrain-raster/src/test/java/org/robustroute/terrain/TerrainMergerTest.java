package org.robustroute.terrain;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Path;
import java.util.Set;
import java.util.TreeSet;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.graph.BBox;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.EdgeAttributes;
import org.robustroute.graph.EdgeFlags;
import org.robustroute.graph.EdgeKind;
import org.robustroute.graph.GeoMath;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphBuilder;
import org.robustroute.graph.LasClass;
import org.robustroute.graph.NodeKind;
import org.robustroute.graph.Progress;
import org.robustroute.graph.RoadClass;
import org.robustroute.graph.util.Checksums;

/** The merge on tiny rasters with known answers. */
class TerrainMergerTest {
    static final BBox BOX = new BBox(11.500, 50.000, 11.506, 50.004);
    static final double S = 20;
    static final double KX = GeoMath.metresPerDegreeLon((BOX.minLat() + BOX.maxLat()) / 2);
    static final double KY = GeoMath.metresPerDegreeLat();
    static final double PIX = 1.0 / 14400;   // about 5 m x 8 m

    @TempDir
    static Path dir;
    static Path dem;
    static Path classes;

    static double lon(double i) {
        return BOX.minLon() + i * S / KX;
    }

    static double lat(double j) {
        return BOX.minLat() + j * S / KY;
    }

    /** Class ground: 2 everywhere, a 12 m building square centred between grid nodes (5,5) and (6,5). */
    static double ground(double lo, double la) {
        double cx = (lon(5) + lon(6)) / 2;
        double cy = lat(5);
        if (Math.abs((lo - cx) * KX) < 6 && Math.abs((la - cy) * KY) < 6) {
            return LasClass.BUILDING;
        }
        return LasClass.GROUND;
    }

    /** Heights: 100 m, 110 m east of the line halfway between grid columns 12 and 13; a hole over 16..18 x 16..18. */
    static double height(double lo, double la) {
        if (lo > lon(15.5) && lo < lon(18.5) && la > lat(15.5) && la < lat(18.5)) {
            return -32768;
        }
        return lo > lon(12.5) ? 110 : 100;
    }

    @BeforeAll
    static void write() {
        classes = TestRasters.wgs84(dir, "classes.tif", GeoTiffWriter.SampleType.UINT8, BOX, PIX, Double.NaN,
                TerrainMergerTest::ground);
        dem = TestRasters.wgs84(dir, "dem.tif", GeoTiffWriter.SampleType.INT16, BOX, PIX, -32768,
                TerrainMergerTest::height);
    }

    static TerrainParams params() {
        return TerrainParams.load(ConfigSource.defaults()).withSpacing(S).withBbox(BOX);
    }

    /** Two road nodes joined by a road, and a third reached only over a bridge. */
    static Graph roads() {
        GraphBuilder b = new GraphBuilder();
        int a = b.addNode(lat(2.3), lon(2.4), Float.NaN, NodeKind.ROAD);
        int c = b.addNode(lat(2.3), lon(13.6), Float.NaN, NodeKind.ROAD);
        int d = b.addNode(lat(10.2), lon(13.6), Float.NaN, NodeKind.ROAD);
        EdgeAttributes e = new EdgeAttributes();
        e.roadClass = RoadClass.RESIDENTIAL;
        b.addEdge(a, c, e, null);
        b.addEdge(c, a, e, null);
        e.flags = EdgeFlags.BRIDGE;
        b.addEdge(c, d, e, null);
        b.addEdge(d, c, e, null);
        return b.build();
    }

    static TerrainMerger.MergeResult merge() {
        try (ElevationSource e = Rasters.openElevation(dem); ClassSource c = Rasters.openClasses(classes)) {
            return TerrainMerger.merge(roads(), e, c, params(), Progress.NONE);
        }
    }

    static int node(Graph g, double i, double j) {
        for (int n = 0; n < g.nodeCount(); n++) {
            if (g.isNode(n) && g.nodeKind(n) == NodeKind.TERRAIN && Math.abs(g.lat(n) - lat(j)) < 1e-8
                    && Math.abs(g.lon(n) - lon(i)) < 1e-8) {
                return n;
            }
        }
        return -1;
    }

    @Test
    void buildingBlocksTheEdgeItSitsOnButNotItsNeighbours() {
        TerrainMerger.MergeResult r = merge();
        Graph g = r.graph();
        int a = node(g, 5, 5);
        int b = node(g, 6, 5);
        assertThat(a).as("node west of the building").isNotNegative();
        assertThat(b).as("node east of the building").isNotNegative();
        assertThat(g.findEdge(a, b)).as("edge through the building").isEqualTo(-1);
        assertThat(g.findEdge(b, a)).isEqualTo(-1);
        assertThat(g.findEdge(a, node(g, 5, 6))).as("edge north of the building").isNotNegative();
        assertThat(g.findEdge(node(g, 5, 6), node(g, 6, 6))).as("parallel edge 20 m north").isNotNegative();
        assertThat(r.report().rejectedEdges()).containsKey("impassable class 6");
        assertThat(g.findEdge(node(g, 4, 5), a)).as("edge ending west of the building").isNotNegative();
    }

    @Test
    void steepStepGivesTheRiseOverTheEdgeLengthInBothDirections() {
        Graph g = merge().graph();
        int west = node(g, 12, 8);
        int east = node(g, 13, 8);
        int e = g.findEdge(west, east);
        assertThat(e).isNotNegative();
        assertThat(g.elevation(west)).isEqualTo(100f);
        assertThat(g.elevation(east)).isEqualTo(110f);
        assertThat(g.grade(e)).isCloseTo((float) (10 / g.length(e)), within(1e-5f));
        assertThat(g.grade(e)).isCloseTo(0.5f, within(0.01f));
        assertThat(g.grade(g.findEdge(east, west))).isCloseTo(-0.5f, within(0.01f));
        assertThat(g.edgeKind(e)).isEqualTo(EdgeKind.TERRAIN);
        assertThat(g.landClass(e)).isEqualTo(LasClass.GROUND);
        // flat ground has neither grade nor cross-slope; the step lies across the E-W edge, not beside it
        assertThat(g.crossSlope(g.findEdge(node(g, 3, 8), node(g, 3, 9)))).isEqualTo(0f);
        assertThat(g.grade(g.findEdge(west, node(g, 12, 9)))).isEqualTo(0f);
        assertThat(g.crossSlope(e)).isEqualTo(0f);
    }

    @Test
    void nodataHoleHasNoNodesAndNoEdgeCrossesIt() {
        Graph g = merge().graph();
        for (int i = 16; i <= 18; i++) {
            for (int j = 16; j <= 18; j++) {
                assertThat(node(g, i, j)).as("node %d,%d in the hole", i, j).isEqualTo(-1);
            }
        }
        assertThat(node(g, 15, 17)).isNotNegative();
        assertThat(node(g, 19, 17)).isNotNegative();
        assertThat(node(g, 17, 15)).isNotNegative();
        double holeW = lon(15.5);
        double holeE = lon(18.5);
        double holeS = lat(15.5);
        double holeN = lat(18.5);
        for (int e = 0; e < g.edgeCount(); e++) {
            for (int k = 0; k <= 20 && g.isEdge(e); k++) {
                double t = k / 20.0;
                double lo = g.lon(g.source(e)) + (g.lon(g.target(e)) - g.lon(g.source(e))) * t;
                double la = g.lat(g.source(e)) + (g.lat(g.target(e)) - g.lat(g.source(e))) * t;
                assertThat(lo > holeW + 1e-6 && lo < holeE - 1e-6 && la > holeS + 1e-6 && la < holeN - 1e-6)
                        .as("edge %d crosses the hole", e).isFalse();
            }
        }
    }

    @Test
    void roadNodesLinkToNearbyTerrainButBridgeOnlyNodesDoNot() {
        Graph g = merge().graph();
        int links0 = 0;
        int links2 = 0;
        for (int e = 0; e < g.edgeCount(); e++) {
            if (g.edgeKind(e) == EdgeKind.LINK) {
                if (g.source(e) == 0) {
                    links0++;
                    assertThat(g.length(e)).isLessThanOrEqualTo(S * Math.sqrt(2) + 0.5);
                    assertThat(g.reverseEdge(e)).isNotNegative();
                }
                assertThat(g.source(e)).isNotEqualTo(2);
                assertThat(g.target(e)).isNotEqualTo(2);
                if (g.source(e) == 1) {
                    links2++;
                }
            }
        }
        assertThat(links0).isEqualTo(4);
        assertThat(links2).isEqualTo(4);
        assertThat(g.elevation(0)).isEqualTo(100f);
        int road = g.findEdge(0, 1);
        // the road climbs the 10 m step of the DEM within a few metres: its steepest 50 m (road_grade_window_m)
        // hold the whole step, so the grade is 10 / 50, not the net rise 10 m over its 224 m
        assertThat(g.length(road)).isGreaterThan(200);
        assertThat(g.grade(road)).isCloseTo(10f / 50, within(1e-4f));
        assertThat(g.metadata()).containsEntry("terrain.spacing_m", "20")
                .containsEntry("terrain.classes.files", "classes.tif")
                .containsKey("terrain.dem.sha256");
        assertThat(g.metadata().get("terrain.dem.sha256")).isEqualTo(Checksums.sha256(dem, "raster file"));
    }

    @Test
    void sixteenNeighboursAddKnightMoves() {
        try (ElevationSource e = Rasters.openElevation(dem); ClassSource c = Rasters.openClasses(classes)) {
            Graph g = TerrainMerger.merge(roads(), e, c, params().withNeighbours(16), Progress.NONE).graph();
            int a = node(g, 2, 2);
            assertThat(g.findEdge(a, node(g, 4, 3))).isNotNegative();
            assertThat(g.findEdge(a, node(g, 3, 4))).isNotNegative();
            assertThat(g.findEdge(a, node(g, 0, 3))).isNotNegative();
            int terrain = 0;
            int[] out = new int[g.maxDegree()];
            for (int i = 0, k = g.outEdges(a, out); i < k; i++) {
                terrain += g.edgeKind(out[i]) == EdgeKind.TERRAIN ? 1 : 0;
            }
            assertThat(terrain).isEqualTo(16);
        }
    }

    @Test
    void projectedAndWgs84RastersOfTheSameGroundGiveTheSameTerrainNodes() throws Exception {
        Set<String> wgs = nodeSet(merge().graph());
        assertThat(wgs).hasSizeGreaterThan(400);
        for (int epsg : new int[]{32632, 3006}) {
            Path c = TestRasters.projected(dir, "classes-" + epsg + ".tif", epsg, GeoTiffWriter.SampleType.UINT8,
                    BOX, 4, Double.NaN, TerrainMergerTest::ground);
            Path d = TestRasters.projected(dir, "dem-" + epsg + ".tif", epsg, GeoTiffWriter.SampleType.FLOAT32,
                    BOX, 4, -32768, TerrainMergerTest::height);
            try (ElevationSource e = Rasters.openElevation(d); ClassSource cl = Rasters.openClasses(c)) {
                Graph g = TerrainMerger.merge(roads(), e, cl, params(), Progress.NONE).graph();
                assertThat(nodeSet(g)).as("terrain nodes from EPSG:%d rasters", epsg).isEqualTo(wgs);
                int a = node(g, 5, 5);
                assertThat(g.findEdge(a, node(g, 6, 5))).as("building blocks in EPSG:%d", epsg).isEqualTo(-1);
                int w = node(g, 12, 8);
                assertThat(g.elevation(w)).isEqualTo(100f);
                assertThat(g.grade(g.findEdge(w, node(g, 13, 8)))).isCloseTo(0.5f, within(0.01f));
            }
        }
    }

    @Test
    void tiltedPlaneGivesGradeAlongAndCrossSlopeAcross() {
        // heights rise 0.2 m per metre northwards: N-S edges have grade +-0.2, E-W edges cross-slope 0.2
        Path tilted = TestRasters.wgs84(dir, "tilted.tif", GeoTiffWriter.SampleType.FLOAT32, BOX, PIX, -32768,
                (lo, la) -> 100 + 0.2 * (la - BOX.minLat()) * KY);
        try (ElevationSource e = Rasters.openElevation(tilted); ClassSource c = Rasters.openClasses(classes)) {
            Graph g = TerrainMerger.merge(roads(), e, c, params(), Progress.NONE).graph();
            int a = node(g, 8, 10);
            int ns = g.findEdge(a, node(g, 8, 11));
            int ew = g.findEdge(a, node(g, 9, 10));
            int diag = g.findEdge(a, node(g, 9, 11));
            assertThat(g.grade(ns)).isCloseTo(0.2f, within(0.002f));
            assertThat(g.crossSlope(ns)).isCloseTo(0f, within(0.002f));
            assertThat(g.grade(ew)).isCloseTo(0f, within(0.002f));
            assertThat(g.crossSlope(ew)).isCloseTo(0.2f, within(0.002f));
            // 45 degrees: rise 0.2 * 20 m over 28.3 m, and the same share across
            assertThat(g.grade(diag)).isCloseTo((float) (0.2 / Math.sqrt(2)), within(0.002f));
            assertThat(g.crossSlope(diag)).isCloseTo((float) (0.2 / Math.sqrt(2)), within(0.002f));
            assertThat(g.grade(g.findEdge(node(g, 9, 11), a))).isCloseTo((float) (-0.2 / Math.sqrt(2)),
                    within(0.002f));
        }
    }

    static Set<String> nodeSet(Graph g) {
        Set<String> out = new TreeSet<>();
        for (int n = 0; n < g.nodeCount(); n++) {
            if (g.isNode(n) && g.nodeKind(n) == NodeKind.TERRAIN) {
                out.add(String.format(java.util.Locale.ROOT, "%.7f %.7f", g.lat(n), g.lon(n)));
            }
        }
        return out;
    }
}
