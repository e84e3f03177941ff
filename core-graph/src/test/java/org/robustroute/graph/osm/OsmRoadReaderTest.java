package org.robustroute.graph.osm;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.EdgeFlags;
import org.robustroute.graph.GeoMath;
import org.robustroute.graph.Graph;
import org.robustroute.graph.NodeKind;
import org.robustroute.graph.Progress;
import org.robustroute.graph.RoadClass;
import org.robustroute.graph.RoadSpeeds;
import org.robustroute.graph.Surface;

/** The reader on the hand-written fixtures of testdata/osm, before the connectivity step. */
class OsmRoadReaderTest {
    static final RoadSpeeds SPEEDS = RoadConfig.load();

    ImportWarnings warnings = new ImportWarnings();
    OsmRoadReader reader;

    static Path fixture(String name) {
        return Path.of(System.getProperty("robustroute.root"), "testdata", "osm", name);
    }

    Graph read(String name) {
        reader = new OsmRoadReader(SPEEDS, warnings, Progress.NONE);
        return reader.read(fixture(name)).build();
    }

    static List<Integer> edgesOfWay(Graph g, long way) {
        List<Integer> r = new ArrayList<>();
        for (int e = 0; e < g.edgeCount(); e++) {
            if (g.osmWayId(e) == way) {
                r.add(e);
            }
        }
        return r;
    }

    static Set<Long> keptWays(Graph g) {
        Set<Long> s = new TreeSet<>();
        for (int e = 0; e < g.edgeCount(); e++) {
            s.add(g.osmWayId(e));
        }
        return s;
    }

    /** @return the node at the coordinate, -1 when none */
    static int nodeAt(Graph g, double lat, double lon) {
        for (int n = 0; n < g.nodeCount(); n++) {
            if (g.lat(n) == lat && g.lon(n) == lon) {
                return n;
            }
        }
        return -1;
    }

    @Test
    void sharedNodeSplitsBothWaysAndInnerPointsBecomeGeometry() {
        Graph g = read("junction-split.osm");
        assertThat(g.nodeCount()).as("nodes 1, 3, 5, 6, 7").isEqualTo(5);
        assertThat(g.edgeCount()).as("four two-way stretches").isEqualTo(8);
        int n1 = nodeAt(g, 50.0, 11.5);
        int n3 = nodeAt(g, 50.0, 11.502);
        int n5 = nodeAt(g, 50.0, 11.504);
        assertThat(nodeAt(g, 50.0, 11.501)).as("node 2 stays geometry").isEqualTo(-1);
        int e13 = g.findEdge(n1, n3);
        assertThat(e13).isNotNegative();
        assertThat(g.pointCount(e13)).isEqualTo(3);
        assertThat(g.pointLon(e13, 1)).isEqualTo(11.501);
        assertThat(g.findEdge(n3, n5)).isNotNegative();
        for (int n = 0; n < g.nodeCount(); n++) {
            assertThat(g.nodeKind(n)).isEqualTo(NodeKind.ROAD);
            assertThat(g.elevation(n)).isNaN();
        }
    }

    @Test
    void twoWayStretchHasTwoEdgesWithReversedGeometryAndEqualLength() {
        Graph g = read("junction-split.osm");
        int n1 = nodeAt(g, 50.0, 11.5);
        int n3 = nodeAt(g, 50.0, 11.502);
        int fwd = g.findEdge(n1, n3);
        int bwd = g.findEdge(n3, n1);
        assertThat(bwd).isEqualTo(g.reverseEdge(fwd));
        assertThat(g.length(bwd)).isEqualTo(g.length(fwd));
        assertThat(g.pointLon(bwd, 1)).isEqualTo(11.501);
        assertThat(g.hasFlag(fwd, EdgeFlags.ONEWAY)).isFalse();
    }

    @Test
    void lengthIsTheGeodesicAlongTheGeometry() {
        Graph g = read("junction-split.osm");
        int e = g.findEdge(nodeAt(g, 50.0, 11.5), nodeAt(g, 50.0, 11.502));
        double expected = GeoMath.distance(50.0, 11.5, 50.0, 11.501) + GeoMath.distance(50.0, 11.501, 50.0, 11.502);
        assertThat(g.length(e)).isCloseTo(expected, within(1e-9));
        assertThat(g.length(e)).as("0.002 degrees of longitude at 50 N").isCloseTo(143.4, within(0.5));
    }

