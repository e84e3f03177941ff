package org.robustroute.graph.index;

import java.util.Arrays;
import org.robustroute.graph.GeoMath;
import org.robustroute.graph.Graph;
import org.robustroute.graph.TerrainCells;
import org.robustroute.graph.util.IntList;

/**
 * What an index made by {@link LocationIndex#forSnaps} lists: per snap point the window of index cells a snap
 * there scans, and the edges whose box meets a window. Explicit edges are tested one by one; the edges of an
 * implicit terrain grid are found from the cell arithmetic (only the grid cells near a window are looked at), so
 * the cost follows the windows' area, not the millions of grid edge ids of a large graph. Either way an edge is
 * listed exactly when the box of its points in clamped index cells meets a window.
 */
final class SnapArea {
    /** Per snap point {x0, x1, y0, y1}, index cells (x1 or y1 may be -1: an empty window). */
    final int[] windows;
    /** Per index cell: inside a window. */
    final boolean[] covered;
    /** The ids, increasing, of the edges whose box meets a window. */
    final int[] near;

    private final LocationIndex index;
    private final Graph graph;

    SnapArea(LocationIndex index, double[] snapPoints, double radiusM) {
        this.index = index;
        this.graph = index.graph();
        this.windows = windows(snapPoints, radiusM);
        this.covered = covered();
        IntList ids = new IntList();
        explicitNear(ids);
        gridNear(ids);
        this.near = ids.toArray();
    }

    /**
     * @return per snap point the cell range {x0, x1, y0, y1} a snap there within the radius scans: its rings stop
     * once (r - 1) cells exceed the radius, so r stays below radius / cell + 2
     */
    private int[] windows(double[] snapPoints, double radiusM) {
        int nx = index.nx();
        int ny = index.ny();
        int[] w = new int[2 * snapPoints.length];
        for (int i = 0; i < snapPoints.length / 2; i++) {
            double lat = snapPoints[2 * i];
            double lon = snapPoints[2 * i + 1];
            double cellM = Math.min(index.cellLon() * GeoMath.metresPerDegreeLon(lat),
                    index.cellLat() * GeoMath.metresPerDegreeLat());
            double reach = Math.min(Math.ceil(radiusM / cellM) + 2, nx + ny);
            double qx = Math.floor(index.u(lon));
            double qy = Math.floor(index.v(lat));
            w[4 * i] = (int) Math.max(0, Math.min(nx - 1, qx - reach));
            w[4 * i + 1] = (int) Math.max(-1, Math.min(nx - 1, qx + reach));
            w[4 * i + 2] = (int) Math.max(0, Math.min(ny - 1, qy - reach));
            w[4 * i + 3] = (int) Math.max(-1, Math.min(ny - 1, qy + reach));
        }
        return w;
    }

    private boolean[] covered() {
        int nx = index.nx();
        boolean[] c = new boolean[nx * index.ny()];
        for (int i = 0; i < windows.length; i += 4) {
            for (int iy = windows[i + 2]; iy <= windows[i + 3]; iy++) {
                for (int ix = windows[i]; ix <= windows[i + 1]; ix++) {
                    c[iy * nx + ix] = true;
                }
            }
        }
        return c;
    }

