package org.robustroute.graph.util;

import java.util.Arrays;

/** A growable array of {@code double} without boxing. */
public final class DoubleList {
    private double[] data;
    private int size;

    public DoubleList() {
        this(16);
    }

    /** @param capacity initial capacity */
    public DoubleList(int capacity) {
        data = new double[Math.max(1, capacity)];
    }

    /** Appends a value. */
    public void add(double v) {
        if (size == data.length) {
            data = Arrays.copyOf(data, Math.max(16, data.length + (data.length >> 1)));
        }
        data[size++] = v;
    }

    /** @return the value at the index */
    public double get(int i) {
        if (i >= size) {
            throw new IndexOutOfBoundsException(i + " >= " + size);
        }
        return data[i];
    }

    /** Replaces the value at the index. */
    public void set(int i, double v) {
        if (i >= size) {
            throw new IndexOutOfBoundsException(i + " >= " + size);
        }
        data[i] = v;
    }

    /** @return number of values */
    public int size() {
        return size;
    }

    /** Removes every value, keeping the capacity. */
    public void clear() {
        size = 0;
    }

    /** @return a copy of the values, exactly {@link #size()} long */
    public double[] toArray() {
        return Arrays.copyOf(data, size);
    }
}
