package org.robustroute.graph;

/**
 * Strongly connected components of a graph's directed edges (Tarjan's algorithm, iterative: road graphs of a
 * country have millions of nodes, far too deep for recursion). Components are numbered in the order Tarjan
 * completes them.
 */
public final class StronglyConnectedComponents {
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
        int[] nextEdge = new int[n];
        boolean[] onStack = new boolean[n];
        int[] stack = new int[n];
        int[] call = new int[n];
        java.util.Arrays.fill(index, -1);
        int sp = 0;
        int counter = 0;
        org.robustroute.graph.util.IntList sizes = new org.robustroute.graph.util.IntList();
        for (int root = 0; root < n; root++) {
            if (index[root] >= 0) {
                continue;
            }
            int cp = 0;
            index[root] = low[root] = counter++;
            stack[sp++] = root;
            onStack[root] = true;
            nextEdge[root] = g.edgesFrom(root);
            call[cp++] = root;
            while (cp > 0) {
                int v = call[cp - 1];
                if (nextEdge[v] < g.edgesFromEnd(v)) {
                    int edge = nextEdge[v]++;
                    if (!edgeUsable.test(edge)) {
                        continue;
                    }
                    int w = g.target(edge);
                    if (index[w] < 0) {
                        index[w] = low[w] = counter++;
                        stack[sp++] = w;
                        onStack[w] = true;
                        nextEdge[w] = g.edgesFrom(w);
                        call[cp++] = w;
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

    /** @return number of components */
    public int count() {
        return size.length;
    }

    /** @return the component id of the node */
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
            keep[i] = component[i] == best;
        }
        return keep;
    }
}