    @Test
    void edgeNameIsRefThenName() {
        Graph g = read("junction-split.osm");
        assertThat(edgesOfWay(g, 100)).allSatisfy(e -> assertThat(g.name(e)).isEqualTo("B 22 Bayreuther Straße"));
        assertThat(edgesOfWay(g, 101)).allSatisfy(e -> assertThat(g.name(e)).isEqualTo("Lindenweg"));
        assertThat(edgesOfWay(g, 100)).allSatisfy(e -> assertThat(g.roadClass(e)).isEqualTo(RoadClass.SECONDARY));
    }

    @Test
    void onewayValuesGiveOneEdgeInTheAllowedDirection() {
        Graph g = read("oneway.osm");
        for (long way : new long[] {200, 202, 203, 206}) {
            List<Integer> es = edgesOfWay(g, way);
            assertThat(es).as("way %d", way).hasSize(1);
            int e = es.get(0);
            assertThat(g.lon(g.source(e))).as("way %d runs forward", way).isEqualTo(11.5);
            assertThat(g.hasFlag(e, EdgeFlags.ONEWAY)).isTrue();
        }
        List<Integer> back = edgesOfWay(g, 201);
        assertThat(back).hasSize(1);
        assertThat(g.lon(g.source(back.get(0)))).as("oneway=-1 runs against the node order").isEqualTo(11.501);
        assertThat(g.hasFlag(back.get(0), EdgeFlags.ONEWAY)).isTrue();
    }

    @Test
    void twoWayValuesAndNoTagGiveBothDirections() {
        Graph g = read("oneway.osm");
        for (long way : new long[] {204, 205, 208}) {
            assertThat(edgesOfWay(g, way)).as("way %d", way).hasSize(2)
                    .allSatisfy(e -> assertThat(g.hasFlag(e, EdgeFlags.ONEWAY)).isFalse());
        }
    }

    @Test
    void reversibleWayIsLeftOutAndUnknownOnewayWarns() {
        Graph g = read("oneway.osm");
        assertThat(edgesOfWay(g, 207)).isEmpty();
        assertThat(reader.reversibleSkipped()).isEqualTo(1);
        assertThat(warnings.count()).isEqualTo(1);
        assertThat(warnings.first().get(0)).isEqualTo("way 208: unknown oneway='maybe'; the road is taken as two-way");
    }

    @Test
    void roundaboutIsOnewayAndFlaggedAndSplitAtItsJunctions() {
        Graph g = read("roundabout.osm");
        int n1 = nodeAt(g, 49.9995, 11.5);
        int n3 = nodeAt(g, 50.0005, 11.5);
        List<Integer> ring = edgesOfWay(g, 300);
        assertThat(ring).hasSize(2);
        int a = g.findEdge(n1, n3);
        int b = g.findEdge(n3, n1);
        assertThat(ring).containsExactlyInAnyOrder(a, b);
        assertThat(g.pointLon(a, 1)).as("1 -> 3 passes node 2 in the east").isEqualTo(11.5007);
        assertThat(g.pointLon(b, 1)).as("3 -> 1 passes node 4 in the west").isEqualTo(11.4993);
        for (int e : ring) {
            assertThat(g.hasFlag(e, EdgeFlags.ROUNDABOUT | EdgeFlags.ONEWAY)).isTrue();
        }
        assertThat(edgesOfWay(g, 301)).hasSize(2)
                .allSatisfy(e -> assertThat(g.hasFlag(e, EdgeFlags.ROUNDABOUT)).isFalse());
    }

    @Test
    void onlyAreasNonRoadsAndWaysClosedToEveryVehicleAreLeftOut() {
        Graph g = read("access.osm");
        // private, destination and category-closed ways stay for the weighting to decide per vehicle
        assertThat(keptWays(g)).containsExactly(400L, 401L, 402L, 403L, 404L, 405L, 407L, 409L, 410L, 411L);
        assertThat(reader.roadWaysKept()).isEqualTo(10);
        assertThat(reader.waysRead()).isEqualTo(13);
    }

    @Test
    void maxspeedValuesAreReadInKmh() {
        Graph g = read("maxspeed.osm");
        assertThat(speedOf(g, 500)).isEqualTo(50f);
        assertThat(speedOf(g, 501)).isCloseTo(48.28f, within(0.01f));
        assertThat(speedOf(g, 502)).as("none: the configured typical speed").isEqualTo(130f);
        assertThat(speedOf(g, 503)).isEqualTo(7f);
        assertThat(speedOf(g, 504)).isEqualTo(50f);
        assertThat(speedOf(g, 505)).isEqualTo(100f);
        assertThat(speedOf(g, 506)).isEqualTo(30f);
        assertThat(speedOf(g, 507)).as("signals").isNaN();
        assertThat(speedOf(g, 508)).as("unreadable").isNaN();
        assertThat(speedOf(g, 510)).isEqualTo(130f);
        assertThat(speedOf(g, 511)).as("code not in config").isNaN();
        assertThat(speedOf(g, 512)).isCloseTo(37.04f, within(0.01f));
        assertThat(speedOf(g, 513)).as("no maxspeed").isNaN();
    }

