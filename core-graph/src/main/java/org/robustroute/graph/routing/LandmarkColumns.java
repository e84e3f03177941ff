package org.robustroute.graph.routing;

import java.nio.IntBuffer;
import java.util.concurrent.atomic.AtomicLong;
import java.util.concurrent.atomic.AtomicReferenceArray;

/**
 * A landmark-major copy of the landmark distances, on the heap, filled on demand in blocks of {@value #BLOCK}
 * consecutive node ids. The distances are stored node-major (all landmarks of a node together, 256 bytes a node
 * with 32 landmarks) and are usually mapped from the graph file, so a search that reads a few landmarks per node
 * touches a new cache line and, over a large area, a new page for every node it reaches. In a block of the copy
 * each landmark's distances of the block's nodes lie together, so neighbouring cells share cache lines, and the
 * first search that reaches a node copies its block in one sequential read of the node-major records. Only the
 * blocks that searches reach are copied: at most the size of the distances (8 bytes per node and landmark).
 * <p>
 * Thread-safe: a block is published whole; two threads that copy the same block at once copy the same values.
 */
final class LandmarkColumns {
    /** Node ids per block, a power of two. */
    static final int SHIFT = 7;
    static final int BLOCK = 1 << SHIFT;
    static final int MASK = BLOCK - 1;

    private final IntBuffer dist;
    private final int count;
    private final int nodeCount;
    /**
     * Per block of node ids: d(L_l, v) at {@code l * 2 * BLOCK + 2 * (v & MASK)}, d(v, L_l) one after; null: not
     * copied yet.
     */
    private final AtomicReferenceArray<int[]> blocks;
    private final AtomicLong copied = new AtomicLong();

    /**
     * @param dist      node-major distances, {@code [(v * count + l) * 2]} = d(L_l, v), {@code + 1} = d(v, L_l)
     * @param count     landmarks
     * @param nodeCount nodes the distances cover
     */
    LandmarkColumns(IntBuffer dist, int count, int nodeCount) {
        this.dist = dist;
        this.count = count;
        this.nodeCount = nodeCount;
        this.blocks = new AtomicReferenceArray<>((nodeCount + MASK) >>> SHIFT);
    }

    /** @return the offset of a landmark's distances in a block */
    static int offset(int landmark) {
        return landmark * 2 * BLOCK;
    }

    /**
     * @param block node id >>> {@link #SHIFT}
     * @return the block: for node {@code v} of it and landmark {@code l}, d(L, v) at
     * {@code offset(l) + 2 * (v & MASK)} and d(v, L) one after
     */
    int[] block(int block) {
        int[] b = blocks.get(block);
        return b != null ? b : fill(block);
    }

    private int[] fill(int block) {
        int[] b = new int[2 * count * BLOCK];
        int first = block << SHIFT;
        int end = Math.min(nodeCount, first + BLOCK);
        for (int v = first, i = 0; v < end; v++, i += 2) {
            int at = v * count * 2;
            for (int l = 0, o = i; l < count; l++, o += 2 * BLOCK) {
                b[o] = dist.get(at++);
                b[o + 1] = dist.get(at++);
            }
        }
        if (blocks.compareAndSet(block, null, b)) {
            copied.addAndGet(4L * b.length);
            return b;
        }
        return blocks.get(block);
    }

    /** @return bytes of the blocks copied so far */
    long copiedBytes() {
        return copied.get();
    }
}
