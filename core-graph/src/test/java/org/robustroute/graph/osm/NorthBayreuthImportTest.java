package org.robustroute.graph.osm;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.EdgeFlags;
import org.robustroute.graph.EdgeKind;
import org.robustroute.graph.GeoMath;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Progress;
import org.robustroute.graph.RoadClass;
import org.robustroute.graph.RoadSpeeds;
import org.robustroute.graph.StronglyConnectedComponents;
import org.robustroute.graph.TestGraphs;

/** Imports the real North Bayreuth extract (../shared/data) and pins what comes out. */
class NorthBayreuthImportTest {
    static final long[] CAR_BRIDGES_OVER_ROTER_MAIN = {14178466L, 14178463L, 25444767L, 14178505L};

    static ImportResult pbf;
    static ImportResult gz;

    static Path data(String name) {
        String root = System.getProperty("robustroute.root");
        assertThat(root).as("system property robustroute.root (set by surefire)").isNotNull();
        Path p = Path.of(root).resolve("../shared/data").resolve(name).normalize();
        assertThat(p).as("real data file %s (see PROVENANCE.md)", p).exists();
        return p;
    }

    @BeforeAll
    static void importBoth() {
        RoadSpeeds speeds = RoadConfig.load();
        pbf = OsmImporter.importFile(data("north-bayreuth.osm.pbf"), speeds, Progress.NONE);
        gz = OsmImporter.importFile(data("north-bayreuth.osm.gz"), speeds, Progress.NONE);
    }

    @Test
    void pbfImportCountsArePinned() {
        ImportReport r = pbf.report();
        assertThat(r.waysRead()).isEqualTo(7801);
        // private, destination and forestry ways are kept for the weighting to close (1707 when they were dropped)
        assertThat(r.roadWaysKept()).isEqualTo(1772);
        // junction copies of the turn restrictions and barriers included
        assertThat(r.nodes()).isEqualTo(2533);
        assertThat(r.edges()).isEqualTo(6113);
        assertThat(r.droppedNodes()).isEqualTo(93);
        assertThat(r.droppedEdges()).isEqualTo(106);
        // the extract is referentially complete: the only warnings are restrictions whose ways are not roads here
        assertThat(r.warningCount()).isEqualTo(5);
        assertThat(r.warnings()).allMatch(w -> w.startsWith("relation ") && w.contains("not applied"));
        assertThat(pbf.graph().metadata()).containsEntry("rules.restriction.read", "40")
                .containsEntry("rules.restriction.applied", "35")
                .containsEntry("rules.restriction.not_applied", "5")
                .containsEntry("rules.limit.maxweight", "6")
                .containsEntry("rules.limit.maxheight", "1")
                .containsEntry("rules.barrier.applied", "18");
        assertThat(pbf.graph().nodeCount()).isEqualTo(r.nodes());
        assertThat(pbf.graph().edgeCount()).isEqualTo(r.edges());
    }

    @Test
    void pbfAndGzipXmlGiveIdenticalGraphs() {
        GraphAssertions.assertSameGraph(gz.graph(), pbf.graph());
        assertThat(gz.report().nodes()).isEqualTo(pbf.report().nodes());
    }

    @Test
    void metadataNamesTheSourceAndItsChecksum() {
        assertThat(pbf.graph().metadata())
                .containsEntry("source.osm", "north-bayreuth.osm.pbf")
                .containsEntry("source.osm.sha256",
                        "ff9ef030cd5d2eeef466496e93668599024399721aa847a1bb2f9fd010439391")
                .containsKeys("import.seconds", "reader");
        assertThat(gz.graph().metadata()).containsEntry("source.osm.sha256",
                "ef5bb38766ef759960762c126fa64f21a2b1a0ce5d9b2a4aaf1d010ddfa080a6");
    }

    @Test
    void fourCarBridgesOverTheRoterMainAreBridgeEdges() {
        Graph g = pbf.graph();
        for (long way : CAR_BRIDGES_OVER_ROTER_MAIN) {
            int found = 0;
            for (int e = 0; e < g.edgeCount(); e++) {
                if (g.osmWayId(e) == way) {
                    assertThat(g.hasFlag(e, EdgeFlags.BRIDGE)).as("edge %d of way %d is a bridge", e, way).isTrue();
                    found++;
                }
            }
            assertThat(found).as("edges of way %d", way).isGreaterThanOrEqualTo(2);
        }
    }

    @Test
    void resultIsOneStronglyConnectedComponentButForJunctionsEnteredOnlyInTurnStates() {
        Graph g = pbf.graph();
        boolean[] largest = StronglyConnectedComponents.of(g).largestMask();
        int startOnly = 0;
        for (int n = 0; n < g.nodeCount(); n++) {
            if (!largest[n]) {
                // every edge into it starts a turn ban, so it is entered only as one of its turn-state copies
                assertThat(TestGraphs.inEdges(g, n).length).as("in-degree of node %d", n).isZero();
                assertThat(g.turnCopies(n)).as("copies of node %d", n).isNotEmpty();
                startOnly++;
            }
        }
        assertThat(startOnly).isEqualTo(18);
    }

    @Test
    void everyEdgeIsAtLeastTheStraightLineBetweenItsEndsAndNoSelfLoop() {
        Graph g = pbf.graph();
        for (int e = 0; e < g.edgeCount(); e++) {
            int s = g.source(e);
            int t = g.target(e);
            assertThat(s).as("edge %d", e).isNotEqualTo(t);
            double straight = GeoMath.distance(g.lat(s), g.lon(s), g.lat(t), g.lon(t));
            assertThat(g.length(e)).as("edge %d", e).isPositive().isGreaterThanOrEqualTo(straight - 1e-6);
            assertThat(g.edgeKind(e)).isEqualTo(EdgeKind.ROAD);
        }
    }

    @Test
    void twoWayEdgesHaveTheirReverseAndMotorwaysAreOneway() {
        Graph g = pbf.graph();
        int oneway = 0;
        for (int e = 0; e < g.edgeCount(); e++) {
            if (g.hasFlag(e, EdgeFlags.ONEWAY)) {
                oneway++;
            } else {
                assertThat(g.reverseEdge(e)).as("reverse of edge %d (way %d)", e, g.osmWayId(e)).isNotNegative();
            }
            if (g.roadClass(e) == RoadClass.MOTORWAY) {   // (8 motorway_link ways here are tagged oneway=no)
                assertThat(g.hasFlag(e, EdgeFlags.ONEWAY)).as("motorway edge %d", e).isTrue();
            }
        }
        // 60 one-way edges, and 12 copies of them leaving turn-state copies of junctions
        assertThat(oneway).isEqualTo(72);
    }
}
