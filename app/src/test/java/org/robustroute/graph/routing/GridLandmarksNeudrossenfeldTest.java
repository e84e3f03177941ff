package org.robustroute.graph.routing;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import org.robustroute.app.NeudrossenfeldGraph;
import org.robustroute.graph.Graph;

/**
 * On the real merged graph of the Neudrossenfeld area (20 m implicit grid, roads and links) the landmarks the
 * preprocessing attached, searched over the grid layout ({@link GridBoundGraph}), are those of the general layout
 * ({@link BoundGraph}) with every distance equal. In the package of the preparation to reach its layout choice.
 */
class GridLandmarksNeudrossenfeldTest {
    @Test
    void theGridLayoutsLandmarksAndDistancesEqualTheGeneralLayoutsOnTheRealMerge() {
        Graph g = NeudrossenfeldGraph.get().graph;
        Landmarks attached = g.landmarks();
        assertThat(g.terrainCells()).isNotNull();
        assertThat(GridBoundGraph.fits(g, GridBoundGraph.TILE_BITS)).isTrue();
        Landmarks general = LandmarkPreparation.compute(g, attached.speeds(), attached.count(), null, -1);
        assertThat(attached.nodes()).containsExactly(general.nodes());
        int[] got = new int[attached.distanceCount()];
        attached.distances().get(got);
        int[] want = new int[general.distanceCount()];
        general.distances().get(want);
        assertThat(got).hasSize(g.nodeCount() * 2 * 32);
        // the first difference, if any (containsExactly would diff millions of values pairwise)
        int at = java.util.Arrays.mismatch(got, want);
        assertThat(at).as("first differing distance at %d", at).isEqualTo(-1);
    }
}
