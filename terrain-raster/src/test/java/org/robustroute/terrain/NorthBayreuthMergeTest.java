package org.robustroute.terrain;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.awt.image.Raster;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.BBox;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.EdgeFlags;
import org.robustroute.graph.EdgeKind;
import org.robustroute.graph.GeoMath;
import org.robustroute.graph.Graph;
import org.robustroute.graph.LasClass;
import org.robustroute.graph.NodeKind;
import org.robustroute.graph.Progress;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.osm.OsmImporter;
import org.robustroute.graph.osm.RoadConfig;
import org.robustroute.graph.routing.Dijkstra;
import org.robustroute.graph.routing.SearchEnds;
import org.robustroute.graph.routing.SearchResult;
import org.robustroute.graph.routing.ShortestPathTree;

/** The merge on the shared North Bayreuth data, checked against an independent reading of the class raster. */
class NorthBayreuthMergeTest {
    static final BBox BOX = new BBox(11.4807, 49.9721, 11.6053, 50.0470);
    // geotransform of north-bayreuth_landclass_las.tif (PROVENANCE.md): 1" pixels from the upper-left corner
    static final double WEST = 11.389583333333334;
    static final double NORTH = 50.105416666666663;

    static Graph roads;
    static Graph merged;
    static TerrainReport report;

    @BeforeAll
    static void build() {
        roads = OsmImporter.importFile(TestData.shared("north-bayreuth.osm.pbf"), RoadConfig.load(), Progress.NONE)
                .graph();
        try (ElevationSource dem = Rasters.openElevation(TestData.shared("north-bayreuth_srtm3_dem.tif"));
             ClassSource cls = Rasters.openClasses(TestData.shared("north-bayreuth_landclass_las.tif"))) {
            TerrainMerger.MergeResult r = TerrainMerger.merge(roads, dem, cls,
                    TerrainParams.load(ConfigSource.defaults()).withBbox(BOX), Progress.NONE);
            merged = r.graph();
            report = r.report();
        }
    }

    @Test
    void bridgesAndTunnelsReadTheGradeBetweenTheirEndsAndRoadsTheirSustainedGrade() throws Exception {
        Raster classes = RastersTest.readWithImageIo(TestData.shared("north-bayreuth_landclass_las.tif"));
        int structures = 0;
        int steepBefore = 0;
        int steepAfter = 0;
        int overWater = 0;
        double steepestOverWater = 0;
        double roadM = 0;
        double over12Before = 0;
        double over12After = 0;
        double over25Before = 0;
        double over25After = 0;
        try (ElevationSource dem = Rasters.openElevation(TestData.shared("north-bayreuth_srtm3_dem.tif"))) {
            for (int e = 0; e < merged.edgeCount(); e++) {
                if (!merged.isEdge(e)) {
                    continue;
                }
                if (merged.edgeKind(e) != EdgeKind.ROAD || Float.isNaN(merged.grade(e))) {
                    continue;
                }
                int s = merged.source(e);
                int t = merged.target(e);
                double len = merged.length(e);
                // the old rule: the net rise between the DEM heights of the end nodes
                double before = (dem.elevation(merged.lon(t), merged.lat(t)) - dem.elevation(merged.lon(s),
                        merged.lat(s))) / len;
                double after = merged.grade(e);
                roadM += len;
                over12Before += Math.abs(before) > 0.12 ? len : 0;
                over12After += Math.abs(after) > 0.12 ? len : 0;
                over25Before += Math.abs(before) > 0.25 ? len : 0;
                over25After += Math.abs(after) > 0.25 ? len : 0;
                if (!merged.hasFlag(e, EdgeFlags.BRIDGE) && !merged.hasFlag(e, EdgeFlags.TUNNEL)) {
                    continue;
                }
                structures++;
                steepBefore += Math.abs(before) > 0.12 ? 1 : 0;
                steepAfter += Math.abs(after) > 0.12 ? 1 : 0;
                // every structure edge reads the straight line its end nodes lie on
                assertThat(after).as("structure edge %d", e).isCloseTo(
                        (merged.elevation(t) - merged.elevation(s)) / len, within(1e-4));
                if (merged.hasFlag(e, EdgeFlags.BRIDGE) && crossesWater(classes, e)) {
                    overWater++;
                    steepestOverWater = Math.max(steepestOverWater, Math.abs(after));
                }
            }
        }
        System.out.printf(java.util.Locale.ROOT, "road grades: %d bridge or tunnel edges, over 12 %%: %d before"
                        + " (net rise on the DEM), %d after; %d bridge edges over water, steepest %.3f; road length"
                        + " over 12 %%: %.2f %% before, %.2f %% after; over 25 %%: %.3f %% before, %.3f %% after, of"
                        + " %.0f km%n", structures, steepBefore, steepAfter, overWater, steepestOverWater,
                100 * over12Before / roadM, 100 * over12After / roadM, 100 * over25Before / roadM,
                100 * over25After / roadM, roadM / 1000);
        assertThat(structures).isEqualTo(67);
        // North Bayreuth's structures are single edges between junctions, so the straight line between their ends
        // is the net rise; the four over 12 % are two footbridges (56 and 77 m) whose ends SRTM puts 8 and 12 m
        // apart in height
        assertThat(steepAfter).isEqualTo(steepBefore).isEqualTo(4);
        // the bridges over the Roter Main and its ponds
        assertThat(overWater).isEqualTo(8);
        assertThat(steepestOverWater).isLessThan(0.08);
        // roads: the steepest 185 m (two SRTM3 pixels) along each edge instead of its net rise. More road length is
        // over 12 % (a road over a hill and down again no longer reads 0); less over 25 % (a short edge no longer
        // reads its few metres of DEM)
        assertThat(100 * over12Before / roadM).isCloseTo(2.43, within(0.01));
        assertThat(100 * over12After / roadM).isCloseTo(6.90, within(0.01));
        assertThat(100 * over25Before / roadM).isCloseTo(0.017, within(0.001));
        assertThat(100 * over25After / roadM).isCloseTo(0.003, within(0.001));
    }

