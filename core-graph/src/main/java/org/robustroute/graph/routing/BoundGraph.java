package org.robustroute.graph.routing;

import java.util.Arrays;
import java.util.HashMap;
import java.util.Map;
import org.robustroute.graph.Graph;

/**
 * The lower-bound metric of a graph in one direction as a compact adjacency, for the landmark preparation's
 * one-to-all searches: per node its neighbours and the edges' bounds in whole milliseconds
 * ({@link LowerBoundSpeeds#boundMs}) in one run of memory, and nothing else of the graph is read while searching.
 * {@link #forward} lists the edges leaving each node (neighbour = target), its {@link #transpose()} the edges
 * entering it (neighbour = source).
 * <p>
 * An edge whose neighbour lies at one of the graph's most common id offsets (on a terrain grid: the neighbour
 * directions) and whose bound fits in 27 bits is one int, the offset's index in the top 5 bits; any other edge is
 * two ints (marker and bound, neighbour) or three (marker, neighbour, bound). On a grid that is 4 bytes an edge.
 * <p>
 * Immutable once built.
 */
final class BoundGraph implements BoundSearch {
    private static final int BOUND_BITS = 27;
    private static final int BOUND_MASK = (1 << BOUND_BITS) - 1;
    /** Index of an entry whose neighbour follows it; its bound is in the low bits. */
    private static final int FAR = 30;
    /** Index of an entry whose neighbour and bound follow it. */
    private static final int FAR_LONG = 31;

    /** Per node the index in {@link #adj} of its first entry; {@code first[n]} = the used length. */
    private final int[] first;
    private final int[] adj;
    /** The neighbour id offsets of one-int entries, by index. */
    private final int[] offsets;
    /** Bucket width of the searches, as a power of two: see {@link #bucketShift}. */
    private final int shift;
    /** Bits of the largest bound: every bound is below {@code 2^boundBits} ms. */
    private final int boundBits;

    private BoundGraph(int[] first, int[] adj, int[] offsets, int shift, int boundBits) {
        this.first = first;
        this.adj = adj;
        this.offsets = offsets;
        this.shift = shift;
        this.boundBits = boundBits;
    }

    /** @return the edges leaving each node of the graph (ids that are no node have none) with their bounds */
    static BoundGraph forward(Graph g, LowerBoundSpeeds speeds) {
        int n = g.nodeCount();
        int[] buf = new int[g.maxDegree()];
        int[] offsets = commonOffsets(g, buf);
        OffsetIndex index = new OffsetIndex(offsets);
        int[] first = new int[n + 1];
        int[] adj = new int[Math.max(16, g.liveEdgeCount())];
        // how many bounds have their highest bit at each position (0: bound 0), for the bucket width
        long[] magnitudes = new long[33];
        long edges = 0;
        int pos = 0;
        for (int u = 0; u < n; u++) {
            first[u] = pos;
            if (!g.isNode(u)) {
                continue;
            }
            int deg = g.outEdges(u, buf);
            if (pos + 3 * deg > adj.length) {
                adj = Arrays.copyOf(adj, Math.max(pos + 3 * deg, adj.length + adj.length / 2));
            }
            for (int i = 0; i < deg; i++) {
                int e = buf[i];
                int v = g.target(e);
                int w = speeds.boundMs(g, e);
                magnitudes[32 - Integer.numberOfLeadingZeros(w)]++;
                int s = index.of(v - u);
                if (s >= 0 && w <= BOUND_MASK) {
                    adj[pos++] = s << BOUND_BITS | w;
                } else if (w <= BOUND_MASK) {
                    adj[pos++] = FAR << BOUND_BITS | w;
                    adj[pos++] = v;
                } else {
                    adj[pos++] = FAR_LONG << BOUND_BITS;
                    adj[pos++] = v;
                    adj[pos++] = w;
                }
            }
            edges += deg;
        }
        first[n] = pos;
        int bits = magnitudes.length - 1;
        while (bits > 0 && magnitudes[bits] == 0) {
            bits--;
        }
        return new BoundGraph(first, adj, offsets, bucketShift(magnitudes, edges), bits);
    }

    /**
     * @return up to 30 neighbour id offsets, most common first, counted over the edges of at most 65,536 nodes
     * spread over the ids: on a terrain grid its neighbour directions
     */
    private static int[] commonOffsets(Graph g, int[] buf) {
        int n = g.nodeCount();
        int step = Math.max(1, n / 65_536);
        Map<Integer, Integer> count = new HashMap<>();
        for (int u = 0; u < n; u += step) {
            if (g.isNode(u)) {
                for (int i = 0, deg = g.outEdges(u, buf); i < deg; i++) {
                    count.merge(g.target(buf[i]) - u, 1, Integer::sum);
                }
            }
        }
        return count.entrySet().stream()
                .sorted((a, b) -> a.getValue().equals(b.getValue()) ? Integer.compare(a.getKey(), b.getKey())
                        : Integer.compare(b.getValue(), a.getValue()))
                .limit(FAR).mapToInt(Map.Entry::getKey).toArray();
    }

    /** A tiny open-addressing map from an offset to its index among the common ones. */
    private static final class OffsetIndex {
        private final int[] keys = new int[64];
        private final int[] values = new int[64];
        private final boolean[] used = new boolean[64];

        OffsetIndex(int[] offsets) {
            for (int i = 0; i < offsets.length; i++) {
                int h = slot(offsets[i]);
                while (used[h]) {
                    h = (h + 1) & 63;
                }
                used[h] = true;
                keys[h] = offsets[i];
                values[h] = i;
            }
        }

        private static int slot(int key) {
            return (key * 0x9E3779B9) >>> 26;
        }

