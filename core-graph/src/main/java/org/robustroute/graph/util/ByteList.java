package org.robustroute.graph.util;

import java.util.Arrays;

/** A growable array of {@code byte} without boxing. */
public final class ByteList {
    private byte[] data;
    private int size;

    public ByteList() {
        this(16);
    }

    /** @param capacity initial capacity */
    public ByteList(int capacity) {
        data = new byte[Math.max(1, capacity)];
    }

    /** Appends a value. */
    public void add(byte v) {
        if (size == data.length) {
            data = Arrays.copyOf(data, Math.max(16, data.length + (data.length >> 1)));
        }
        data[size++] = v;
    }

    /** @return the value at the index */
    public byte get(int i) {
        if (i >= size) {
            throw new IndexOutOfBoundsException(i + " >= " + size);
        }
        return data[i];
    }

    /** Replaces the value at the index. */
    public void set(int i, byte v) {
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
    public byte[] toArray() {
        return Arrays.copyOf(data, size);
    }
}