    /** @return true when a class pixel along the edge's straight line is water */
    private static boolean crossesWater(Raster classes, int e) {
        double lon0 = merged.lon(merged.source(e));
        double lat0 = merged.lat(merged.source(e));
        double lon1 = merged.lon(merged.target(e));
        double lat1 = merged.lat(merged.target(e));
        int n = (int) Math.ceil(merged.length(e)) + 1;
        for (int k = 0; k <= n; k++) {
            double t = (double) k / n;
            int col = (int) Math.floor((lon0 + (lon1 - lon0) * t - WEST) * 3600);
            int row = (int) Math.floor((NORTH - (lat0 + (lat1 - lat0) * t)) * 3600);
            if (col >= 0 && row >= 0 && col < classes.getWidth() && row < classes.getHeight()
                    && classes.getSample(col, row, 0) == LasClass.WATER) {
                return true;
            }
        }
        return false;
    }

    @Test
    void noTerrainOrLinkEdgeCrossesABuildingAndEveryWaterCrossingIsFlagged() throws Exception {
        Raster classes = RastersTest.readWithImageIo(TestData.shared("north-bayreuth_landclass_las.tif"));
        long checked = 0;
        long water = 0;
        long buildingHits = 0;
        long unflaggedWater = 0;
        long otherBlocked = 0;
        for (int e = 0; e < merged.edgeCount(); e++) {
            if (!merged.isEdge(e)) {
                continue;
            }
            if (!merged.edgeKind(e).isOffRoad()) {
                continue;
            }
            checked++;
            double lon0 = merged.lon(merged.source(e));
            double lat0 = merged.lat(merged.source(e));
            double lon1 = merged.lon(merged.target(e));
            double lat1 = merged.lat(merged.target(e));
            int n = (int) Math.ceil(merged.length(e)) + 1;     // a sample every metre or closer
            boolean sawWater = false;
            for (int k = 0; k <= n; k++) {
                double t = (double) k / n;
                int col = (int) Math.floor((lon0 + (lon1 - lon0) * t - WEST) * 3600);
                int row = (int) Math.floor((NORTH - (lat0 + (lat1 - lat0) * t)) * 3600);
                int c = classes.getSample(col, row, 0);
                if (c == LasClass.BUILDING) {
                    buildingHits++;
                } else if (c == LasClass.WATER) {
                    sawWater = true;
                } else if (c == LasClass.UNCLASSIFIED) {
                    otherBlocked++;
                }
            }
            if (sawWater) {
                water++;
                if (!merged.hasFlag(e, EdgeFlags.WATER) || merged.landClass(e) != LasClass.WATER) {
                    unflaggedWater++;
                }
            }
        }
        assertThat(checked).isGreaterThan(1_000_000);
        assertThat(buildingHits).as("samples of off-road edges on building pixels").isZero();
        assertThat(otherBlocked).as("samples on unclassified (impassable) pixels").isZero();
        assertThat(unflaggedWater).as("edges over water without the WATER flag").isZero();
        assertThat(water).as("edges over the Roter Main and ponds").isGreaterThan(100);
        assertThat(report.rejectedEdges().get("impassable class 6")).isGreaterThan(1000);
    }

