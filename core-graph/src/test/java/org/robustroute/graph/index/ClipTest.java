package org.robustroute.graph.index;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;

class ClipTest {
    /** The cells segmentHitsBox accepts box by box, row by row: the reference forEachHitCell must give. */
    private static List<String> byBox(double x0, double y0, double x1, double y1, int cx0, int cx1, int cy0,
                                      int cy1) {
        List<String> out = new ArrayList<>();
        for (int iy = cy0; iy <= cy1; iy++) {
            for (int ix = cx0; ix <= cx1; ix++) {
                if (Clip.segmentHitsBox(x0, y0, x1, y1, ix - 1e-9, iy - 1e-9, ix + 1 + 1e-9, iy + 1 + 1e-9)) {
                    out.add(ix + "," + iy);
                }
            }
        }
        return out;
    }

    private static List<String> byCell(double x0, double y0, double x1, double y1, int cx0, int cx1, int cy0,
                                       int cy1) {
        List<String> out = new ArrayList<>();
        Clip.forEachHitCell(x0, y0, x1, y1, cx0, cx1, cy0, cy1, (ix, iy) -> out.add(ix + "," + iy));
        return out;
    }

    @Test
    void hitCellsAreTheCellsWhoseBoxesTheSegmentHits() {
        Random r = new Random(5);
        int nonTrivial = 0;
        for (int i = 0; i < 20_000; i++) {
            // integer and half-integer ends (segments along cell edges and through corners) as well as random ones
            double x0 = pick(r);
            double y0 = pick(r);
            double x1 = r.nextInt(5) == 0 ? x0 : pick(r);
            double y1 = r.nextInt(5) == 0 ? y0 : pick(r);
            int cx0 = (int) Math.floor(Math.min(x0, x1));
            int cx1 = (int) Math.floor(Math.max(x0, x1));
            int cy0 = (int) Math.floor(Math.min(y0, y1));
            int cy1 = (int) Math.floor(Math.max(y0, y1));
            List<String> want = byBox(x0, y0, x1, y1, cx0, cx1, cy0, cy1);
            assertEquals(want, byCell(x0, y0, x1, y1, cx0, cx1, cy0, cy1),
                    "segment " + x0 + "," + y0 + " - " + x1 + "," + y1);
            if (want.size() < (cx1 - cx0 + 1) * (cy1 - cy0 + 1)) {
                nonTrivial++;
            }
        }
        // most diagonal segments miss some cells of their box: the comparison covered refusals too
        assertEquals(true, nonTrivial > 5_000, nonTrivial + " segments missed a cell of their box");
    }

    private static double pick(Random r) {
        return switch (r.nextInt(3)) {
            case 0 -> r.nextInt(8);
            case 1 -> r.nextInt(16) / 2.0;
            default -> r.nextDouble() * 8;
        };
    }
}
