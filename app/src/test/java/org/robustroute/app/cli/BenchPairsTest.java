package org.robustroute.app.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.DataException;
import org.robustroute.graph.FastestWeighting;
import org.robustroute.graph.Graph;
import org.robustroute.graph.TestGraphs;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.routing.Snap;

/** Random benchmark pairs start and end only where the weighting lets a route start or end. */
class BenchPairsTest {
    @Test
    void randomPairsAvoidNodesWhoseEdgesTheWeightingCloses() {
        Graph g = TestGraphs.random(7, 200, 3);
        FastestWeighting open = TestGraphs.fastest(g);
        // close every edge leaving an even node: those nodes can start no route
        Weighting w = new ClosingEvenSources(open);
        List<Snap[]> pairs = BenchPairs.random(w, 300, 42, Path.of("g.rrg"));
        assertThat(pairs).hasSize(300);
        for (Snap[] p : pairs) {
            for (Snap s : p) {
                assertThat(g.source(s.edge()) % 2).as("source of the snapped edge").isEqualTo(1);
            }
        }
    }

    @Test
    void aGraphWithEveryEdgeClosedIsRefusedInsteadOfLoopingForever() {
        Graph g = TestGraphs.random(7, 50, 3);
        Weighting closed = new ClosingEvenSources(TestGraphs.fastest(g)) {
            @Override
            public double weight(int edge) {
                return Double.POSITIVE_INFINITY;
            }
        };
        assertThatThrownBy(() -> BenchPairs.random(closed, 10, 1, Path.of("g.rrg")))
                .isInstanceOf(DataException.class)
                .hasMessage("graph g.rrg has too few nodes with open outgoing edges for random pairs");
    }

    private static class ClosingEvenSources implements Weighting {
        private final Weighting base;

        ClosingEvenSources(Weighting base) {
            this.base = base;
        }

        @Override
        public Graph graph() {
            return base.graph();
        }

        @Override
        public double weight(int edge) {
            return graph().source(edge) % 2 == 0 ? Double.POSITIVE_INFINITY : base.weight(edge);
        }

        @Override
        public double minWeightPerMetre() {
            return base.minWeightPerMetre();
        }

        @Override
        public String name() {
            return "closing-even-sources";
        }
    }
}
