package org.robustroute.robustness.sim;

import org.robustroute.graph.Graph;
import org.robustroute.graph.Progress;
import org.robustroute.graph.routing.MinHeap;
import org.robustroute.graph.routing.ShortestPathTree;
import org.robustroute.graph.util.IntList;

/**
 * The exact fast detour search: A* in the blocked graph whose heuristic is the open graph's distance to the
 * destination, h(x) = d(x, t), taken from one backward shortest-path tree per route, with an early exit.
 * <p>
 * <b>Heuristic.</b> A block only raises edge costs (to +Infinity), and the destination pieces' costs under a block
 * are at least their open costs, so h(x) = d(x,t) &lt;= d'(x,t) (admissible) and h(x) &lt;= w(x,y) + h(y)
 * &lt;= w'(x,y) + h(y) for every open edge (consistent): settled labels are final, as in Dijkstra.
 * <p>
 * <b>Early exit.</b> Call x <i>clean</i> when the backward tree's path from x to the destination uses no closed
 * edge and ends in a destination piece that is open under the block. Claim: when A* pops a clean node x with key
 * f(x) = g(x) + h(x), the blocked distance is D' = f(x).
 * <ul>
 * <li>D' &lt;= f(x): g(x) is the cost of a real path from a source to x in the blocked graph, and the tree path
 * from x is open and costs exactly h(x), so their concatenation is a feasible route of cost f(x).</li>
 * <li>D' &gt;= f(x): let Q be an optimal blocked route. The search also records, as in plain A*, the best
 * cost {@code best} of a settled target plus its piece, and stops when the smallest key reaches it. Had every node
 * of Q been settled, best = D' would be known and x could only be popped with f(x) &lt; best = D' &lt;= f(x), a
 * contradiction. So Q has a first unsettled node y whose predecessor on Q is settled with its final label, hence y
 * is in the heap with g(y) = d'(s,y) and key f(y) = d'(s,y) + h(y) &lt;= d'(s,y) + d'(y,t) = D'. A* pops the
 * smallest key, so f(x) &lt;= f(y) &lt;= D'.</li>
 * </ul>
 * Every node on the old route after the block, and almost every node around it, is clean, so the search stops as
 * soon as it has found its way round the closed edges: its work is the detour, not the whole graph.
 * <p>
 * <b>Cuts.</b> A block that cuts the destination off would make A* settle everything the start can reach. A
 * reachability search backwards from the destination pieces in the blocked graph runs in lockstep, one node per A*
 * step, until the two searches touch. If it runs dry first, the set of nodes that can still reach the destination
 * is complete and holds no node A* has reached, in particular no source: the block is a cut. When the destination's
 * side is the larger one, A* exhausts first and reports the cut itself.
 * <p>
 * Not thread-safe: one instance per thread, work arrays reused between searches with a version stamp.
 */
final class FastDetourSolver implements DetourSolver {
    private static final int CANCEL_CHECK_MASK = 4095;

    private final Graph graph;
    private final Progress progress;
    private final double[] dist;
    private final int[] parent;
    private final int[] reached;
    private final int[] settled;
    private final int[] cleanStamp;
    private final boolean[] clean;
    private final int[] backSeen;
    private final int[] backQueue;
    /** edge ids of the node being expanded; one buffer per direction, since the two searches interleave */
    private final int[] outBuf;
    private final int[] inBuf;
    private final MinHeap heap = new MinHeap();
    private final IntList chain = new IntList();
    private int version;
    private int lastSourceIndex;

    FastDetourSolver(Graph graph, Progress progress) {
        this.graph = graph;
        this.progress = progress;
        int n = graph.nodeCount();
        dist = new double[n];
        parent = new int[n];
        reached = new int[n];
        settled = new int[n];
        cleanStamp = new int[n];
        clean = new boolean[n];
        backSeen = new int[n];
        backQueue = new int[n];
        outBuf = new int[graph.maxDegree()];
        inBuf = new int[graph.maxDegree()];
    }

