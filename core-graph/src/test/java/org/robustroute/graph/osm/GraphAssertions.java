package org.robustroute.graph.osm;

import static org.assertj.core.api.Assertions.assertThat;

import org.robustroute.graph.Graph;
import org.robustroute.graph.TestGraphs;

/** Compares two graphs array by array through the public accessors, floating point values bit for bit. */
final class GraphAssertions {
    private GraphAssertions() {
    }

    static void assertSameGraph(Graph a, Graph b) {
        assertThat(a.nodeCount()).as("node count").isEqualTo(b.nodeCount());
        assertThat(a.edgeCount()).as("edge count").isEqualTo(b.edgeCount());
        assertThat(a.rules()).as("rule table").isEqualTo(b.rules());
        assertThat(a.ruleIdArray()).as("rule ids").isEqualTo(b.ruleIdArray());
        assertThat(a.turnNodeArray()).as("turn-state copies").isEqualTo(b.turnNodeArray());
        assertThat(a.turnBaseArray()).as("junctions of the copies").isEqualTo(b.turnBaseArray());
        for (int n = 0; n < a.nodeCount(); n++) {
            assertThat(Double.doubleToLongBits(a.lat(n))).as("lat of node %d", n)
                    .isEqualTo(Double.doubleToLongBits(b.lat(n)));
            assertThat(Double.doubleToLongBits(a.lon(n))).as("lon of node %d", n)
                    .isEqualTo(Double.doubleToLongBits(b.lon(n)));
            assertThat(Float.floatToIntBits(a.elevation(n))).as("elevation of node %d", n)
                    .isEqualTo(Float.floatToIntBits(b.elevation(n)));
            assertThat(a.nodeKind(n)).as("kind of node %d", n).isEqualTo(b.nodeKind(n));
            assertThat(TestGraphs.outEdges(a, n)).as("out-edges of node %d", n).isEqualTo(TestGraphs.outEdges(b, n));
            assertThat(TestGraphs.inEdges(a, n)).as("in-edges of node %d", n).isEqualTo(TestGraphs.inEdges(b, n));
        }
        for (int e = 0; e < a.edgeCount(); e++) {
            assertThat(a.source(e)).as("source of edge %d", e).isEqualTo(b.source(e));
            assertThat(a.target(e)).as("target of edge %d", e).isEqualTo(b.target(e));
            assertThat(Double.doubleToLongBits(a.length(e))).as("length of edge %d", e)
                    .isEqualTo(Double.doubleToLongBits(b.length(e)));
            assertThat(a.edgeKind(e)).as("kind of edge %d", e).isEqualTo(b.edgeKind(e));
            assertThat(a.roadClass(e)).as("class of edge %d", e).isEqualTo(b.roadClass(e));
            assertThat(a.surface(e)).as("surface of edge %d", e).isEqualTo(b.surface(e));
            assertThat(Float.floatToIntBits(a.speedKmh(e))).as("speed of edge %d", e)
                    .isEqualTo(Float.floatToIntBits(b.speedKmh(e)));
            assertThat(Float.floatToIntBits(a.grade(e))).as("grade of edge %d", e)
                    .isEqualTo(Float.floatToIntBits(b.grade(e)));
            assertThat(Float.floatToIntBits(a.crossSlope(e))).as("cross-slope of edge %d", e)
                    .isEqualTo(Float.floatToIntBits(b.crossSlope(e)));
            assertThat(a.landClass(e)).as("land class of edge %d", e).isEqualTo(b.landClass(e));
            assertThat(a.flags(e)).as("flags of edge %d", e).isEqualTo(b.flags(e));
            assertThat(a.osmWayId(e)).as("way of edge %d", e).isEqualTo(b.osmWayId(e));
            assertThat(a.name(e)).as("name of edge %d", e).isEqualTo(b.name(e));
            assertThat(a.pointCount(e)).as("points of edge %d", e).isEqualTo(b.pointCount(e));
            for (int i = 0; i < a.pointCount(e); i++) {
                assertThat(Double.doubleToLongBits(a.pointLat(e, i))).as("lat of point %d of edge %d", i, e)
                    .isEqualTo(Double.doubleToLongBits(b.pointLat(e, i)));
                assertThat(Double.doubleToLongBits(a.pointLon(e, i))).as("lon of point %d of edge %d", i, e)
                    .isEqualTo(Double.doubleToLongBits(b.pointLon(e, i)));
            }
        }
    }
}
