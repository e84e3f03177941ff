package org.robustroute.graph;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class GraphAdjacencyTest {
    @Test
    void outAndInEdgesListEveryEdgeOnceAtItsSourceAndItsTarget() {
        Graph g = TestGraphs.random(5, 300, 4);
        int[] buf = new int[g.maxDegree()];
        List<Integer> seenOut = new ArrayList<>();
        int[] inCount = new int[g.edgeCount()];
        int most = 0;
        for (int n = 0; n < g.nodeCount(); n++) {
            int k = g.outEdges(n, buf);
            most = Math.max(most, k);
            for (int i = 0; i < k; i++) {
                assertEquals(n, g.source(buf[i]));
                seenOut.add(buf[i]);
            }
            k = g.inEdges(n, buf);
            most = Math.max(most, k);
            for (int i = 0; i < k; i++) {
                assertEquals(n, g.target(buf[i]));
                inCount[buf[i]]++;
            }
        }
        assertEquals(g.edgeCount(), seenOut.size());
        for (int e = 0; e < g.edgeCount(); e++) {
            assertEquals(e, (int) seenOut.get(e), "out-edges in id order");
            assertEquals(1, inCount[e]);
            assertTrue(g.isEdge(e));
        }
        assertEquals(g.maxDegree(), most);
        assertEquals(g.nodeCount(), g.liveNodeCount());
        assertTrue(!g.isNode(-1) && !g.isNode(g.nodeCount()) && g.isNode(0));
    }
}
