package org.robustroute.graph;

import java.util.function.IntPredicate;
import java.util.function.IntUnaryOperator;
import org.robustroute.graph.util.IntList;

/**
 * Strongly connected components of a graph's directed edges (Tarjan's algorithm, iterative: road graphs of a
 * country have millions of nodes, far too deep for recursion). Components are numbered in the order Tarjan
 * completes them. Ids that are no node of the graph ({@link Graph#isNode}) belong to no component.
 */
public final class StronglyConnectedComponents {
    /**
     * The component of an id that is no node (an empty position of an implicit terrain grid): not a component id,
     * so never counted, never the largest and never in {@link #largestMask()}.
     */
    public static final int NOT_A_NODE = -1;

    private final int[] component;
    private final int[] size;

    private StronglyConnectedComponents(int[] component, int[] size) {
        this.component = component;
        this.size = size;
    }

    /** @return the components of the graph's edges (every edge counts, whatever its kind) */
    public static StronglyConnectedComponents of(Graph g) {
        return of(g, e -> true);
    }

    /** @return the components of the edges the filter accepts (for example those a vehicle may use) */
    public static StronglyConnectedComponents of(Graph g, IntPredicate edgeUsable) {
        int[] buf = new int[g.maxDegree()];
        int[] comp = new int[g.nodeCount()];
        int[] sizes = tarjan(g.nodeCount(), g::isNode, v -> g.outEdges(v, buf),
                i -> edgeUsable.test(buf[i]) ? g.target(buf[i]) : -1, comp);
        return new StronglyConnectedComponents(comp, sizes);
    }

    /**
     * The nodes of the largest component, as {@code of(g, edgeUsable).largestMask()} gives them, found without a
     * depth-first search over every grid cell where the graph has an implicit terrain grid: the cells joined by
     * grid edges usable both ways are strongly connected, so each such region is merged into one node first
     * (union-find over the grid's arrays) and the search runs over the regions, the explicit nodes and the
     * remaining edges. Contracting strongly connected sets keeps who reaches whom, so the components are the same;
     * only their numbering differs, so when two components tie for the largest this falls back to
     * {@link #of(Graph, IntPredicate)}, whose numbering breaks the tie.
     *
     * @return per node id, whether it belongs to the largest component
     */
    public static boolean[] largestMask(Graph g, IntPredicate edgeUsable) {
        TerrainCells tc = g.terrainCells();
        if (tc == null) {
            return of(g, edgeUsable).largestMask();
        }
        GridRegions regions = new GridRegions(g, edgeUsable);
        int[] comp = new int[regions.nodes()];
        int[] pos = new int[1];
        int[] scc = tarjan(regions.nodes(), v -> true, v -> {
            pos[0] = regions.first[v];
            return regions.first[v + 1] - pos[0];
        }, i -> regions.head[pos[0] + i], comp);
        // sizes in nodes of the graph: a region counts its cells
        long[] size = new long[scc.length];
        for (int v = 0; v < regions.nodes(); v++) {
            size[comp[v]] += regions.weight(v);
        }
        int best = -1;
        boolean tie = false;
        for (int c = 0; c < size.length; c++) {
            if (best < 0 || size[c] > size[best]) {
                best = c;
                tie = false;
            } else if (size[c] == size[best]) {
                tie = true;
            }
        }
        if (tie) {
            return of(g, edgeUsable).largestMask();
        }
        boolean[] keep = new boolean[g.nodeCount()];
        for (int n = 0; n < keep.length; n++) {
            keep[n] = best >= 0 && g.isNode(n) && comp[regions.nodeOf(n)] == best;
        }
        return keep;
    }

    /**
     * @return a cell of the graph's terrain grid that is a node with no edge in or out (walled in by impassable
     * ground or rejected edges), the lowest such, or -1 when there is none or no grid. Such a node is a component of
     * its own. Found from the grid's per-cell arrays; only cells without grid edges are asked for links.
     */
    public static int loneCell(Graph g) {
        TerrainCells tc = g.terrainCells();
        if (tc == null) {
            return -1;
        }
        int n = tc.cellCount();
        // cells some grid edge touches: every accepted forward edge joins its cell and its target, both ways
        long[] touched = new long[(n + 63) >>> 6];
        for (int c = 0; c < n; c++) {
            int bits = tc.accepted[c] & 0xFF;
            if (bits == 0) {
                continue;
            }
            touched[c >>> 6] |= 1L << c;
            for (int f = 0; f < tc.forward; f++) {
                if ((bits & 1 << f) != 0) {
                    int t = c + tc.delta[f];
                    touched[t >>> 6] |= 1L << t;
                }
            }
        }
        int[] buf = new int[g.maxDegree()];
        int first = g.explicitNodeCount();
        for (int w = 0; w < touched.length; w++) {
            // present but untouched cells of this word
            for (long bits = tc.present[w] & ~touched[w]; bits != 0; bits &= bits - 1) {
                int c = (w << 6) + Long.numberOfTrailingZeros(bits);
                if (g.outEdges(first + c, buf) == 0 && g.inEdges(first + c, buf) == 0) {
                    return first + c;
                }
            }
        }
        return -1;
    }

