package org.robustroute.graph.routing;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Future;
import org.robustroute.graph.Graph;
import org.robustroute.graph.TerrainCells;

/**
 * The lower-bound metric of a graph with an implicit terrain grid ({@link TerrainCells}) in one direction, laid out
 * for the landmark preparation's one-to-all searches: the same distances as {@link BoundGraph}, several times
 * faster on a large grid.
 * <p>
 * A search over millions of cells is bound by memory latency: its frontier is a ring that crosses every row, and
 * each node scanned touches its own bounds and its neighbours' distances. Here the cells are numbered internally in
 * square tiles of {@code 2^tileBits} cells a side (the explicit nodes keep their ids), so that a ring's neighbours
 * share cache lines and pages whichever way it runs; a cell's edges are its grid slots (the graph's own slot order),
 * one 16-bit bound per slot ({@link #NONE} where there is no edge), the neighbour found by a per-slot step that
 * depends only on the cell's place in its tile. Edges that are no grid slot (roads, links) or whose bound does not
 * fit 16 bits are listed apart, per internal node. Distances come back in node-id order.
 * <p>
 * Immutable once built; searches may run on several threads at once.
 */
final class GridBoundGraph implements BoundSearch {
    /** Bound of a slot without an edge. */
    static final char NONE = 0xFFFF;
    /** Log2 of the tile side the preparation uses: 4 x 4 cells, one cache line of distances. */
    static final int TILE_BITS = 2;

    private final int explicit;
    private final int nodeCount;
    private final int nx;
    private final int ny;
    private final int tileBits;
    private final int tilesX;
    private final int internalCount;
    private final int slots;
    /** Per internal cell {@code q - explicit} and slot: the bound, ms; {@link #NONE} without an edge. */
    private final char[] bound;
    /** Per position in a tile ({@code (q - explicit) & tileMask}) and slot: the internal id difference. */
    private final int[] step;
    private final int tileMask;
    /** One bit per internal id: it has edges listed apart. */
    private final long[] hasFar;
    /** Per internal id the index of its first pair in {@link #far}; internalCount + 1 entries. */
    private final int[] farFirst;
    /** (neighbour internal id, bound ms) pairs. */
    private final int[] far;
    private final int shift;
    private final int windowBits;

    private GridBoundGraph(GridBoundGraph shape, char[] bound, long[] hasFar, int[] farFirst, int[] far) {
        this(shape.explicit, shape.nodeCount, shape.nx, shape.ny, shape.tileBits, shape.slots, bound, shape.step,
                hasFar, farFirst, far, shape.shift, shape.windowBits);
    }

    private GridBoundGraph(int explicit, int nodeCount, int nx, int ny, int tileBits, int slots, char[] bound,
                           int[] step, long[] hasFar, int[] farFirst, int[] far, int shift, int windowBits) {
        this.explicit = explicit;
        this.nodeCount = nodeCount;
        this.nx = nx;
        this.ny = ny;
        this.tileBits = tileBits;
        this.tilesX = tiles(nx, tileBits);
        this.internalCount = explicit + (tilesX * tiles(ny, tileBits) << 2 * tileBits);
        this.tileMask = (1 << 2 * tileBits) - 1;
        this.slots = slots;
        this.bound = bound;
        this.step = step;
        this.hasFar = hasFar;
        this.farFirst = farFirst;
        this.far = far;
        this.shift = shift;
        this.windowBits = windowBits;
    }

    private static int tiles(int cells, int tileBits) {
        return (cells + (1 << tileBits) - 1) >>> tileBits;
    }

    /** @return true when the graph has a grid this layout serves: a grid whose internal ids fit an int */
    static boolean fits(Graph g, int tileBits) {
        TerrainCells c = g.terrainCells();
        if (c == null || c.cellCount() == 0) {
            return false;
        }
        long internal = g.explicitNodeCount()
                + ((long) tiles(c.nx(), tileBits) * tiles(c.ny(), tileBits) << 2 * tileBits);
        return internal * c.neighbours() < Integer.MAX_VALUE - 16;
    }