    @Override
    public Detour solve(RouteContext route, SearchEndpoints sources, SearchEndpoints targets,
                        BlockedWeighting blocked) {
        ShortestPathTree tree = route.backwardTree();
        nextVersion();
        heap.clear();
        for (int i = 0; i < sources.nodes().length; i++) {
            int n = sources.nodes()[i];
            double w = sources.costs()[i];
            double h = tree.weight(n);
            if (w < weightOf(n) && h < Double.POSITIVE_INFINITY) {
                label(n, w, -1 - i);
                heap.push(w + h, n);
            }
        }
        int settledCount = 0;
        int backHead = 0;
        int backTail = 0;
        boolean backDone = false;
        for (int i = 0; i < targets.nodes().length; i++) {
            int t = targets.nodes()[i];
            if (targets.costs()[i] < Double.POSITIVE_INFINITY && backSeen[t] != version) {
                backSeen[t] = version;
                backQueue[backTail++] = t;
                backDone |= reached[t] == version;
            }
        }
        // a destination piece reached directly; needed when a target's tree path is dirty but its own piece is open
        double best = Double.POSITIVE_INFINITY;
        int bestTarget = -1;
        while (!heap.isEmpty()) {
            if (heap.peekKey() >= best) {
                break;
            }
            if (!backDone) {
                // one step of a reachability search backwards from the destination in the blocked graph, in lockstep:
                // when the destination's side is a small pocket (a dead end behind the block) it runs dry long
                // before A* would have exhausted the start's side, and proves the cut
                if (backHead == backTail) {
                    return Detour.unreachable(settledCount);
                }
                int y = backQueue[backHead++];
                for (int i = 0, end = graph.inEdges(y, inBuf); i < end && !backDone; i++) {
                    int e = inBuf[i];
                    int v = graph.source(e);
                    if (backSeen[v] != version && blocked.weight(e) < Double.POSITIVE_INFINITY) {
                        backSeen[v] = version;
                        backQueue[backTail++] = v;
                        // the two searches touch: a way round exists, A* will find the best one
                        backDone = reached[v] == version;
                    }
                }
            }
            int x = heap.pop();
            if (settled[x] == version) {
                continue;
            }
            settled[x] = version;
            if ((++settledCount & CANCEL_CHECK_MASK) == 0) {
                progress.checkCancelled();
            }
            double gx = dist[x];
            for (int i = 0; i < targets.nodes().length; i++) {
                if (targets.nodes()[i] == x && gx + targets.costs()[i] < best) {
                    best = gx + targets.costs()[i];
                    bestTarget = i;
                }
            }
            if (isClean(x, tree, targets, blocked)) {
                return detourThrough(x, gx + tree.weight(x), tree, targets, settledCount);
            }
            for (int i = 0, end = graph.outEdges(x, outBuf); i < end; i++) {
                int e = outBuf[i];
                int y = graph.target(e);
                if (settled[y] == version) {
                    continue;
                }
                double w = blocked.weight(e);
                if (w == Double.POSITIVE_INFINITY) {
                    continue;
                }
                double gy = gx + w;
                double hy = tree.weight(y);
                if (gy < weightOf(y) && hy < Double.POSITIVE_INFINITY) {
                    label(y, gy, e);
                    heap.push(gy + hy, y);
                    backDone |= backSeen[y] == version;
                }
            }
        }
        if (bestTarget < 0) {
            return Detour.unreachable(settledCount);
        }
        int[] edges = edgesTo(targets.nodes()[bestTarget]);
        return new Detour(best, edges, lastSourceIndex, bestTarget, settledCount);
    }

    /** @return the A* tree's edges from a source to the settled node, in travel order; sets lastSourceIndex */
    private int[] edgesTo(int node) {
        IntList back = new IntList();
        int n = node;
        int p = parent[n];
        while (p >= 0) {
            back.add(p);
            n = graph.source(p);
            p = parent[n];
        }
        lastSourceIndex = -1 - p;
        int[] edges = new int[back.size()];
        for (int i = 0; i < edges.length; i++) {
            edges[i] = back.get(edges.length - 1 - i);
        }
        return edges;
    }

    private void nextVersion() {
        version++;
        if (version == Integer.MAX_VALUE) {
            java.util.Arrays.fill(reached, 0);
            java.util.Arrays.fill(settled, 0);
            java.util.Arrays.fill(cleanStamp, 0);
            java.util.Arrays.fill(backSeen, 0);
            version = 1;
        }
    }

    private double weightOf(int n) {
        return reached[n] == version ? dist[n] : Double.POSITIVE_INFINITY;
    }

    private void label(int n, double w, int parentEdge) {
        reached[n] = version;
        dist[n] = w;
        parent[n] = parentEdge;
    }

    /** Walks the tree path towards the destination until a known node, a closed edge or a root; memoised. */
    private boolean isClean(int x, ShortestPathTree tree, SearchEndpoints targets, BlockedWeighting blocked) {
        chain.clear();
        int cur = x;
        boolean value;
        while (true) {
            if (cleanStamp[cur] == version) {
                value = clean[cur];
                break;
            }
            chain.add(cur);
            int e = tree.parentEdge(cur);
            if (e < 0) {
                value = rootOpen(cur, tree, targets);
                break;
            }
            if (blocked.isClosed(e)) {
                value = false;
                break;
            }
            cur = graph.target(e);
        }
        for (int i = 0; i < chain.size(); i++) {
            int n = chain.get(i);
            cleanStamp[n] = version;
            clean[n] = value;
        }
        return value;
    }

    /** @return true when the root's destination piece costs under the block what it costs in the open graph */
    private static boolean rootOpen(int root, ShortestPathTree tree, SearchEndpoints targets) {
        double open = tree.weight(root);
        for (int i = 0; i < targets.nodes().length; i++) {
            if (targets.nodes()[i] == root && targets.costs()[i] <= open) {
                return true;
            }
        }
        return false;
    }

    private Detour detourThrough(int x, double cost, ShortestPathTree tree, SearchEndpoints targets,
                                 int settledCount) {
        int[] behind = edgesTo(x);
        int sourceIndex = lastSourceIndex;
        int[] ahead = tree.pathEdges(x);
        int[] edges = new int[behind.length + ahead.length];
        System.arraycopy(behind, 0, edges, 0, behind.length);
        System.arraycopy(ahead, 0, edges, behind.length, ahead.length);
        int root = ahead.length == 0 ? x : graph.target(ahead[ahead.length - 1]);
        int targetIndex = -1;
        double open = tree.weight(root);
        for (int i = 0; i < targets.nodes().length; i++) {
            if (targets.nodes()[i] == root && targets.costs()[i] <= open) {
                targetIndex = i;
                break;
            }
        }
        return new Detour(cost, edges, sourceIndex, targetIndex, settledCount);
    }
}