    /** Lists the out-arcs of a node and returns how many; {@code head} then knows where arc i leads. */
    private interface Arcs {
        int list(int v);
    }

    /**
     * Tarjan's algorithm over {@code n} ids, iterative. Per node v, {@code arcs.list(v)} lists its arcs (listed
     * again on returning to a frame: twice per tree arc); arc i of the node listed last leads to
     * {@code head.applyAsInt(i)}, or -1 when it is not usable.
     *
     * @param comp receives per id its component, numbered in the order they complete; {@link #NOT_A_NODE} for ids
     *             that are no node
     * @return the size of each component
     */
    private static int[] tarjan(int n, IntPredicate isNode, Arcs arcs, IntUnaryOperator head, int[] comp) {
        int[] index = new int[n];
        int[] low = new int[n];
        boolean[] onStack = new boolean[n];
        int[] stack = new int[n];
        // the depth-first call stack: per frame its node and the position in the node's arc list to go on from
        int[] call = new int[n];
        int[] nextPos = new int[n];
        java.util.Arrays.fill(index, -1);
        java.util.Arrays.fill(comp, NOT_A_NODE);
        int sp = 0;
        int counter = 0;
        IntList sizes = new IntList();
        int listed = -1;
        int listLength = 0;
        for (int root = 0; root < n; root++) {
            if (index[root] >= 0 || !isNode.test(root)) {
                continue;
            }
            int cp = 0;
            index[root] = low[root] = counter++;
            stack[sp++] = root;
            onStack[root] = true;
            call[cp] = root;
            nextPos[cp++] = 0;
            while (cp > 0) {
                int v = call[cp - 1];
                if (listed != v) {
                    listLength = arcs.list(v);
                    listed = v;
                }
                if (nextPos[cp - 1] < listLength) {
                    int w = head.applyAsInt(nextPos[cp - 1]++);
                    if (w < 0) {
                        continue;
                    }
                    if (index[w] < 0) {
                        index[w] = low[w] = counter++;
                        stack[sp++] = w;
                        onStack[w] = true;
                        call[cp] = w;
                        nextPos[cp++] = 0;
                    } else if (onStack[w] && index[w] < low[v]) {
                        low[v] = index[w];
                    }
                    continue;
                }
                cp--;
                if (low[v] == index[v]) {
                    int id = sizes.size();
                    int count = 0;
                    int w;
                    do {
                        w = stack[--sp];
                        onStack[w] = false;
                        comp[w] = id;
                        count++;
                    } while (w != v);
                    sizes.add(count);
                }
                if (cp > 0) {
                    int u = call[cp - 1];
                    if (low[v] < low[u]) {
                        low[u] = low[v];
                    }
                }
            }
        }
        return sizes.toArray();
    }

    /** @return number of components (ids that are no node form none) */
    public int count() {
        return size.length;
    }

    /** @return the component id of the node; {@link #NOT_A_NODE} for an id that is no node of the graph */
    public int component(int node) {
        return component[node];
    }

    /** @return number of nodes in the component */
    public int size(int componentId) {
        return size[componentId];
    }

    /** @return the id of the component with the most nodes (the lowest id among equals), -1 for no nodes */
    public int largest() {
        int best = -1;
        for (int c = 0; c < size.length; c++) {
            if (best < 0 || size[c] > size[best]) {
                best = c;
            }
        }
        return best;
    }

    /**
     * @return per node, whether it belongs to the largest component, as {@link GraphBuilder#from(Graph, boolean[])}
     *         takes it
     */
    public boolean[] largestMask() {
        int best = largest();
        boolean[] keep = new boolean[component.length];
        for (int i = 0; i < keep.length; i++) {
            keep[i] = best >= 0 && component[i] == best;
        }
        return keep;
    }
}
