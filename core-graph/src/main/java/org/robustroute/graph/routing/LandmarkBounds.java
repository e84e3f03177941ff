package org.robustroute.graph.routing;

import java.nio.IntBuffer;
import java.util.Arrays;

/**
 * The landmark lower bounds of one query, evaluated on a subset of the landmarks: the "active" landmarks that give
 * the best bound between the query's sources and targets (Goldberg and Harrelson 2005; GraphHopper uses the same
 * idea). Any subset gives a valid and consistent bound (each landmark's triangle inequality is one on its own, and
 * a maximum of consistent bounds is consistent), so the search stays exact; a few well-chosen landmarks give nearly
 * the bound of all of them at a fraction of the reads per node.
 * <p>
 * Bounds are in whole milliseconds of the lower-bound metric; {@link #UNREACHABLE_MS} where the landmarks prove
 * that no target can be reached (or, from the sources, that the node cannot be reached). Not thread-safe in the
 * sense that one instance serves one query of one search; it holds no mutable state.
 */
final class LandmarkBounds {
    /** A bound that proves the node cannot reach a target (or be reached from a source). */
    static final long UNREACHABLE_MS = Long.MAX_VALUE;
    private static final int UNREACHABLE = Landmarks.UNREACHABLE;

    private final IntBuffer dist;
    /** Ints per node in {@link #dist}: two per landmark. */
    private final int stride;
    /** Per active landmark its offset in a node's record, 2 * landmark index, ascending. */
    private final int[] offset;
    /** Per active landmark the offset of its distances in a block of {@link #columns}. */
    private final int[] columnOffset;
    /** Where a node's distances are read: the landmark-major copy of the graph's landmarks. */
    private final LandmarkColumns columns;
    // per end (source or target) and active landmark: d(L, end) and d(end, L), milliseconds
    private final int[][] fromT;
    private final int[][] toT;
    private final int[][] fromS;
    private final int[][] toS;

    /**
     * @param landmarks the graph's landmarks
     * @param active    indices of the landmarks to evaluate (0 .. count - 1)
     */
    private LandmarkBounds(Landmarks landmarks, IntBuffer dist, int[] active, int[] sources, int[] targets) {
        this.dist = dist;
        this.stride = 2 * landmarks.count();
        int[] sorted = active.clone();
        Arrays.sort(sorted);
        this.offset = new int[sorted.length];
        for (int i = 0; i < sorted.length; i++) {
            offset[i] = 2 * sorted[i];
        }
        this.columnOffset = new int[sorted.length];
        for (int i = 0; i < sorted.length; i++) {
            columnOffset[i] = LandmarkColumns.offset(sorted[i]);
        }
        this.columns = landmarks.columns();
        this.fromT = ends(targets, 0);
        this.toT = ends(targets, 1);
        this.fromS = ends(sources, 0);
        this.toS = ends(sources, 1);
    }

    /** @return the bounds of a query on all the landmarks */
    static LandmarkBounds all(Landmarks landmarks, IntBuffer dist, int[] sources, int[] targets) {
        int[] every = new int[landmarks.count()];
        Arrays.setAll(every, i -> i);
        return new LandmarkBounds(landmarks, dist, every, sources, targets);
    }

    /**
     * @param wanted how many landmarks to evaluate; all of them when the graph has no more
     * @return the bounds of a query on the {@code wanted} landmarks that bound the cost from the sources to the
     * targets best (summed over the source and target pairs)
     */
    static LandmarkBounds active(Landmarks landmarks, IntBuffer dist, int wanted, int[] sources, int[] targets) {
        int k = landmarks.count();
        if (wanted >= k) {
            return all(landmarks, dist, sources, targets);
        }
        long[] score = new long[k];
        for (int s : sources) {
            for (int t : targets) {
                for (int l = 0; l < k; l++) {
                    score[l] += pairBound(dist, k, l, s, t);
                }
            }
        }
        Integer[] order = new Integer[k];
        Arrays.setAll(order, i -> i);
        // best first; ties by index, so the choice is the same on every run
        Arrays.sort(order, (a, b) -> score[a] != score[b] ? Long.compare(score[b], score[a]) : Integer.compare(a, b));
        int[] pick = new int[Math.max(1, wanted)];
        for (int i = 0; i < pick.length; i++) {
            pick[i] = order[i];
        }
        return new LandmarkBounds(landmarks, dist, pick, sources, targets);
    }

    /** @return one landmark's bound from s to t, milliseconds, 0 where a distance is unknown */
    private static long pairBound(IntBuffer dist, int k, int l, int s, int t) {
        int fs = dist.get((s * k + l) * 2);
        int ts = dist.get((s * k + l) * 2 + 1);
        int ft = dist.get((t * k + l) * 2);
        int tt = dist.get((t * k + l) * 2 + 1);
        long h = 0;
        if (fs != UNREACHABLE && ft != UNREACHABLE) {
            h = Math.max(h, (long) ft - fs);
        }
        if (ts != UNREACHABLE && tt != UNREACHABLE) {
            h = Math.max(h, (long) ts - tt);
        }
        return h;
    }

    private int[][] ends(int[] nodes, int part) {
        int[][] out = new int[nodes.length][offset.length];
        for (int i = 0; i < nodes.length; i++) {
            for (int a = 0; a < offset.length; a++) {
                out[i][a] = dist.get(nodes[i] * stride + offset[a] + part);
            }
        }
        return out;
    }

