package org.robustroute.graph.rules;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.EdgeKind;
import org.robustroute.graph.Graph;
import org.robustroute.graph.TestGraphs;

/** Road rules on a graph with an implicit terrain grid, where some node and edge ids are no node or edge. */
class ImplicitGridRulesTest {
    private static final Graph G = TestGraphs.randomGrid(17, 40, 14, 12, 8);

    @Test
    void verdictsAndDestinationZonesCoverOnlyEdges() {
        assertThat(G.liveEdgeCount()).isLessThan(G.edgeCount());
        RuleVerdicts verdicts = new RuleVerdicts(G, Profiles.truck(15, 2.9));
        int terrain = 0;
        for (int e = 0; e < G.edgeCount(); e++) {
            if (G.isEdge(e)) {
                assertThat(verdicts.verdict(e)).as("edge %d", e).isEqualTo(RuleVerdicts.OPEN);
                terrain += G.edgeKind(e) == EdgeKind.TERRAIN ? 1 : 0;
            }
        }
        assertThat(terrain).isPositive();
        RulesWeighting w = new RulesWeighting(TestGraphs.fastest(G), verdicts).withAllDestinationsOpen();
        assertThat(w.allowed(TestGraphs.outEdges(G, TestGraphs.randomNode(G, new java.util.Random(1)))[0])).isTrue();
        assertThat(RulesWeighting.destinationZones(verdicts, TestGraphs.outEdges(G, 0)).cardinality()).isZero();
    }

    @Test
    void turnExpansionRefusesAGraphWithIdsThatAreNoNodeOrEdge() {
        int[] out = TestGraphs.outEdges(G, 0);
        int e = out[0];
        int f = TestGraphs.outEdges(G, G.target(e))[0];
        RoadRules.Builder table = new RoadRules.Builder(G.rules());
        List<RoadRules.Item> items = List.of(RoadRules.Item.of(RoadRules.TURN, table.string("no_left_turn"), 0, 1));
        assertThatThrownBy(() -> TurnExpansion.apply(G, List.of(new TurnBan(new int[]{e, f}, items)), table))
                .isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("before terrain is merged in");
    }
}
