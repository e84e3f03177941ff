package org.robustroute.graph.alt;

import java.util.Arrays;

/** A set of longs with open addressing (no boxing), for corridor cells. Long.MIN_VALUE cannot be stored. */
final class LongHashSet {
    private static final long EMPTY = Long.MIN_VALUE;
    private long[] keys = new long[64];
    private int size;

    LongHashSet() {
        Arrays.fill(keys, EMPTY);
    }

    void add(long key) {
        if (2 * (size + 1) > keys.length) {
            grow();
        }
        int mask = keys.length - 1;
        int i = hash(key) & mask;
        while (keys[i] != EMPTY) {
            if (keys[i] == key) {
                return;
            }
            i = (i + 1) & mask;
        }
        keys[i] = key;
        size++;
    }

    boolean contains(long key) {
        int mask = keys.length - 1;
        int i = hash(key) & mask;
        while (keys[i] != EMPTY) {
            if (keys[i] == key) {
                return true;
            }
            i = (i + 1) & mask;
        }
        return false;
    }

    int size() {
        return size;
    }

    private void grow() {
        long[] old = keys;
        keys = new long[old.length * 2];
        Arrays.fill(keys, EMPTY);
        size = 0;
        for (long k : old) {
            if (k != EMPTY) {
                add(k);
            }
        }
    }

    private static int hash(long key) {
        long h = key * 0x9E3779B97F4A7C15L;
        return (int) (h ^ (h >>> 32));
    }
}
