package org.robustroute.graph;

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
    public static StronglyConnectedComponents of(Graph g, java.util.function.IntPredicate edgeUsable) {
        int n = g.nodeCount();
        int[] index = new int[n];
        int[] low = new int[n];
        int[] comp = new int[n];
        boolean[] onStack = new boolean[n];
        int[] stack = new int[n];
        // the depth-first call stack: per frame its node and the position in the node's out-edge list to go on from;
        // the list of the frame on top is kept in list (listed again on returning to a frame: twice per tree edge)
        int[] call = new int[n];
        int[] nextPos = new int[n];
        int[] list = new int[g.maxDegree()];
        java.util.Arrays.fill(index, -1);
        java.util.Arrays.fill(comp, NOT_A_NODE);
        int sp = 0;
        int counter = 0;
        org.robustroute.graph.util.IntList sizes = new org.robustroute.graph.util.IntList();
        int listed = -1;
        int listLength = 0;
        for (int root = 0; root < n; root++) {
            if (index[root] >= 0 || !g.isNode(root)) {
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
                    listLength = g.outEdges(v, list);
                    listed = v;
                }
                if (nextPos[cp - 1] < listLength) {
                    int edge = list[nextPos[cp - 1]++];
                    if (!edgeUsable.test(edge)) {
                        continue;
                    }
                    int w = g.target(edge);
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
        return new StronglyConnectedComponents(comp, sizes.toArray());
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