    /**
     * @return as {@link LocationIndex}'s full lists for the edges listed here (increasing), in the covered cells only:
     * gathered in one pass (a straight edge within a 2 x 2 block of cells, as any short grid edge is, without a
     * call per cell), then sorted by cell keeping the order of the edges. Only covered cells are visited, so
     * cost follows the area, not the millions of cells of a large index.
     */
    int[][] edgeLists(int cells) {
        int nx = index.nx();
        IntList cellOf = new IntList();
        IntList edgeOf = new IntList();
        IntList crossed = new IntList();
        for (int edge : near) {
            if (graph.pointCount(edge) == 2) {
                int s = graph.source(edge);
                int t = graph.target(edge);
                double us = index.u(graph.lon(s));
                double ut = index.u(graph.lon(t));
                double vs = index.v(graph.lat(s));
                double vt = index.v(graph.lat(t));
                int x0 = index.clampX((int) Math.floor(Math.min(us, ut)));
                int x1 = index.clampX((int) Math.floor(Math.max(us, ut)));
                int y0 = index.clampY((int) Math.floor(Math.min(vs, vt)));
                int y1 = index.clampY((int) Math.floor(Math.max(vs, vt)));
                if (x1 - x0 <= 1 && y1 - y0 <= 1) {
                    // the cells forEachCellOf lists for it, each once
                    for (int iy = y0; iy <= y1; iy++) {
                        for (int ix = x0; ix <= x1; ix++) {
                            int c = iy * nx + ix;
                            if (covered[c]) {
                                cellOf.add(c);
                                edgeOf.add(edge);
                            }
                        }
                    }
                    continue;
                }
            }
            crossed.clear();
            index.forEachCellOf(edge, crossed::add);
            int[] cs = crossed.toArray();
            Arrays.sort(cs);
            for (int i = 0; i < cs.length; i++) {
                if ((i == 0 || cs[i] != cs[i - 1]) && covered[cs[i]]) {
                    cellOf.add(cs[i]);
                    edgeOf.add(edge);
                }
            }
        }
        int[] cursor = new int[cells];
        for (int i = 0; i < cellOf.size(); i++) {
            cursor[cellOf.get(i)]++;
        }
        // starts over the covered cells in increasing order; the index reads no other cell's
        int[] start = new int[cells + 1];
        int[] run = {0};
        forEachCoveredCell(c -> {
            int n = cursor[c];
            start[c] = run[0];
            cursor[c] = run[0];
            run[0] += n;
            start[c + 1] = run[0];
        });
        int[] ids = new int[cellOf.size()];
        for (int i = 0; i < cellOf.size(); i++) {
            ids[cursor[cellOf.get(i)]++] = edgeOf.get(i);
        }
        return new int[][]{start, ids};
    }

    /** Calls back every covered cell once, in increasing order: row by row, each row's window spans merged. */
    void forEachCoveredCell(java.util.function.IntConsumer cell) {
        int n = windows.length / 4;
        int y0 = Integer.MAX_VALUE;
        int y1 = -1;
        for (int w = 0; w < n; w++) {
            if (windows[4 * w] <= windows[4 * w + 1] && windows[4 * w + 2] <= windows[4 * w + 3]) {
                y0 = Math.min(y0, windows[4 * w + 2]);
                y1 = Math.max(y1, windows[4 * w + 3]);
            }
        }
        int nx = index.nx();
        for (int iy = y0; iy <= y1; iy++) {
            int next = 0;
            while (true) {
                // the lowest span start at or after next among the windows on this row, to its end
                int from = Integer.MAX_VALUE;
                for (int w = 0; w < n; w++) {
                    if (windows[4 * w + 2] <= iy && iy <= windows[4 * w + 3] && windows[4 * w + 1] >= next) {
                        from = Math.min(from, Math.max(next, windows[4 * w]));
                    }
                }
                if (from == Integer.MAX_VALUE) {
                    break;
                }
                int to = from;
                for (int ix = from; ix < nx && covered[iy * nx + ix]; ix++) {
                    cell.accept(iy * nx + ix);
                    to = ix;
                }
                next = to + 1;
            }
        }
    }

    /** Adds, increasing, the explicit edges whose box meets a window. */
    private void explicitNear(IntList out) {
        for (int e = 0, m = graph.explicitEdgeCount(); e < m; e++) {
            if (graph.isEdge(e) && meets(e)) {
                out.add(e);
            }
        }
    }

