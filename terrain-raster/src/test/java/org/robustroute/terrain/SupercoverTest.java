package org.robustroute.terrain;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Random;
import java.util.Set;
import org.junit.jupiter.api.Test;

/** The pixel walk visits every pixel a segment crosses and none it misses. */
class SupercoverTest {
    private static Set<Long> walk(double x, double y, double ex, double ey) {
        Set<Long> seen = new HashSet<>();
        Supercover.walk(x, y, ex, ey, (c, r) -> {
            seen.add(key(c, r));
            return true;
        });
        return seen;
    }

    private static long key(int c, int r) {
        return ((long) c << 32) ^ (r & 0xFFFFFFFFL);
    }

    /** Distance from the segment to the closed square of pixel (c, r), in pixel units. */
    private static double distanceToPixel(double x, double y, double ex, double ey, int c, int r) {
        double best = Double.POSITIVE_INFINITY;
        for (int k = 0; k <= 2000; k++) {
            double t = k / 2000.0;
            double px = x + (ex - x) * t;
            double py = y + (ey - y) * t;
            double dx = Math.max(0, Math.max(c - px, px - (c + 1)));
            double dy = Math.max(0, Math.max(r - py, py - (r + 1)));
            best = Math.min(best, Math.hypot(dx, dy));
        }
        return best;
    }

    @Test
    void visitsEveryPixelUnderTheSegmentAndOnlyPixelsItTouches() {
        Random rnd = new Random(3);
        for (int k = 0; k < 300; k++) {
            double x = rnd.nextDouble() * 20 - 10;
            double y = rnd.nextDouble() * 20 - 10;
            double ex = x + rnd.nextGaussian() * 6;
            double ey = y + rnd.nextGaussian() * 6;
            Set<Long> seen = walk(x, y, ex, ey);
            for (int s = 0; s <= 5000; s++) {
                double t = s / 5000.0;
                int c = (int) Math.floor(x + (ex - x) * t);
                int r = (int) Math.floor(y + (ey - y) * t);
                assertThat(seen).as("segment %d, pixel %d,%d", k, c, r).contains(key(c, r));
            }
            for (long p : seen) {
                int c = (int) (p >> 32);
                int r = (int) p;
                assertThat(distanceToPixel(x, y, ex, ey, c, r)).as("segment %d, pixel %d,%d", k, c, r)
                        .isLessThan(0.01);
            }
        }
    }

    @Test
    void diagonalThroughACornerVisitsBothSidePixels() {
        assertThat(walk(0.5, 0.5, 2.5, 2.5)).containsExactlyInAnyOrder(key(0, 0), key(1, 0), key(0, 1), key(1, 1),
                key(2, 1), key(1, 2), key(2, 2));
    }

    @Test
    void visitorThatSaysStopEndsTheWalk() {
        List<Long> order = new ArrayList<>();
        boolean done = Supercover.walk(0.5, 0.5, 5.5, 0.5, (c, r) -> {
            order.add(key(c, r));
            return c < 2;
        });
        assertThat(done).isFalse();
        assertThat(order).containsExactly(key(0, 0), key(1, 0), key(2, 0));
    }
}
