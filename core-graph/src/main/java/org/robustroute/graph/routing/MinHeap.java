package org.robustroute.graph.routing;

import java.util.Arrays;

/**
 * A binary min-heap of (key, node) pairs without decrease-key: a node may be pushed again with a smaller key and
 * the stale entry is skipped by the caller when popped (lazy deletion), which is faster than an indexed heap on
 * sparse road graphs.
 */
public final class MinHeap {
    private double[] keys = new double[64];
    private int[] values = new int[64];
    private int size;

    /** Adds a pair. */
    public void push(double key, int value) {
        if (size == keys.length) {
            keys = Arrays.copyOf(keys, size * 2);
            values = Arrays.copyOf(values, size * 2);
        }
        int i = size++;
        while (i > 0) {
            int parent = (i - 1) >>> 1;
            if (keys[parent] <= key) {
                break;
            }
            keys[i] = keys[parent];
            values[i] = values[parent];
            i = parent;
        }
        keys[i] = key;
        values[i] = value;
    }

    /** @return the smallest key; undefined when empty */
    public double peekKey() {
        return keys[0];
    }

    /** @return the value of the smallest key; undefined when empty */
    public int peekValue() {
        return values[0];
    }

    /** Removes the smallest pair and returns its value. */
    public int pop() {
        int top = values[0];
        size--;
        if (size > 0) {
            double key = keys[size];
            int value = values[size];
            int i = 0;
            int half = size >>> 1;
            while (i < half) {
                int child = 2 * i + 1;
                int right = child + 1;
                if (right < size && keys[right] < keys[child]) {
                    child = right;
                }
                if (key <= keys[child]) {
                    break;
                }
                keys[i] = keys[child];
                values[i] = values[child];
                i = child;
            }
            keys[i] = key;
            values[i] = value;
        }
        return top;
    }

    /** @return true when no pair is left */
    public boolean isEmpty() {
        return size == 0;
    }

    /** @return number of pairs, stale ones included */
    public int size() {
        return size;
    }

    /** Removes every pair. */
    public void clear() {
        size = 0;
    }
}
