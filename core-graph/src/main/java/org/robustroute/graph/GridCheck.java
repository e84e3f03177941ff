package org.robustroute.graph;

import java.util.Map;
import java.util.function.Function;
import org.robustroute.graph.GraphFileLayout.GridShape;

/**
 * Checks the implicit terrain grid of a graph file: its shape in the header, then its sections, so that every
 * edge the grid generates joins two nodes inside it.
 */
final class GridCheck {
    private GridCheck() {
    }

    /**
     * @param damaged makes the refusal for a message (file named, "rebuild it" added)
     * @return the shape when it is none or a usable grid
     */
    static GridShape shape(GridShape g, int n, int m, Function<String, DataException> damaged) {
        if (g.nx() == 0 && g.ny() == 0 && g.neighbours() == 0) {
            return GridShape.NONE;
        }
        if (g.nx() < 1 || g.ny() < 1 || g.neighbours() != 8 && g.neighbours() != 16) {
            throw damaged.apply("header gives a terrain grid of " + g.nx() + " x " + g.ny() + " cells with "
                    + g.neighbours() + " neighbours, expected positive sizes and 8 or 16");
        }
        long ids = n + g.cells() * (1 + g.neighbours()) + m;
        if (ids >= Integer.MAX_VALUE / 2) {
            throw damaged.apply("header gives a terrain grid of " + g.nx() + " x " + g.ny() + " cells, more than"
                    + " node and edge ids can number");
        }
        if (!(g.spacingM() > 0) || !(g.kx() > 0) || !(g.ky() > 0) || !Double.isFinite(g.spacingM())
                || !Double.isFinite(g.kx()) || !Double.isFinite(g.ky()) || !(Math.abs(g.minLon()) <= 180)
                || !(Math.abs(g.minLat()) <= 90)) {
            throw damaged.apply("header gives the terrain grid an origin of lon " + g.minLon() + ", lat "
                    + g.minLat() + ", spacing " + g.spacingM() + " m and scales " + g.kx() + ", " + g.ky()
                    + " m per degree, not a grid on the earth");
        }
        return g;
    }

    /** @return the grid of the sections, checked, or null when the file has none */
    static TerrainCells cells(GridShape g, Map<String, Object> a, Function<String, DataException> damaged) {
        if (g.cells() == 0) {
            return null;
        }
        TerrainCells c = new TerrainCells(g.nx(), g.ny(), g.neighbours(), g.minLon(), g.minLat(), g.spacingM(),
                g.kx(), g.ky(), (float[]) a.get("cellHeight"), (long[]) a.get("cellPresent"),
                (byte[]) a.get("cellAccepted"), (byte[]) a.get("cellWater"), (byte[]) a.get("cellClass"),
                (float[]) a.get("cellCross"));
        int cells = c.cellCount();
        long[] present = c.present;
        if (cells % 64 != 0 && present[present.length - 1] >>> (cells % 64) != 0) {
            throw damaged.apply("section 'cellPresent' marks cells past the grid's " + cells);
        }
        for (int cell = 0; cell < cells; cell++) {
            float z = c.height[cell];
            if (Float.isInfinite(z)) {
                throw damaged.apply("section 'cellHeight' holds " + z + " at index " + cell + ", not a height");
            }
            int bits = c.accepted[cell] & 0xFF;
            if (bits == 0) {
                continue;
            }
            int i = cell % c.nx;
            for (int f = 0; f < 8; f++) {
                if ((bits & 1 << f) == 0) {
                    continue;
                }
                int ti = i + (f < c.forward ? c.di[f] : 0);
                int t = cell + (f < c.forward ? c.delta[f] : 0);
                if (f >= c.forward || !c.isPresent(cell) || ti < 0 || ti >= c.nx || t >= cells || !c.isPresent(t)) {
                    throw damaged.apply("section 'cellAccepted' gives cell " + cell + " an edge in direction " + f
                            + " that does not join two grid nodes");
                }
            }
        }
        for (int x = 0; x < c.edgeCross.length; x++) {
            float v = c.edgeCross[x];
            if (v < 0 || Float.isInfinite(v)) {
                throw damaged.apply("section 'cellCross' holds " + v + " at index " + x + ", not a cross-slope"
                        + " (rise over run, 0 or more)");
            }
        }
        return c;
    }

    /** Explicit edges from or to ids past the explicit nodes must join grid cells that are nodes. */
    static void links(int[] source, int[] target, int n, TerrainCells c, Function<String, DataException> damaged) {
        for (int e = 0; e < source.length; e++) {
            int bad = source[e] >= n && !c.isPresent(source[e] - n) ? source[e]
                    : target[e] >= n && !c.isPresent(target[e] - n) ? target[e] : -1;
            if (bad >= 0) {
                throw damaged.apply("edge " + e + " joins node " + bad + ", a grid cell that is no node");
            }
        }
    }
}