    /** @return number of landmarks evaluated */
    int activeCount() {
        return offset.length;
    }

    /**
     * @return a lower bound, milliseconds, of the cost from the node to the nearest target;
     * {@link #UNREACHABLE_MS} where the landmarks prove none can be reached
     */
    long toTargets(int v) {
        int[] block = columns.block(v >>> LandmarkColumns.SHIFT);
        int i = (v & LandmarkColumns.MASK) << 1;
        long best = UNREACHABLE_MS;
        for (int e = 0; e < fromT.length; e++) {
            best = Math.min(best, toTarget(block, i, fromT[e], toT[e]));
        }
        return best;
    }

    private long toTarget(int[] block, int i, int[] ft, int[] tt) {
        long h = 0;
        for (int a = 0; a < offset.length; a++) {
            // d(v, t) >= d(L, t) - d(L, v) and >= d(v, L) - d(t, L)
            int fv = block[columnOffset[a] + i];
            int tv = block[columnOffset[a] + i + 1];
            if (fv != UNREACHABLE) {
                if (ft[a] == UNREACHABLE) {
                    return UNREACHABLE_MS;      // L reaches v but not t: v cannot reach t
                }
                h = Math.max(h, (long) ft[a] - fv);
            }
            if (tt[a] != UNREACHABLE) {
                if (tv == UNREACHABLE) {
                    return UNREACHABLE_MS;      // t reaches L but v does not: v cannot reach t
                }
                h = Math.max(h, (long) tv - tt[a]);
            }
        }
        return h;
    }

    /**
     * @return a lower bound, milliseconds, of the cost from the nearest source to the node;
     * {@link #UNREACHABLE_MS} where the landmarks prove no source reaches it
     */
    long fromSources(int v) {
        int[] block = columns.block(v >>> LandmarkColumns.SHIFT);
        int i = (v & LandmarkColumns.MASK) << 1;
        long best = UNREACHABLE_MS;
        for (int e = 0; e < fromS.length; e++) {
            best = Math.min(best, fromSource(block, i, fromS[e], toS[e]));
        }
        return best;
    }

    private long fromSource(int[] block, int i, int[] fs, int[] ts) {
        long h = 0;
        for (int a = 0; a < offset.length; a++) {
            // d(s, v) >= d(L, v) - d(L, s) and >= d(s, L) - d(v, L)
            int fv = block[columnOffset[a] + i];
            int tv = block[columnOffset[a] + i + 1];
            if (fs[a] != UNREACHABLE) {
                if (fv == UNREACHABLE) {
                    return UNREACHABLE_MS;      // L reaches s but not v: s cannot reach v
                }
                h = Math.max(h, (long) fv - fs[a]);
            }
            if (tv != UNREACHABLE) {
                if (ts[a] == UNREACHABLE) {
                    return UNREACHABLE_MS;      // v reaches L but s does not: s cannot reach v
                }
                h = Math.max(h, (long) ts[a] - tv);
            }
        }
        return h;
    }

    /**
     * @return the bound to the nearest target counting only the terms whose distances are finite, milliseconds:
     * never a proof of unreachability, so finite everywhere; with {@link #finiteFromSources} it makes the average
     * potential of bidirectional search
     */
    long finiteToTargets(int v) {
        int[] block = columns.block(v >>> LandmarkColumns.SHIFT);
        int i = (v & LandmarkColumns.MASK) << 1;
        long ht = Long.MAX_VALUE;
        for (int e = 0; e < fromT.length; e++) {
            ht = Math.min(ht, finiteToTarget(block, i, fromT[e], toT[e]));
        }
        return ht;
    }

    /** @return the mirror of {@link #finiteToTargets}: the finite bound from the nearest source, milliseconds */
    long finiteFromSources(int v) {
        int[] block = columns.block(v >>> LandmarkColumns.SHIFT);
        int i = (v & LandmarkColumns.MASK) << 1;
        long hs = Long.MAX_VALUE;
        for (int e = 0; e < fromS.length; e++) {
            hs = Math.min(hs, finiteFromSource(block, i, fromS[e], toS[e]));
        }
        return hs;
    }

    private long finiteToTarget(int[] block, int i, int[] ft, int[] tt) {
        long h = 0;
        for (int a = 0; a < offset.length; a++) {
            int fv = block[columnOffset[a] + i];
            int tv = block[columnOffset[a] + i + 1];
            if (fv != UNREACHABLE && ft[a] != UNREACHABLE) {
                h = Math.max(h, (long) ft[a] - fv);
            }
            if (tt[a] != UNREACHABLE && tv != UNREACHABLE) {
                h = Math.max(h, (long) tv - tt[a]);
            }
        }
        return h;
    }

    private long finiteFromSource(int[] block, int i, int[] fs, int[] ts) {
        long h = 0;
        for (int a = 0; a < offset.length; a++) {
            int fv = block[columnOffset[a] + i];
            int tv = block[columnOffset[a] + i + 1];
            if (fs[a] != UNREACHABLE && fv != UNREACHABLE) {
                h = Math.max(h, (long) fv - fs[a]);
            }
            if (tv != UNREACHABLE && ts[a] != UNREACHABLE) {
                h = Math.max(h, (long) ts[a] - tv);
            }
        }
        return h;
    }
}
