package org.robustroute.graph;

/**
 * Finds the explicit edges (links to roads) of terrain grid cells: they follow the explicit nodes' rows of a
 * {@link Graph}'s edge and in-edge arrays, sorted by cell, and are found by binary search.
 */
final class CellLinks {
    private CellLinks() {
    }

    /** @return the first index of {@code source[from..to)} (sorted) holding at least {@code node} */
    static int firstFrom(int[] source, int from, int to, int node) {
        int lo = from;
        int hi = to;
        while (lo < hi) {
            int mid = (lo + hi) >>> 1;
            if (source[mid] < node) {
                lo = mid + 1;
            } else {
                hi = mid;
            }
        }
        return lo;
    }

    /** @return the first index of {@code inEdges[from..)} (sorted by target) whose edge ends at or after node */
    static int firstInto(int[] inEdges, int[] target, int from, int node) {
        int lo = from;
        int hi = inEdges.length;
        while (lo < hi) {
            int mid = (lo + hi) >>> 1;
            if (target[inEdges[mid]] < node) {
                lo = mid + 1;
            } else {
                hi = mid;
            }
        }
        return lo;
    }

    /** @return the longest run of equal values of {@code ids[from..to)}, mapped through {@code via} if given */
    static int longestRun(int[] ids, int from, int to, int[] via) {
        int most = 0;
        for (int i = from; i < to; ) {
            int v = via == null ? ids[i] : via[ids[i]];
            int k = i;
            while (k < to && (via == null ? ids[k] : via[ids[k]]) == v) {
                k++;
            }
            most = Math.max(most, k - i);
            i = k;
        }
        return most;
    }
}