    @Test
    void implicitCodeWithoutMaxspeedGivesTheSpeed() {
        Graph g = read("maxspeed.osm");
        assertThat(speedOf(g, 514)).as("source:maxspeed=DE:rural").isEqualTo(100f);
        assertThat(speedOf(g, 515)).as("maxspeed:type=DE:urban").isEqualTo(50f);
        assertThat(speedOf(g, 516)).as("source:maxspeed=sign says nothing").isNaN();
    }

    @Test
    void maxspeedForwardAndBackwardApplyPerDirection() {
        Graph g = read("maxspeed.osm");
        List<Integer> es = edgesOfWay(g, 509);
        assertThat(es).hasSize(2);
        for (int e : es) {
            boolean forward = g.lon(g.source(e)) == 11.5;
            assertThat(g.speedKmh(e)).isEqualTo(forward ? 70f : 40f);
        }
    }

    @Test
    void unreadableMaxspeedIsACountedWarningNamingWayAndValue() {
        read("maxspeed.osm");
        assertThat(warnings.count()).isEqualTo(2);
        assertThat(warnings.first()).containsExactly(
                "way 508: cannot read maxspeed='fast' (expected a number, a number with mph/knots, none, walk or a"
                        + " code such as DE:urban); the road's class speed is used instead",
                "way 511: cannot read maxspeed='FR:urban' (the code is not listed under implicit_maxspeed_kmh in"
                        + " config/roads.yaml; add it there); the road's class speed is used instead");
    }

    static float speedOf(Graph g, long way) {
        List<Integer> es = edgesOfWay(g, way);
        assertThat(es).as("edges of way %d", way).hasSize(2);
        assertThat(Float.floatToIntBits(g.speedKmh(es.get(1)))).as("both directions")
                .isEqualTo(Float.floatToIntBits(g.speedKmh(es.get(0))));
        return g.speedKmh(es.get(0));
    }

    @Test
    void bridgeTunnelFordAndSurfaceAreKept() {
        Graph g = read("attributes.osm");
        assertThat(edgesOfWay(g, 700)).allSatisfy(e -> {
            assertThat(g.flags(e)).isEqualTo(EdgeFlags.BRIDGE);
            assertThat(g.surface(e)).isEqualTo(Surface.ASPHALT);
            assertThat(g.name(e)).isEqualTo("B 22");
        });
        assertThat(edgesOfWay(g, 701)).allSatisfy(e -> {
            assertThat(g.flags(e)).isEqualTo(EdgeFlags.TUNNEL);
            assertThat(g.surface(e)).isEqualTo(Surface.CONCRETE);
            assertThat(g.name(e)).isEqualTo("Tunnelstraße");
        });
        assertThat(edgesOfWay(g, 702)).allSatisfy(e -> {
            assertThat(g.flags(e)).isEqualTo(EdgeFlags.FORD);
            assertThat(g.surface(e)).isEqualTo(Surface.GRAVEL);
        });
        assertThat(edgesOfWay(g, 703)).as("a track without surface, with a ford node").hasSize(2).allSatisfy(e -> {
            assertThat(g.flags(e)).isEqualTo(EdgeFlags.FORD);
            assertThat(g.surface(e)).isEqualTo(Surface.OFFROAD);
            assertThat(g.roadClass(e)).isEqualTo(RoadClass.TRACK);
            assertThat(g.pointCount(e)).isEqualTo(5);
        });
        assertThat(edgesOfWay(g, 704)).allSatisfy(e -> {
            assertThat(g.flags(e)).as("bridge=no").isZero();
            assertThat(g.surface(e)).isEqualTo(Surface.GRAVEL);
            assertThat(g.name(e)).isNull();
        });
        assertThat(edgesOfWay(g, 705)).allSatisfy(e -> assertThat(g.surface(e)).isEqualTo(Surface.OFFROAD));
    }

