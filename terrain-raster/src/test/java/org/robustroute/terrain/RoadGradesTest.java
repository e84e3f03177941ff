package org.robustroute.terrain;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Path;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.graph.BBox;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.EdgeFlags;
import org.robustroute.graph.EdgeKind;
import org.robustroute.graph.GeoMath;
import org.robustroute.graph.Graph;
import org.robustroute.graph.LasClass;
import org.robustroute.graph.Progress;
import org.robustroute.graph.osm.OsmImporter;

/**
 * Road grades from the DEM (MODELS.md section 3) on testdata/osm/bridge-tunnel.osm over a generated DEM: a tunnel
 * under a ridge and a bridge over a valley take the straight line between their ends, not the surface; an
 * ordinary road over the ridge takes its steepest sustained grade, not its net rise (0), and the same road cut
 * into pieces shorter than the window reads about the same grade.
 */
class RoadGradesTest {
    static final BBox BOX = new BBox(11.498, 50.000, 11.512, 50.0045);
    static final double PIX = 1.0 / 7200;   // 0.5 arc-second: about 10 m x 15 m
    static final double RIDGE_LON = 11.5042;
    static final double RIDGE_SIGMA_DEG = 0.000838;   // about 60 m at 50 N

    @TempDir
    static Path dir;
    static Graph roads;
    static Graph merged;
    static ElevationSource dem;

    /** Flat 100 m with a 60 m ridge (Gaussian across, about 60 m wide) outside the valley band, a 40 m valley in it. */
    static double height(double lon, double lat) {
        boolean valleyBand = lat >= 50.0017 && lat <= 50.0027;
        if (valleyBand) {
            double u = (lon - 11.5077) / 0.00056;
            return 100 - 40 * Math.exp(-u * u);
        }
        double u = (lon - RIDGE_LON) / RIDGE_SIGMA_DEG;
        return 100 + 60 * Math.exp(-u * u);
    }

    @BeforeAll
    static void mergeFixture() {
        Path demFile = TestRasters.wgs84(dir, "dem.tif", GeoTiffWriter.SampleType.FLOAT32, BOX, PIX, Double.NaN,
                RoadGradesTest::height);
        Path classes = TestRasters.wgs84(dir, "classes.tif", GeoTiffWriter.SampleType.UINT8, BOX, PIX, Double.NaN,
                (lo, la) -> LasClass.GROUND);
        roads = OsmImporter.importFile(TestData.root().resolve("testdata/osm/bridge-tunnel.osm"),
                ConfigSource.defaults(), Progress.NONE).graph();
        TerrainParams p = TerrainParams.load(ConfigSource.defaults()).withSpacing(20).withBbox(BOX);
        assertThat(p.roadGradeWindowM()).isEqualTo(50);
        dem = Rasters.openElevation(demFile);
        try (ClassSource c = Rasters.openClasses(classes)) {
            merged = TerrainMerger.merge(roads, dem, c, p, Progress.NONE).graph();
        }
    }

    @AfterAll
    static void close() {
        dem.close();
    }

    private static int roadEdge(double lonFrom, double lonTo, double lat) {
        for (int e = 0; e < merged.edgeCount(); e++) {
            if (!merged.isEdge(e)) {
                continue;
            }
            if (merged.edgeKind(e) == EdgeKind.ROAD
                    && Math.abs(merged.lon(merged.source(e)) - lonFrom) < 1e-7
                    && Math.abs(merged.lon(merged.target(e)) - lonTo) < 1e-7
                    && Math.abs(merged.lat(merged.source(e)) - lat) < 1e-7) {
                return e;
            }
        }
        throw new AssertionError("no road edge " + lonFrom + " -> " + lonTo + " at " + lat);
    }

    /** Brute-force reference: the steepest rise over the window along a straight east-west road, 1 m steps. */
    private static double referenceSustained(double lonFrom, double lonTo, double lat, double windowM) {
        double metres = GeoMath.haversine(lat, lonFrom, lat, lonTo);
        double perMetre = (lonTo - lonFrom) / metres;
        double best = 0;
        for (double x = 0; x + windowM <= metres; x += 1) {
            double g = (height(lonFrom + (x + windowM) * perMetre, lat) - height(lonFrom + x * perMetre, lat))
                    / windowM;
            best = Math.abs(g) > Math.abs(best) ? g : best;
        }
        return best;
    }