    /**
     * Adds, increasing, the terrain grid edges whose box meets a window. An edge reaches at most a few grid cells
     * from the cell it leaves, so its source lies in the window widened by that reach (and a cell more for
     * rounding); only the cells there are looked at, row by row, each window's columns merged.
     */
    private void gridNear(IntList out) {
        TerrainCells tc = graph.terrainCells();
        if (tc == null) {
            return;
        }
        int reach = 0;
        for (int[] d : tc.neighbours() == 16 ? TerrainCells.FORWARD_16 : TerrainCells.FORWARD_8) {
            reach = Math.max(reach, Math.max(Math.abs(d[0]), Math.abs(d[1])));
        }
        double stepLon = tc.lon(1) - tc.lon(0);
        double stepLat = tc.lat(1) - tc.lat(0);
        int kx = (int) Math.ceil(reach * stepLon / index.cellLon()) + 1;
        int ky = (int) Math.ceil(reach * stepLat / index.cellLat()) + 1;
        int n = windows.length / 4;
        // per window the grid columns i0..i1 and rows j0..j1 that may hold a listed edge's source
        int[] range = new int[4 * n];
        int j0 = Integer.MAX_VALUE;
        int j1 = -1;
        for (int w = 0; w < n; w++) {
            int x0 = windows[4 * w];
            int x1 = windows[4 * w + 1];
            int y0 = windows[4 * w + 2];
            int y1 = windows[4 * w + 3];
            if (x1 < x0 || y1 < y0) {
                range[4 * w + 1] = -1;
                continue;
            }
            double lonLo = index.minLon() + (x0 - kx) * index.cellLon();
            double lonHi = index.minLon() + (x1 + 1 + kx) * index.cellLon();
            double latLo = index.minLat() + (y0 - ky) * index.cellLat();
            double latHi = index.minLat() + (y1 + 1 + ky) * index.cellLat();
            range[4 * w] = (int) Math.max(0, Math.floor((lonLo - tc.lon(0)) / stepLon) - 1);
            range[4 * w + 1] = (int) Math.min(tc.nx() - 1, Math.ceil((lonHi - tc.lon(0)) / stepLon) + 1);
            range[4 * w + 2] = (int) Math.max(0, Math.floor((latLo - tc.lat(0)) / stepLat) - 1);
            range[4 * w + 3] = (int) Math.min(tc.ny() - 1, Math.ceil((latHi - tc.lat(0)) / stepLat) + 1);
            if (range[4 * w] <= range[4 * w + 1] && range[4 * w + 2] <= range[4 * w + 3]) {
                j0 = Math.min(j0, range[4 * w + 2]);
                j1 = Math.max(j1, range[4 * w + 3]);
            }
        }
        int slots = tc.neighbours();
        int firstEdge = graph.explicitEdgeCount();
        int[] from = new int[n];
        int[] to = new int[n];
        for (int j = j0; j <= j1; j++) {
            // the windows' column intervals on this row, merged, in increasing order: ids come out increasing
            int k = 0;
            for (int w = 0; w < n; w++) {
                if (range[4 * w] <= range[4 * w + 1] && range[4 * w + 2] <= j && j <= range[4 * w + 3]) {
                    int at = k++;
                    while (at > 0 && from[at - 1] > range[4 * w]) {
                        from[at] = from[at - 1];
                        to[at] = to[at - 1];
                        at--;
                    }
                    from[at] = range[4 * w];
                    to[at] = range[4 * w + 1];
                }
            }
            int next = 0;
            for (int q = 0; q < k; q++) {
                for (int i = Math.max(from[q], next); i <= to[q]; i++) {
                    int cell = j * tc.nx() + i;
                    if (!tc.isPresent(cell)) {
                        continue;
                    }
                    for (int s = 0; s < slots; s++) {
                        int e = firstEdge + cell * slots + s;
                        if (graph.isEdge(e) && meets(e)) {
                            out.add(e);
                        }
                    }
                }
                next = Math.max(next, to[q] + 1);
            }
        }
    }

    /** @return true when the box of the edge's points in clamped index cells meets one of the windows */
    private boolean meets(int e) {
        int pc = graph.pointCount(e);
        if (pc == 2) {
            // a straight edge's box is its end nodes' cells' box (floor and clamp keep the order)
            int s = graph.source(e);
            int t = graph.target(e);
            int xs = cellX(graph.lon(s));
            int xt = cellX(graph.lon(t));
            int ys = cellY(graph.lat(s));
            int yt = cellY(graph.lat(t));
            return meets(Math.min(xs, xt), Math.max(xs, xt), Math.min(ys, yt), Math.max(ys, yt));
        }
        double u0 = Double.POSITIVE_INFINITY;
        double u1 = Double.NEGATIVE_INFINITY;
        double v0 = Double.POSITIVE_INFINITY;
        double v1 = Double.NEGATIVE_INFINITY;
        for (int i = 0; i < pc; i++) {
            double u = index.u(graph.pointLon(e, i));
            double v = index.v(graph.pointLat(e, i));
            u0 = Math.min(u0, u);
            u1 = Math.max(u1, u);
            v0 = Math.min(v0, v);
            v1 = Math.max(v1, v);
        }
        return meets(index.clampX((int) Math.floor(u0)), index.clampX((int) Math.floor(u1)),
                index.clampY((int) Math.floor(v0)), index.clampY((int) Math.floor(v1)));
    }

    private int cellX(double lon) {
        return index.clampX((int) Math.floor(index.u(lon)));
    }

    private int cellY(double lat) {
        return index.clampY((int) Math.floor(index.v(lat)));
    }

    private boolean meets(int x0, int x1, int y0, int y1) {
        for (int i = 0; i < windows.length; i += 4) {
            if (x1 >= windows[i] && x0 <= windows[i + 1] && y1 >= windows[i + 2] && y0 <= windows[i + 3]) {
                return true;
            }
        }
        return false;
    }
}
