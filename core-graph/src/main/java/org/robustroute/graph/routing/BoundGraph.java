package org.robustroute.graph.routing;

import java.util.Arrays;
import org.robustroute.graph.Graph;

/**
 * The lower-bound metric of a graph in one direction as a compact adjacency, for the landmark preparation's
 * one-to-all searches: per node the neighbours and the edges' bounds in whole milliseconds
 * ({@link LowerBoundSpeeds#boundMs}), side by side in one array so that a scanned node's edges are one run of
 * memory and nothing else of the graph is read while searching. {@link #forward} lists the edges leaving each
 * node (neighbour = target), its {@link #transpose()} the edges entering it (neighbour = source).
 * <p>
 * Immutable once built.
 */
final class BoundGraph {
    /** Per node the index in {@link #adj} of its first pair; {@code first[n]} = the used length. */
    private final int[] first;
    /** Pairs (neighbour node, bound ms), node after node. */
    private final int[] adj;
    /** Bucket width of the searches, as a power of two: see {@link #bucketShift}. */
    private final int shift;
    /** Bits of the largest bound: every bound is below {@code 2^boundBits} ms. */
    private final int boundBits;

    private BoundGraph(int[] first, int[] adj, int shift, int boundBits) {
        this.first = first;
        this.adj = adj;
        this.shift = shift;
        this.boundBits = boundBits;
    }

    /** @return the edges leaving each node of the graph (ids that are no node have none) with their bounds */
    static BoundGraph forward(Graph g, LowerBoundSpeeds speeds) {
        int n = g.nodeCount();
        int[] first = new int[n + 1];
        int[] adj = new int[2 * Math.max(0, g.liveEdgeCount())];
        int[] buf = new int[g.maxDegree()];
        // how many bounds have their highest bit at each position (0: bound 0), for the bucket width
        long[] magnitudes = new long[33];
        int pos = 0;
        for (int v = 0; v < n; v++) {
            first[v] = pos;
            if (!g.isNode(v)) {
                continue;
            }
            int deg = g.outEdges(v, buf);
            if (pos + 2 * deg > adj.length) {
                adj = Arrays.copyOf(adj, Math.max(pos + 2 * deg, adj.length + adj.length / 2 + 16));
            }
            for (int i = 0; i < deg; i++) {
                int e = buf[i];
                int b = speeds.boundMs(g, e);
                adj[pos++] = g.target(e);
                adj[pos++] = b;
                magnitudes[32 - Integer.numberOfLeadingZeros(b)]++;
            }
        }
        first[n] = pos;
        int bits = magnitudes.length - 1;
        while (bits > 0 && magnitudes[bits] == 0) {
            bits--;
        }
        return new BoundGraph(first, adj, bucketShift(magnitudes, pos / 2), bits);
    }

    /**
     * @return log2 of the bucket width, ms, of the searches: the highest bit of the median bound. Nodes whose
     * distances agree above it are scanned in any order, and one scanned before a shorter path to it was found is
     * scanned again; with the width at most the median weight that is rare (on the 20 m terrain grid a few road
     * nodes), while the queue moves no pair between buckets and needs no ordering inside one.
     */
    private static int bucketShift(long[] magnitudes, long edges) {
        long seen = 0;
        for (int bit = 0; bit < magnitudes.length; bit++) {
            seen += magnitudes[bit];
            if (2 * seen >= edges) {
                return Math.max(0, bit - 1);
            }
        }
        return 0;
    }

    /** @return the same edges reversed: per node the edges entering it, with their sources and bounds */
    BoundGraph transpose() {
        int n = first.length - 1;
        int used = first[n];
        int[] tFirst = new int[n + 1];
        for (int i = 0; i < used; i += 2) {
            tFirst[adj[i] + 1] += 2;
        }
        for (int v = 0; v < n; v++) {
            tFirst[v + 1] += tFirst[v];
        }
        int[] tAdj = new int[used];
        // each node's run filled from its end down, so the sources come in increasing order
        int[] end = Arrays.copyOfRange(tFirst, 1, n + 1);
        for (int u = n - 1; u >= 0; u--) {
            for (int i = first[u + 1] - 2; i >= first[u]; i -= 2) {
                int p = end[adj[i]] -= 2;
                tAdj[p] = u;
                tAdj[p + 1] = adj[i + 1];
            }
        }
        return new BoundGraph(tFirst, tAdj, shift, boundBits);
    }

    /**
     * @return log2 of the ring of buckets a search needs so that a node's queued distance, at most one edge beyond
     * the bucket being scanned, is in it; at most 2^10 buckets, the rare longer edges wait in the overflow
     */
    private int windowBits(int bucketShift) {
        return Math.max(1, Math.min(10, boundBits - bucketShift + 1));
    }

    /** @return number of node ids covered */
    int nodeCount() {
        return first.length - 1;
    }

    /** @return number of edges listed for the node */
    int degree(int node) {
        return (first[node + 1] - first[node]) / 2;
    }

    /** @return the distances of {@link #distancesFrom(int, int)} with the graph's own bucket width */
    int[] distancesFrom(int origin) {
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
        while (!queue.isEmpty()) {
            long top = queue.pop();
            int u = BucketQueue.value(top);
            int du = BucketQueue.key(top);
            if (du != d[u]) {
                continue;
            }
            for (int i = first[u], end = first[u + 1]; i < end; i += 2) {
                int v = adj[i];
                long dv = (long) du + adj[i + 1];
                if (dv < d[v]) {
                    d[v] = (int) dv;
                    queue.push((int) dv, v);
                }
            }
        }
        return d;
    }
}