    @Test
    void trackSurfaceFollowsTracktypeUnlessSurfaceIsTagged() {
        Graph g = read("tracktypes.osm");
        assertThat(edgesOfWay(g, 801)).isNotEmpty().allSatisfy(e -> assertThat(g.surface(e)).isEqualTo(Surface.ASPHALT));
        assertThat(edgesOfWay(g, 802)).isNotEmpty().allSatisfy(e -> assertThat(g.surface(e)).isEqualTo(Surface.GRAVEL));
        assertThat(edgesOfWay(g, 803)).isNotEmpty().allSatisfy(e -> assertThat(g.surface(e)).isEqualTo(Surface.OFFROAD));
        assertThat(edgesOfWay(g, 804)).as("surface=grass wins over grade1").isNotEmpty()
                .allSatisfy(e -> assertThat(g.surface(e)).isEqualTo(Surface.OFFROAD));
        assertThat(edgesOfWay(g, 805)).as("grade3: hard and soft mixed").isNotEmpty()
                .allSatisfy(e -> assertThat(g.surface(e)).isEqualTo(Surface.MIXED));
    }

    @Test
    void inclineIsTheGradeAlongTheWayAndItsNegativeTheOtherWay() {
        Graph g = read("incline.osm");
        int up = g.findEdge(nodeAt(g, 50.0, 11.500), nodeAt(g, 50.0, 11.501));
        int back = g.findEdge(nodeAt(g, 50.0, 11.501), nodeAt(g, 50.0, 11.500));
        assertThat(g.grade(up)).isCloseTo(0.12f, within(1e-6f));
        assertThat(g.grade(back)).isCloseTo(-0.12f, within(1e-6f));
        assertThat(edgesOfWay(g, 1002)).singleElement().satisfies(e -> assertThat(g.grade(e))
                .isCloseTo(-0.08f, within(1e-6f)));
        // a direction without a size, an unreadable value and no tag leave the grade to the DEM
        assertThat(edgesOfWay(g, 1003)).hasSize(2).allSatisfy(e -> assertThat(g.grade(e)).isNaN());
        assertThat(edgesOfWay(g, 1004)).hasSize(2).allSatisfy(e -> assertThat(g.grade(e)).isNaN());
        assertThat(edgesOfWay(g, 1005)).hasSize(2).allSatisfy(e -> assertThat(g.grade(e)).isNaN());
        assertThat(warnings.first()).containsExactly("way 1004: cannot read incline='steep' (expected a percentage"
                + " such as 12% or -8%, an angle such as 5°, up or down); the grade from the DEM is used instead");
    }

    @Test
    void missingNodeSplitsTheWayAndIsACountedWarning() {
        Graph g = read("missing-node.osm");
        List<Integer> es = edgesOfWay(g, 600);
        assertThat(es).as("1-2 and 3-4, both ways").hasSize(4);
        assertThat(g.nodeCount()).isEqualTo(4);
        assertThat(g.findEdge(nodeAt(g, 50.0, 11.5), nodeAt(g, 50.0, 11.501))).isNotNegative();
        assertThat(g.findEdge(nodeAt(g, 50.0, 11.503), nodeAt(g, 50.0, 11.504))).isNotNegative();
        assertThat(g.findEdge(nodeAt(g, 50.0, 11.501), nodeAt(g, 50.0, 11.503))).as("no edge over the gap")
                .isEqualTo(-1);
        assertThat(edgesOfWay(g, 601)).isEmpty();
        assertThat(reader.missingNodeRefs()).isEqualTo(3);
        assertThat(warnings.first()).containsExactly(
                "way 600 refers to node 99, which is not in the file; the way is split there and kept where its"
                        + " nodes are known",
                "way 601 refers to node 98, which is not in the file; the way is split there and kept where its"
                        + " nodes are known",
                "way 601 refers to node 97, which is not in the file; the way is split there and kept where its"
                        + " nodes are known",
                "way 601 has fewer than two of its nodes in the file and is left out");
    }

    @Test
    void zeroLengthEdgesAndRepeatedNodesAreDropped() {
        Graph g = read("degenerate.osm");
        assertThat(edgesOfWay(g, 900)).as("zero length").isEmpty();
        assertThat(edgesOfWay(g, 901)).hasSize(2).allSatisfy(e -> assertThat(g.pointCount(e)).isEqualTo(2));
        assertThat(edgesOfWay(g, 902)).isEmpty();
        assertThat(g.nodeCount()).as("nodes 3 and 4").isEqualTo(2);
        assertThat(reader.degenerateDropped()).isEqualTo(1);
        assertThat(warnings.count()).isZero();
    }

    @Test
    void bzip2CompressedXmlGivesTheSameGraphAsPlainXml() {
        Graph plain = read("junction-split.osm");
        Graph bz2 = read("junction-split.osm.bz2");
        assertThat(reader.format()).isEqualTo(OsmFormat.XML_BZIP2);
        GraphAssertions.assertSameGraph(bz2, plain);
    }
}