    @Test
    void tunnelUnderTheRidgeTakesTheStraightLineBetweenItsPortals() {
        // the tunnel is two ways meeting under the ridge top (160 m on the surface); its portals are at 100 m
        int a = roadEdge(11.5021, 11.5042, 50.0010);
        int b = roadEdge(11.5042, 11.5063, 50.0010);
        assertThat(merged.hasFlag(a, EdgeFlags.TUNNEL)).isTrue();
        int middle = merged.target(a);
        assertThat(dem.elevation(merged.lon(middle), merged.lat(middle))).as("DEM over the tunnel").isGreaterThan(155);
        double portalIn = merged.elevation(merged.source(a));
        double portalOut = merged.elevation(merged.target(b));
        assertThat(portalIn).isCloseTo(100, within(0.5));
        // the node under the ridge lies on the line between the portals, not on the surface 60 m above
        double along = merged.length(a) / (merged.length(a) + merged.length(b));
        assertThat((double) merged.elevation(middle)).isCloseTo(portalIn + along * (portalOut - portalIn),
                within(0.01));
        double straight = (portalOut - portalIn) / (merged.length(a) + merged.length(b));
        assertThat((double) merged.grade(a)).isCloseTo(straight, within(1e-5));
        assertThat((double) merged.grade(b)).isCloseTo(straight, within(1e-5));
        assertThat((double) Math.abs(merged.grade(a))).isLessThan(0.005);
        // the other direction climbs the same line the other way
        assertThat((double) merged.grade(roadEdge(11.5063, 11.5042, 50.0010))).isCloseTo(-straight, within(1e-5));
    }

    @Test
    void bridgeOverTheValleyTakesTheStraightLineBetweenItsAbutments() {
        int a = roadEdge(11.5056, 11.5077, 50.0022);
        int b = roadEdge(11.5077, 11.5098, 50.0022);
        assertThat(merged.hasFlag(a, EdgeFlags.BRIDGE)).isTrue();
        int middle = merged.target(a);
        // the DEM under the middle of the bridge is the valley floor, 40 m down; the deck is not
        assertThat(dem.elevation(merged.lon(middle), merged.lat(middle))).as("DEM under the bridge").isLessThan(61);
        assertThat((double) merged.elevation(middle)).isCloseTo(100, within(0.5));
        double straight = (merged.elevation(merged.target(b)) - merged.elevation(merged.source(a)))
                / (merged.length(a) + merged.length(b));
        assertThat((double) merged.grade(a)).isCloseTo(straight, within(1e-5));
        assertThat((double) Math.abs(merged.grade(a))).isLessThan(0.005);
        assertThat((double) Math.abs(merged.grade(b))).isLessThan(0.005);
        // under the old rule (net rise on the DEM) each half would read 40 m over about 150 m
        double oldRule = (dem.elevation(merged.lon(middle), merged.lat(middle))
                - merged.elevation(merged.source(a))) / merged.length(a);
        assertThat(oldRule).isLessThan(-0.25);
    }

    @Test
    void ordinaryRoadOverTheRidgeTakesItsSteepestSustainedGradeNotItsNetRise() {
        int e = roadEdge(11.5010, 11.5074, 50.0035);
        double net = (merged.elevation(merged.target(e)) - merged.elevation(merged.source(e))) / merged.length(e);
        assertThat(Math.abs(net)).isLessThan(0.01);
        double reference = referenceSustained(11.5010, 11.5074, 50.0035, 50);
        // the flank 60 exp(-x^2 / 60^2) is steepest (0.858) at x = 42 m; over 50 m its mean is about 0.77
        assertThat(Math.abs(reference)).isBetween(0.74, 0.79);
        // the ridge is symmetric: up and down flank are equally steep, either may be the one reported
        assertThat((double) Math.abs(merged.grade(e))).isCloseTo(Math.abs(reference), within(0.02));
        // the reverse edge reads the same window the other way
        assertThat((double) merged.grade(roadEdge(11.5074, 11.5010, 50.0035)))
                .isCloseTo(-merged.grade(e), within(1e-3));
    }

    @Test
    void roadCutIntoPiecesShorterThanTheWindowReadsTheGradeOfTheWholeRoad() {
        double whole = Math.abs(merged.grade(roadEdge(11.5010, 11.5074, 50.0035)));
        double steepest = 0;
        int pieces = 0;
        for (int e = 0; e < merged.edgeCount(); e++) {
            if (!merged.isEdge(e)) {
                continue;
            }
            if (onSplitRoad(e)) {
                assertThat(merged.length(e)).isLessThan(20);
                steepest = Math.max(steepest, Math.abs(merged.grade(e)));
                pieces++;
            }
        }
        assertThat(pieces).isEqualTo(2 * 32);
        // each piece takes the 50 m window centred on it: the steepest of them is within a few per cent of the
        // whole road's; the pieces' own net rise would read the flank's steepest point, 0.858
        assertThat(steepest).isCloseTo(whole, within(0.03));
        double netRiseSteepest = 0;
        for (int e = 0; e < merged.edgeCount(); e++) {
            if (!merged.isEdge(e)) {
                continue;
            }
            if (onSplitRoad(e)) {
                netRiseSteepest = Math.max(netRiseSteepest, Math.abs(merged.elevation(merged.target(e))
                        - merged.elevation(merged.source(e))) / merged.length(e));
            }
        }
        assertThat(netRiseSteepest).isGreaterThan(whole + 0.05);
    }

