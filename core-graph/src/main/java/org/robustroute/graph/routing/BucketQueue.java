package org.robustroute.graph.routing;

import java.util.Arrays;

/**
 * A monotone bucket queue of (key, value) pairs with non-negative int keys (Dial 1969) for a label-correcting
 * search: pairs come out in the order of {@code key >>> shift}, those of one bucket last pushed first. The buckets
 * of the next {@code 2^windowBits} values of {@code key >>> shift} are a ring, so a push and a pop are an append
 * and a removal at an array's end; the rare keys beyond the ring (an edge longer than the window) wait in an
 * exactly ordered {@link MinHeap} until the ring reaches them. No key pushed may lie in a bucket before the one
 * last popped from. Like {@link MinHeap} there is no decrease-key: stale pairs are skipped by the caller.
 * <p>
 * A pair is packed into one long, the key in the high half, so a bucket is one array.
 */
final class BucketQueue {
    private final int shift;
    private final int mask;
    private final long[][] buckets;
    private final int[] sizes;
    private final MinHeap overflow = new MinHeap();
    /** {@code key >>> shift} of the bucket last popped from. */
    private int current;
    private int inRing;

    /**
     * @param shift      low key bits the order ignores, 0 .. 31
     * @param windowBits log2 of the buckets in the ring, 0 .. 16
     */
    BucketQueue(int shift, int windowBits) {
        if (shift < 0 || shift > 31 || windowBits < 0 || windowBits > 16) {
            throw new IllegalArgumentException("bucket queue shift must be 0..31 and window 0..16 bits, got " + shift
                    + " and " + windowBits);
        }
        this.shift = shift;
        this.mask = (1 << windowBits) - 1;
        this.buckets = new long[mask + 1][];
        this.sizes = new int[mask + 1];
    }

    /** Adds a pair; its key is at least 0 and not in a bucket before the one last popped from. */
    void push(int key, int value) {
        int c = key >>> shift;
        if (key < 0 || c < current) {
            throw new IllegalArgumentException("bucket queue key " + key + " is before the bucket last popped from, "
                    + ((long) current << shift) + " on");
        }
        if (c - current <= mask) {
            append(c & mask, pack(key, value));
            inRing++;
        } else {
            overflow.push(key, value);
        }
    }

    /** Removes a pair of the first non-empty bucket and returns it packed ({@link #key}, {@link #value}). */
    long pop() {
        if (inRing == 0) {
            if (overflow.isEmpty()) {
                throw new IllegalStateException("bucket queue is empty");
            }
            current = (int) overflow.peekKey() >>> shift;
            pull();
        }
        while (sizes[current & mask] == 0) {
            current++;
            pull();
        }
        inRing--;
        int b = current & mask;
        return buckets[b][--sizes[b]];
    }

    /** @return true when no pair is left */
    boolean isEmpty() {
        return inRing == 0 && overflow.isEmpty();
    }

    /** @return the key of a packed pair from {@link #pop} */
    static int key(long pair) {
        return (int) (pair >>> 32);
    }

    /** @return the value of a packed pair from {@link #pop} */
    static int value(long pair) {
        return (int) pair;
    }

    private static long pack(int key, int value) {
        return ((long) key << 32) | (value & 0xffffffffL);
    }

    /** Moves the waiting pairs that the ring now covers into it. */
    private void pull() {
        while (!overflow.isEmpty() && ((int) overflow.peekKey() >>> shift) - current <= mask) {
            int key = (int) overflow.peekKey();
            int value = overflow.pop();
            append((key >>> shift) & mask, pack(key, value));
            inRing++;
        }
    }

    private void append(int b, long pair) {
        long[] a = buckets[b];
        int s = sizes[b];
        if (a == null) {
            a = new long[64];
            buckets[b] = a;
        } else if (s == a.length) {
            a = Arrays.copyOf(a, s * 2);
            buckets[b] = a;
        }
        a[s] = pair;
        sizes[b] = s + 1;
    }
}
