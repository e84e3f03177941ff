package org.robustroute.graph;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;

/** One grid edge per kind stands for every grid edge: each agrees with one in length, land class and water. */
class GridEdgeClassesTest {
    private static List<Object> kind(Graph g, int e) {
        return List.of(g.length(e), g.landClass(e), g.hasFlag(e, EdgeFlags.WATER));
    }

    @Test
    void everyGridEdgeHasARepresentativeOfItsKindAndNoKindHasTwoPerRowAndDirection() {
        for (int neighbours : new int[]{8, 16}) {
            Graph g = TestGraphs.randomGrid(71, 30, 23, 17, neighbours);
            int[] reps = GridEdgeClasses.representatives(g);
            Set<List<Object>> covered = new HashSet<>();
            Set<List<Object>> distinct = new HashSet<>();
            for (int r : reps) {
                assertThat(g.isEdge(r)).isTrue();
                assertThat(r).isGreaterThanOrEqualTo(g.explicitEdgeCount());
                assertThat(kind(g, g.reverseEdge(r))).isEqualTo(kind(g, r));
                covered.add(kind(g, r));
                // a kind is a row (the cell's latitude), a direction (the target's offset), a class and water
                double dLat = g.lat(g.target(r)) - g.lat(g.source(r));
                double dLon = g.lon(g.target(r)) - g.lon(g.source(r));
                assertThat(distinct.add(List.of(g.lat(g.source(r)), Math.round(dLat * 1e6), Math.round(dLon * 1e6),
                        g.landClass(r), g.hasFlag(r, EdgeFlags.WATER)))).as("edge %d's kind twice", r).isTrue();
            }
            int grid = 0;
            for (int e = g.explicitEdgeCount(); e < g.edgeCount(); e++) {
                if (g.isEdge(e)) {
                    grid++;
                    assertThat(covered).as("kind of edge %d", e).contains(kind(g, e));
                }
            }
            assertThat(reps.length).isLessThan(grid / 4);
        }
        assertThat(GridEdgeClasses.representatives(TestGraphs.random(3, 50, 2))).isEmpty();
    }
}