    /**
     * @param pool runs the per-row work (bounds of the cells, the reversal) in parallel
     * @return the forward metric (edges leaving each node) and the backward one (edges entering it), in that order
     */
    static GridBoundGraph[] build(Graph g, LowerBoundSpeeds speeds, int tileBits, ExecutorService pool,
                                  int parts) throws InterruptedException, ExecutionException {
        TerrainCells cells = g.terrainCells();
        int nx = cells.nx();
        int ny = cells.ny();
        int slots = cells.neighbours();
        int explicit = g.explicitNodeCount();
        int explicitEdges = g.explicitEdgeCount();
        int[][] fwd = slots == 16 ? TerrainCells.FORWARD_16 : TerrainCells.FORWARD_8;
        int half = slots / 2;
        int[] di = new int[slots];
        int[] dj = new int[slots];
        for (int f = 0; f < half; f++) {
            di[f] = fwd[f][0];
            dj[f] = fwd[f][1];
            di[f + half] = -fwd[f][0];
            dj[f + half] = -fwd[f][1];
        }
        int tilesX = tiles(nx, tileBits);
        int side = 1 << tileBits;
        int[] step = new int[(side * side) * slots];
        for (int wj = 0; wj < side; wj++) {
            for (int wi = 0; wi < side; wi++) {
                for (int s = 0; s < slots; s++) {
                    int ti = wi + di[s];
                    int tj = wj + dj[s];
                    int to = ((Math.floorDiv(tj, side) * tilesX + Math.floorDiv(ti, side)) << 2 * tileBits)
                            + ((tj & side - 1) << tileBits) + (ti & side - 1);
                    step[((wj << tileBits) + wi) * slots + s] = to - ((wj << tileBits) + wi);
                }
            }
        }
        GridBoundGraph shape = new GridBoundGraph(explicit, g.nodeCount(), nx, ny, tileBits, slots, null, step,
                null, null, null, 0, 0);
        int internal = shape.internalCount;
        char[] fb = new char[(internal - explicit) * slots];
        Arrays.fill(fb, NONE);
        // bound magnitudes (for the bucket width) and the slots whose bound needs more than 16 bits, per part
        int rowsPer = (ny + parts - 1) / parts;
        List<Future<Part>> made = new ArrayList<>();
        for (int p0 = 0; p0 < ny; p0 += rowsPer) {
            int from = p0;
            int to = Math.min(ny, p0 + rowsPer);
            GridBoundGraph sh = shape;
            made.add(pool.submit(() -> sh.cellBounds(g, speeds, from, to, fb)));
        }
        long[] magnitudes = new long[33];
        long edges = 0;
        List<int[]> apartList = new ArrayList<>();
        for (Future<Part> f : made) {
            Part r = f.get();
            for (int i = 0; i < magnitudes.length; i++) {
                magnitudes[i] += r.magnitudes[i];
                edges += r.magnitudes[i];
            }
            apartList.add(r.apart);
        }
        // explicit edges: roads, links and turn copies
        int[] ex = new int[3 * explicitEdges];
        for (int e = 0; e < explicitEdges; e++) {
            int w = speeds.boundMs(g, e);
            magnitudes[32 - Integer.numberOfLeadingZeros(w)]++;
            edges++;
            ex[3 * e] = g.source(e);
            ex[3 * e + 1] = g.target(e);
            ex[3 * e + 2] = w;
        }
        apartList.add(ex);
        int bits = 32;
        while (bits > 0 && magnitudes[bits] == 0) {
            bits--;
        }
        int bucketShift = BoundGraph.bucketShift(magnitudes, edges);
        int window = BoundGraph.windowBits(bits, bucketShift);
        shape = new GridBoundGraph(explicit, g.nodeCount(), nx, ny, tileBits, slots, null, step, null, null, null,
                bucketShift, window);
        // the backward bounds: slot s of a cell is the forward edge into it from its neighbour in direction s
        char[] bb = new char[fb.length];
        Arrays.fill(bb, NONE);
        List<Future<?>> jobs = new ArrayList<>();
        GridBoundGraph sh = shape;
        for (int p0 = 0; p0 < ny; p0 += rowsPer) {
            int from = p0;
            int to = Math.min(ny, p0 + rowsPer);
            jobs.add(pool.submit(() -> {
                for (int j = from; j < to; j++) {
                    for (int i = 0; i < nx; i++) {
                        int t = sh.internal(i, j) - explicit;
                        for (int s = 0; s < slots; s++) {
                            int si = i + di[s];
                            int sj = j + dj[s];
                            if (si < 0 || si >= nx || sj < 0 || sj >= ny) {
                                continue;
                            }
                            int src = sh.internal(si, sj) - explicit;
                            bb[t * slots + s] = fb[src * slots + (s < half ? s + half : s - half)];
                        }
                    }
                }
            }));
        }
        for (Future<?> f : jobs) {
            f.get();
        }
        return new GridBoundGraph[]{shape.withApart(fb, apartList, false), shape.withApart(bb, apartList, true)};
    }

    /** Bound magnitudes of a part's slots and its slots listed apart, (source, target, bound) triples. */
    private record Part(long[] magnitudes, int[] apart) {
    }

    /** Fills the 16-bit bounds of the cells of rows {@code from .. to - 1}. */
    private Part cellBounds(Graph g, LowerBoundSpeeds speeds, int from, int to, char[] fb) {
        long[] magnitudes = new long[33];
        int explicitEdges = g.explicitEdgeCount();
        int[] apart = new int[0];
        int k = 0;
        for (int j = from; j < to; j++) {
            for (int i = 0; i < nx; i++) {
                int c = j * nx + i;
                int node = explicit + c;
                if (!g.isNode(node)) {
                    continue;
                }
                int base = (internal(i, j) - explicit) * slots;
                for (int s = 0; s < slots; s++) {
                    int e = explicitEdges + c * slots + s;
                    if (!g.isEdge(e)) {
                        continue;
                    }
                    int w = speeds.boundMs(g, e);
                    magnitudes[32 - Integer.numberOfLeadingZeros(w)]++;
                    if (w < NONE) {
                        fb[base + s] = (char) w;
                    } else {
                        if (k + 3 > apart.length) {
                            apart = Arrays.copyOf(apart, Math.max(48, 2 * apart.length));
                        }
                        apart[k++] = node;
                        apart[k++] = g.target(e);
                        apart[k++] = w;
                    }
                }
            }
        }
        return new Part(magnitudes, Arrays.copyOf(apart, k));
    }