    @Test
    void everyTerrainNodeLiesOnBuildableGroundWithAHeight() throws Exception {
        Raster classes = RastersTest.readWithImageIo(TestData.shared("north-bayreuth_landclass_las.tif"));
        int terrain = 0;
        for (int n = 0; n < merged.nodeCount(); n++) {
            if (!merged.isNode(n)) {
                continue;
            }
            if (merged.nodeKind(n) != NodeKind.TERRAIN) {
                continue;
            }
            terrain++;
            int c = classes.getSample((int) Math.floor((merged.lon(n) - WEST) * 3600),
                    (int) Math.floor((NORTH - merged.lat(n)) * 3600), 0);
            assertThat(c).isIn(2, 3, 4, 5, 9, 11);
            assertThat(merged.elevation(n)).isBetween(285f, 606f);
        }
        assertThat(terrain).isEqualTo(report.terrainNodes()).isGreaterThan(150_000);
        for (int n = 0; n < roads.nodeCount(); n++) {
            if (BOX.contains(roads.lat(n), roads.lon(n))) {
                assertThat(merged.elevation(n)).isBetween(300f, 567f);
            }
        }
    }

    @Test
    void offRoadRouteShortcutsALongRoadDetour() {
        Weighting roadOnly = lengthWeighting(roads, false);
        // the pair of road nodes, 150..400 m apart in the box, with the longest road detour
        int bestU = -1;
        int bestV = -1;
        double bestRoad = 0;
        double bestStraight = 0;
        for (int u = 0; u < roads.nodeCount(); u++) {
            if (!BOX.contains(roads.lat(u), roads.lon(u))) {
                continue;
            }
            ShortestPathTree spt = new ShortestPathTree(roadOnly, false, new int[]{u}, new double[]{0}, 20_000);
            for (int v = 0; v < roads.nodeCount(); v++) {
                if (v == u || !BOX.contains(roads.lat(v), roads.lon(v))) {
                    continue;
                }
                double straight = GeoMath.haversine(roads.lat(u), roads.lon(u), roads.lat(v), roads.lon(v));
                double road = spt.weight(v);
                if (straight >= 150 && straight <= 400 && Double.isFinite(road)
                        && road - straight > bestRoad - bestStraight) {
                    bestU = u;
                    bestV = v;
                    bestRoad = road;
                    bestStraight = straight;
                }
            }
        }
        assertThat(bestRoad).as("road detour between two roads %.0f m apart", bestStraight).isGreaterThan(3000);
        SearchResult off = new Dijkstra(lengthWeighting(merged, true)).search(SearchEnds.of(bestU, bestV));
        assertThat(off.found()).isTrue();
        assertThat(off.weight()).as("off-road route between road nodes %d and %d", bestU, bestV)
                .isLessThan(2 * bestStraight).isLessThan(bestRoad / 4);
        boolean terrain = false;
        boolean link = false;
        for (int e : off.edges()) {
            terrain |= merged.edgeKind(e) == EdgeKind.TERRAIN;
            link |= merged.edgeKind(e) == EdgeKind.LINK;
            assertThat(merged.hasFlag(e, EdgeFlags.WATER)).isFalse();
        }
        assertThat(terrain).isTrue();
        assertThat(link).isTrue();
    }

