package org.robustroute.graph.routing;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.IntBuffer;
import java.util.Random;
import org.junit.jupiter.api.Test;

/** The landmark-major copy holds the node-major distances of every node and landmark, copied once per block. */
class LandmarkColumnsTest {
    @Test
    void everyBlockHoldsTheNodeMajorDistancesAndIsCopiedOnce() {
        int count = 3;
        // two whole blocks and a partial one
        int nodes = 2 * LandmarkColumns.BLOCK + 5;
        int[] dist = new int[nodes * 2 * count];
        Random r = new Random(4);
        for (int i = 0; i < dist.length; i++) {
            dist[i] = r.nextInt(10) == 0 ? Landmarks.UNREACHABLE : r.nextInt(1_000_000);
        }
        LandmarkColumns c = new LandmarkColumns(IntBuffer.wrap(dist), count, nodes);
        for (int v = nodes - 1; v >= 0; v--) {
            for (int l = 0; l < count; l++) {
                int[] b = c.block(v >>> LandmarkColumns.SHIFT);
                int i = LandmarkColumns.offset(l) + (v & LandmarkColumns.MASK) * 2;
                assertThat(b[i]).as("d(L%d, %d)", l, v).isEqualTo(dist[(v * count + l) * 2]);
                assertThat(b[i + 1]).as("d(%d, L%d)", v, l).isEqualTo(dist[(v * count + l) * 2 + 1]);
            }
        }
        assertThat(c.block(1)).isSameAs(c.block(1));
        assertThat(c.block(1)).isNotSameAs(c.block(2));
    }
}
