package org.robustroute.robustness;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Progress;
import org.robustroute.graph.osm.OsmImporter;
import org.robustroute.graph.osm.RoadConfig;
import org.robustroute.graph.routing.AlgorithmKind;
import org.robustroute.graph.routing.EdgePath;
import org.robustroute.graph.routing.Router;
import org.robustroute.graph.routing.Snap;

/**
 * Destination-only streets under the conditions weighting (testdata/osm/rules-destination.osm): open only in the
 * zones around a route's ends, as the rules weighting of {@code route} has them, so that the demo, {@code
 * simulate} and the default route keep through traffic off them too.
 */
class DestinationZonesTest {
    private static final Graph G = OsmImporter.importFile(TestConfig.root().resolve("testdata/osm/rules-destination.osm"),
            RoadConfig.load(TestConfig.source()), Progress.NONE).graph();
    private static final ConditionsWeighting DRY = new ConditionsWeighting(G, RoadConfig.load(TestConfig.source()),
            Conditions.load(TestConfig.source(), "radar-truck", "dry-summer", null));

    @Test
    void throughTrafficTakesTheMainRoadOnceTheEndsAreKnown() {
        int first = edgeOf(40, node(50.0, 11.5));
        int last = edgeInto(40, node(50.0, 11.505));
        Snap start = Snap.atSource(G, first);
        Snap end = new Snap(last, 1, 50.0, 11.505, 50.0, 11.505, 0);
        assertThat(ways(new Router(DRY, AlgorithmKind.BIDIJKSTRA).route(start, end)))
                .as("without the ends every destination street is open: the short cut").containsExactly(40L, 41L, 42L);
        ConditionsWeighting limited = DRY.withDestinationsAt(first, last);
        assertThat(ways(new Router(limited, AlgorithmKind.BIDIJKSTRA).route(start, end))).containsExactly(40L);
        int shortCut = edgeOf(41, node(50.0, 11.501));
        assertThat(limited.weight(shortCut)).isInfinite();
        assertThat(limited.explain(shortCut).closedReason())
                .contains("destination").endsWith("open only around the start and end of a route");
        assertThat(DRY.weight(shortCut)).as("the weighting it came from is unchanged").isFinite();
        assertThat(DRY.withDestinationsAt(first, last)).as("the same closure is reused, not copied again")
                .isSameAs(limited);
    }

    @Test
    void aRouteEndingOnADestinationStreetUsesItsZoneAndAnotherEndReopensIt() {
        int first = edgeOf(40, node(50.0, 11.5));
        int to7 = edgeInto(43, node(49.999, 11.503));
        Snap start = Snap.atSource(G, first);
        Snap end7 = new Snap(to7, 1, 49.999, 11.503, 49.999, 11.503, 0);
        ConditionsWeighting toMain = DRY.withDestinationsAt(first, edgeInto(40, node(50.0, 11.505)));
        ConditionsWeighting to7w = toMain.withDestinationsAt(first, to7);
        assertThat(ways(new Router(to7w, AlgorithmKind.BIDIJKSTRA).route(start, end7)))
                .as("zones of the new ends only, not of the earlier ones").containsExactly(40L, 41L, 43L);
        assertThat(to7w.weight(edgeOf(41, node(50.0, 11.501)))).isFinite();
    }

    private static int node(double lat, double lon) {
        for (int n = 0; n < G.nodeCount(); n++) {
            if (G.isNode(n) && Math.abs(G.lat(n) - lat) < 1e-7 && Math.abs(G.lon(n) - lon) < 1e-7 && G.baseNode(n) == n) {
                return n;
            }
        }
        throw new AssertionError("no node at " + lat + "," + lon);
    }

    private static int edgeOf(long way, int from) {
        int[] out = new int[G.maxDegree()];
        for (int i = 0, k = G.outEdges(from, out); i < k; i++) {
            int e = out[i];
            if (G.osmWayId(e) == way) {
                return e;
            }
        }
        throw new AssertionError("no edge of way " + way + " leaves node " + from);
    }

    private static int edgeInto(long way, int to) {
        for (int e = 0; e < G.edgeCount(); e++) {
            if (G.isEdge(e) && G.osmWayId(e) == way && G.baseNode(G.target(e)) == to) {
                return e;
            }
        }
        throw new AssertionError("no edge of way " + way + " reaches node " + to);
    }

    private static List<Long> ways(EdgePath p) {
        Set<Long> out = new LinkedHashSet<>();
        for (int e : p.edges()) {
            out.add(G.osmWayId(e));
        }
        return List.copyOf(out);
    }
}
