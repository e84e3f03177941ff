package org.robustroute.graph;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Random;
import org.junit.jupiter.api.Test;

class GraphBuilderTest {
    /** A builder with edges added in no particular source order, some with inner geometry, names and rules. */
    private static GraphBuilder shuffled(long seed) {
        Random r = new Random(seed);
        GraphBuilder b = new GraphBuilder();
        int n = 60;
        for (int i = 0; i < n; i++) {
            b.addNode(50 + r.nextDouble() * 0.01, 11.5 + r.nextDouble() * 0.01, r.nextFloat() * 100,
                    NodeKind.values()[r.nextInt(2)]);
        }
        EdgeAttributes a = new EdgeAttributes();
        for (int e = 0; e < 400; e++) {
            a.reset();
            a.kind = EdgeKind.values()[r.nextInt(EdgeKind.values().length)];
            a.roadClass = RoadClass.values()[r.nextInt(RoadClass.values().length)];
            a.speedKmh = r.nextInt(100);
            a.grade = r.nextFloat() - 0.5f;
            a.crossSlope = r.nextFloat();
            a.landClass = r.nextInt(12);
            a.flags = r.nextInt(16);
            a.osmWayId = r.nextInt(1000);
            a.name = r.nextInt(4) == 0 ? "road " + r.nextInt(5) : null;
            a.ruleId = 0;
            int inner = r.nextInt(3) == 0 ? 1 + r.nextInt(3) : 0;
            double[] geom = new double[2 * inner];
            for (int i = 0; i < geom.length; i += 2) {
                geom[i] = 50 + r.nextDouble() * 0.01;
                geom[i + 1] = 11.5 + r.nextDouble() * 0.01;
            }
            a.lengthM = r.nextBoolean() ? Double.NaN : 10 + r.nextInt(100);
            b.addEdge(r.nextInt(n), r.nextInt(n), a, geom);
        }
        b.markTurnCopy(7, 3);
        b.markTurnCopy(2, 5);
        b.putMetadata("k", "v");
        return b;
    }

    @Test
    void buildOnceGivesTheGraphBuildGivesAndEmptiesTheBuilder() {
        Graph kept = shuffled(11).build();
        GraphBuilder b = shuffled(11);
        Graph once = b.buildOnce();
        assertEquals(0, b.nodeCount());
        assertEquals(0, b.edgeCount());
        assertEquals(0, b.metadata().size());
        assertEquals(kept.nodeCount(), once.nodeCount());
        assertEquals(kept.edgeCount(), once.edgeCount());
        assertArrayEquals(kept.geomLat, once.geomLat);
        assertArrayEquals(kept.geomLon, once.geomLon);
        assertArrayEquals(kept.geomStart, once.geomStart);
        assertArrayEquals(kept.inEdges, once.inEdges);
        assertArrayEquals(kept.turnNodes, once.turnNodes);
        assertArrayEquals(kept.turnBase, once.turnBase);
        assertEquals(kept.metadata(), once.metadata());
        for (int e = 0; e < kept.edgeCount(); e++) {
            assertEquals(kept.source(e), once.source(e));
            assertEquals(kept.target(e), once.target(e));
            assertEquals(kept.length(e), once.length(e));
            assertEquals(kept.name(e), once.name(e));
            assertEquals(kept.grade(e), once.grade(e));
            assertEquals(kept.osmWayId(e), once.osmWayId(e));
        }
    }

    @Test
    void builtEdgesAreSortedBySourceStablyAndKeepTheirInnerPoints() {
        GraphBuilder b = new GraphBuilder();
        for (int i = 0; i < 3; i++) {
            b.addNode(50, 11.5 + i * 0.001, Float.NaN, NodeKind.ROAD);
        }
        EdgeAttributes a = new EdgeAttributes();
        a.lengthM = 1;
        b.addEdge(2, 0, a, new double[]{50.1, 11.6});
        a.lengthM = 2;
        b.addEdge(0, 1, a, null);
        a.lengthM = 3;
        b.addEdge(2, 1, a, new double[]{50.2, 11.7, 50.3, 11.8});
        a.lengthM = 4;
        b.addEdge(0, 2, a, null);
        assertEquals(4, b.pointCount(2));
        assertEquals(50.2, b.pointLat(2, 1));
        assertEquals(11.8, b.pointLon(2, 2));
        Graph g = b.buildOnce();
        double[] lengths = new double[4];
        for (int e = 0; e < 4; e++) {
            lengths[e] = g.length(e);
        }
        assertArrayEquals(new double[]{2, 4, 1, 3}, lengths);
        assertEquals(3, g.pointCount(2));
        assertEquals(50.1, g.pointLat(2, 1));
        assertEquals(4, g.pointCount(3));
        assertEquals(50.3, g.pointLat(3, 2));
        assertEquals(11.8, g.pointLon(3, 2));
    }
}