    @Test
    void shortEdgeAtABridgeLaysItsWindowAwayFromTheBridge() {
        // a 20 m approach ending at a bridge whose abutment stands on the valley's flank: the window must not
        // reach past the abutment, where the DEM is the valley under the bridge
        double lat = 50.0022;
        double west = 11.50652;
        double abutment = 11.5068;
        org.robustroute.graph.GraphBuilder b = new org.robustroute.graph.GraphBuilder();
        int n0 = b.addNode(lat, west, Float.NaN, org.robustroute.graph.NodeKind.ROAD);
        int n1 = b.addNode(lat, abutment, Float.NaN, org.robustroute.graph.NodeKind.ROAD);
        int n2 = b.addNode(lat, 11.5086, Float.NaN, org.robustroute.graph.NodeKind.ROAD);
        b.addEdge(n0, n1, edge(lat, west, abutment, 0), null);
        b.addEdge(n1, n2, edge(lat, abutment, 11.5086, EdgeFlags.BRIDGE), null);
        Graph g = b.build();
        RoadGrades grades = new RoadGrades(g, dem, 50, 1);
        float[] z = grades.nodeHeights();
        double approach = grades.grade(0, z);
        assertThat(g.length(0)).isBetween(19.0, 21.0);
        // reference: the 50 m ending at the abutment, on the analytic DEM
        double perMetre = (abutment - west) / g.length(0);
        double reference = (height(abutment, lat) - height(abutment - 50 * perMetre, lat)) / 50;
        assertThat(approach).isCloseTo(reference, within(0.01));
        // a window centred on the edge would reach 15 m into the valley: steeper downhill
        double centred = (height(abutment + 15 * perMetre, lat) - height(west - 15 * perMetre, lat)) / 50;
        assertThat(centred).isLessThan(reference - 0.05);
    }

    private static org.robustroute.graph.EdgeAttributes edge(double lat, double lonFrom, double lonTo, int flags) {
        org.robustroute.graph.EdgeAttributes a = new org.robustroute.graph.EdgeAttributes();
        a.kind = EdgeKind.ROAD;
        a.lengthM = GeoMath.haversine(lat, lonFrom, lat, lonTo);
        a.flags = flags;
        return a;
    }

    @Test
    void taggedInclineWinsOverTheDem() {
        int up = roadEdge(11.5010, 11.5074, 50.0030);
        assertThat(merged.osmWayId(up)).isEqualTo(970);
        // the DEM reads the ridge's flank (0.77); the tag says 5 % along the way, -5 % the other way
        assertThat((double) merged.grade(up)).isCloseTo(0.05, within(1e-6));
        assertThat((double) merged.grade(roadEdge(11.5074, 11.5010, 50.0030))).isCloseTo(-0.05, within(1e-6));
    }

    /** @return true for an edge of the road cut into short pieces (both ends on its latitude) */
    private static boolean onSplitRoad(int e) {
        return merged.edgeKind(e) == EdgeKind.ROAD && Math.abs(merged.lat(merged.source(e)) - 50.0041) < 1e-7
                && Math.abs(merged.lat(merged.target(e)) - 50.0041) < 1e-7;
    }

    private static double steepestOnTheRidgeRoad(RoadGrades g) {
        float[] z = g.nodeHeights();
        double steepest = 0;
        for (int e = 0; e < roads.edgeCount(); e++) {
            if (Math.abs(roads.lat(roads.source(e)) - 50.0035) < 1e-7
                    && Math.abs(roads.lat(roads.target(e)) - 50.0035) < 1e-7) {
                steepest = Math.max(steepest, Math.abs(g.grade(e, z)));
            }
        }
        return steepest;
    }

    @Test
    void aWindowShorterThanTheDemPixelIsWidenedToThePixel() {
        double pixel = SegmentValidator.maxPixelM(dem);
        assertThat(pixel).isCloseTo(15.4, within(0.1));   // half an arc-second of latitude
        RoadGrades oneMetre = new RoadGrades(roads, dem, 1, 1);
        assertThat(oneMetre.windowM()).isEqualTo(pixel);
        assertThat(steepestOnTheRidgeRoad(oneMetre)).isEqualTo(steepestOnTheRidgeRoad(new RoadGrades(roads, dem,
                pixel, 1)));
        // over one pixel the flank's mean is a little below its steepest point
        assertThat(steepestOnTheRidgeRoad(oneMetre)).isBetween(0.83, 0.858);
        // without the floor, a 1 m window sampled every metre reads the steepest point of the bilinear DEM, 0.858
        RoadGrades noFloor = new RoadGrades(roads, dem, 1, 0);
        assertThat(noFloor.windowM()).isEqualTo(1);
        assertThat(steepestOnTheRidgeRoad(noFloor)).isCloseTo(0.858, within(0.03));
    }
}