        /** @return the offset's index, -1 when it is not a common one */
        int of(int offset) {
            for (int h = slot(offset); used[h]; h = (h + 1) & 63) {
                if (keys[h] == offset) {
                    return values[h];
                }
            }
            return -1;
        }
    }

    /**
     * @return log2 of the bucket width, ms, of the searches: the highest bit of the median bound. Nodes whose
     * distances agree above it are scanned in any order, and one scanned before a shorter path to it was found is
     * scanned again; with the width at most the median weight that is rare (on the 20 m terrain grid a few road
     * nodes), while the queue moves no pair between buckets and needs no ordering inside one.
     */
    static int bucketShift(long[] magnitudes, long edges) {
        long seen = 0;
        for (int bit = 0; bit < magnitudes.length; bit++) {
            seen += magnitudes[bit];
            if (2 * seen >= edges) {
                return Math.max(0, bit - 1);
            }
        }
        return 0;
    }

    /**
     * @return the same edges reversed: per node the edges entering it, with their sources and bounds. An entry keeps
     * its length (the offsets turn round), so the runs are laid out by counting and filled in source order.
     */
    BoundGraph transpose() {
        int n = first.length - 1;
        int[] tFirst = new int[n + 1];
        for (int u = 0; u < n; u++) {
            for (int i = first[u], end = first[u + 1]; i < end; ) {
                int s = adj[i] >>> BOUND_BITS;
                int len = s < FAR ? 1 : s == FAR ? 2 : 3;
                int v = s < FAR ? u + offsets[s] : adj[i + 1];
                tFirst[v + 1] += len;
                i += len;
            }
        }
        for (int v = 0; v < n; v++) {
            tFirst[v + 1] += tFirst[v];
        }
        int[] tAdj = new int[Math.max(16, tFirst[n])];
        int[] next = Arrays.copyOf(tFirst, n);
        for (int u = 0; u < n; u++) {
            for (int i = first[u], end = first[u + 1]; i < end; ) {
                int x = adj[i];
                int s = x >>> BOUND_BITS;
                if (s < FAR) {
                    tAdj[next[u + offsets[s]]++] = x;
                    i++;
                } else {
                    int p = next[adj[i + 1]];
                    tAdj[p] = x;
                    tAdj[p + 1] = u;
                    if (s == FAR_LONG) {
                        tAdj[p + 2] = adj[i + 2];
                    }
                    int len = s == FAR ? 2 : 3;
                    next[adj[i + 1]] = p + len;
                    i += len;
                }
            }
        }
        int[] tOffsets = new int[offsets.length];
        for (int i = 0; i < offsets.length; i++) {
            tOffsets[i] = -offsets[i];
        }
        return new BoundGraph(tFirst, tAdj, tOffsets, shift, boundBits);
    }

    /** @return number of node ids covered */
    int nodeCount() {
        return first.length - 1;
    }

    /** @return true when the node has an edge listed */
    @Override
    public boolean hasEdges(int node) {
        return first[node + 1] > first[node];
    }

    /**
     * @return log2 of the ring of buckets a search needs so that a node's queued distance, at most one edge beyond
     * the bucket being scanned, is in it; at most 2^10 buckets, the rare longer edges wait in the overflow
     */
    private int windowBits(int bucketShift) {
        return windowBits(boundBits, bucketShift);
    }

    /** @return {@link #windowBits(int)} of a metric whose bounds are all below {@code 2^boundBits} ms */
    static int windowBits(int boundBits, int bucketShift) {
        return Math.max(1, Math.min(10, boundBits - bucketShift + 1));
    }

    /** @return the distances of {@link #distancesFrom(int, int)} with the graph's own bucket width */
    @Override
    public int[] distancesFrom(int origin) {
        return distancesFrom(origin, shift);
    }

    /**
     * A label-correcting search in buckets of {@code 2^bucketShift} ms: nodes come out of a {@link BucketQueue} in
     * the order of their distances with the low bits ignored, and a node is scanned whenever it comes out with its
     * current distance (an entry above it is stale). A node's distance only falls, each fall queues it again, so
     * when the queue is empty no edge can shorten any distance: they are the exact shortest ones whatever the
     * order was, the order only sets how often a node is scanned (once each with a width of 1, a shift of 0).
     *
     * @return integer distances over the bounds from the origin along this adjacency, milliseconds;
     * {@link Landmarks#UNREACHABLE} where it does not reach
     */
    int[] distancesFrom(int origin, int bucketShift) {
        int n = nodeCount();
        int[] d = new int[n];
        Arrays.fill(d, Landmarks.UNREACHABLE);
        BucketQueue queue = new BucketQueue(bucketShift, windowBits(bucketShift));
        d[origin] = 0;
        queue.push(0, origin);
        int[] first = this.first;
        int[] adj = this.adj;
        int[] offsets = this.offsets;
        while (!queue.isEmpty()) {
            long top = queue.pop();
            int u = BucketQueue.value(top);
            int du = BucketQueue.key(top);
            if (du != d[u]) {
                continue;
            }
            for (int i = first[u], end = first[u + 1]; i < end; ) {
                int x = adj[i++];
                int s = x >>> BOUND_BITS;
                int w = x & BOUND_MASK;
                int v;
                if (s < FAR) {
                    v = u + offsets[s];
                } else {
                    v = adj[i++];
                    if (s == FAR_LONG) {
                        w = adj[i++];
                    }
                }
                long dv = (long) du + w;
                if (dv < d[v]) {
                    d[v] = (int) dv;
                    queue.push((int) dv, v);
                }
            }
        }
        return d;
    }
}