    /** @return this shape with the bounds and the edges listed apart, (source, target, bound) triples by node id */
    private GridBoundGraph withApart(char[] b, List<int[]> triples, boolean reversed) {
        int[] count = new int[internalCount + 1];
        int m = 0;
        for (int[] t : triples) {
            for (int i = 0; i < t.length; i += 3) {
                count[internal(reversed ? t[i + 1] : t[i]) + 1]++;
                m++;
            }
        }
        for (int i = 0; i < internalCount; i++) {
            count[i + 1] += count[i];
        }
        int[] pairs = new int[2 * m];
        int[] next = Arrays.copyOf(count, internalCount);
        long[] bits = new long[(internalCount + 63) >>> 6];
        for (int[] t : triples) {
            for (int i = 0; i < t.length; i += 3) {
                int u = internal(reversed ? t[i + 1] : t[i]);
                int v = internal(reversed ? t[i] : t[i + 1]);
                int p = next[u]++;
                pairs[2 * p] = v;
                pairs[2 * p + 1] = t[i + 2];
                bits[u >>> 6] |= 1L << u;
            }
        }
        return new GridBoundGraph(this, b, bits, count, pairs);
    }

    /** @return the internal id of cell (i, j) */
    private int internal(int i, int j) {
        return explicit + (((j >>> tileBits) * tilesX + (i >>> tileBits)) << 2 * tileBits)
                + ((j & (1 << tileBits) - 1) << tileBits) + (i & (1 << tileBits) - 1);
    }

    /** @return the internal id of a node id */
    private int internal(int node) {
        if (node < explicit) {
            return node;
        }
        int c = node - explicit;
        return internal(c % nx, c / nx);
    }

    /** @return true when an edge leaves the node */
    @Override
    public boolean hasEdges(int node) {
        int q = internal(node);
        if ((hasFar[q >>> 6] & 1L << q) != 0) {
            return true;
        }
        if (q < explicit) {
            return false;
        }
        for (int s = 0, base = (q - explicit) * slots; s < slots; s++) {
            if (bound[base + s] != NONE) {
                return true;
            }
        }
        return false;
    }

    /**
     * The search of {@link BoundGraph#distancesFrom(int, int)} (buckets of the same width, label-correcting, so
     * exact) over this layout.
     *
     * @return integer distances over the bounds from the origin, milliseconds, indexed by node id;
     * {@link Landmarks#UNREACHABLE} where it does not reach
     */
    @Override
    public int[] distancesFrom(int origin) {
        int[] d = new int[internalCount];
        Arrays.fill(d, Landmarks.UNREACHABLE);
        BucketQueue queue = new BucketQueue(shift, windowBits);
        int o = internal(origin);
        d[o] = 0;
        queue.push(0, o);
        int explicit = this.explicit;
        int slots = this.slots;
        int tileMask = this.tileMask;
        char[] bound = this.bound;
        int[] step = this.step;
        long[] hasFar = this.hasFar;
        while (!queue.isEmpty()) {
            long top = queue.pop();
            int q = BucketQueue.value(top);
            int dq = BucketQueue.key(top);
            if (dq != d[q]) {
                continue;
            }
            if (q >= explicit) {
                int c = q - explicit;
                int base = c * slots;
                int steps = (c & tileMask) * slots;
                for (int s = 0; s < slots; s++) {
                    int w = bound[base + s];
                    if (w != NONE) {
                        int v = q + step[steps + s];
                        int dv = dq + w;
                        if (dv < d[v]) {
                            d[v] = dv;
                            queue.push(dv, v);
                        }
                    }
                }
            }
            if ((hasFar[q >>> 6] & 1L << q) != 0) {
                for (int i = farFirst[q], end = farFirst[q + 1]; i < end; i++) {
                    int v = far[2 * i];
                    long dv = (long) dq + far[2 * i + 1];
                    if (dv < d[v]) {
                        d[v] = (int) dv;
                        queue.push((int) dv, v);
                    }
                }
            }
        }
        return inNodeOrder(d);
    }

    private int[] inNodeOrder(int[] d) {
        int[] out = new int[nodeCount];
        System.arraycopy(d, 0, out, 0, explicit);
        for (int j = 0; j < ny; j++) {
            for (int i = 0, c = j * nx; i < nx; i++, c++) {
                out[explicit + c] = d[internal(i, j)];
            }
        }
        return out;
    }
}