    @Test
    void twoSrtmTilesAcrossFiftyNorthGiveTheSameGraphAsTheGeoTiffCutFromThem() {
        // the study box straddles 50 N, the border between N49E011 and N50E011: nodes there take heights from
        // either tile and edges across it are sampled in both
        try (ElevationSource hgt = Rasters.openElevation(TestData.shared("N49E011.hgt.zip"),
                TestData.shared("N50E011.hgt.zip"));
             ClassSource cls = Rasters.openClasses(TestData.shared("north-bayreuth_landclass_las.tif"))) {
            Graph g = TerrainMerger.merge(roads, hgt, cls, TerrainParams.load(ConfigSource.defaults()).withBbox(BOX),
                    Progress.NONE).graph();
            assertThat(g.nodeCount()).isEqualTo(merged.nodeCount());
            assertThat(g.edgeCount()).isEqualTo(merged.edgeCount());
            int south = 0;
            int north = 0;
            for (int n = 0; n < g.nodeCount(); n++) {
                if (!g.isNode(n)) {
                    continue;
                }
                assertThat(g.lat(n)).isEqualTo(merged.lat(n));
                assertThat(g.elevation(n)).as("node %d at %f, %f", n, g.lat(n), g.lon(n))
                        .isCloseTo(merged.elevation(n), org.assertj.core.api.Assertions.within(0.01f));
                if (g.nodeKind(n) == NodeKind.TERRAIN) {
                    south += g.lat(n) < 50 ? 1 : 0;
                    north += g.lat(n) > 50 ? 1 : 0;
                }
            }
            assertThat(south).isGreaterThan(10_000);
            assertThat(north).isGreaterThan(10_000);
            double roadGradeDiff = 0;
            for (int e = 0; e < g.edgeCount(); e++) {
                if (!g.isEdge(e)) {
                    continue;
                }
                assertThat(g.target(e)).isEqualTo(merged.target(e));
                if (g.edgeKind(e) == EdgeKind.ROAD) {
                    // a road is sampled every half DEM pixel, measured in each raster's middle (60.2 m wide in
                    // N49E011, 59.8 m in the GeoTIFF): the samples sit a little apart, so its steepest window may
                    // differ by a few tenths of a per cent
                    roadGradeDiff = Math.max(roadGradeDiff, Math.abs(g.grade(e) - merged.grade(e)));
                    continue;
                }
                // the rise along a terrain or link edge agrees to float precision of the heights (short links too)
                assertThat((g.grade(e) - merged.grade(e)) * g.length(e)).as("rise along edge %d", e)
                        .isCloseTo(0, org.assertj.core.api.Assertions.within(0.02));
            }
            System.out.printf(java.util.Locale.ROOT, "HGT vs GeoTIFF: road grades differ by at most %.5f%n",
                    roadGradeDiff);
            assertThat(roadGradeDiff).isLessThan(0.002);
            assertThat(g.metadata().get("terrain.dem.files")).isEqualTo("N49E011.hgt.zip,N50E011.hgt.zip");
        }
    }

    /** Cost = length; off-road edges only when allowed, never over water. */
    static Weighting lengthWeighting(Graph g, boolean offRoad) {
        return new Weighting() {
            @Override
            public Graph graph() {
                return g;
            }

            @Override
            public double weight(int edge) {
                if (g.edgeKind(edge).isOffRoad() && (!offRoad || g.hasFlag(edge, EdgeFlags.WATER))) {
                    return Double.POSITIVE_INFINITY;
                }
                return g.length(edge);
            }

            @Override
            public double minWeightPerMetre() {
                return 1;
            }

            @Override
            public String name() {
                return "length";
            }
        };
    }
}
