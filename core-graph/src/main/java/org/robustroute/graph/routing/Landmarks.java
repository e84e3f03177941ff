package org.robustroute.graph.routing;

import java.nio.IntBuffer;
import java.util.Collections;
import java.util.Map;
import java.util.WeakHashMap;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.Future;
import org.robustroute.graph.DataException;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Progress;
import org.robustroute.graph.Weighting;

/**
 * Landmark distances for goal-directed exact search (ALT: A*, landmarks and the triangle inequality; Goldberg and
 * Harrelson 2005). For a few landmark nodes L the lower-bound metric's distances d(L, v) and d(v, L) to and from
 * every node are kept in whole milliseconds; then {@code d(v, t) >= max(d(L, t) - d(L, v), d(v, L) - d(t, L))}.
 * <p>
 * The metric is {@link LowerBoundSpeeds}: computed once at preprocessing, it holds for every weighting whose
 * edges are never cheaper than it, whatever the vehicle, weather or threats; {@link #admits} checks that for a
 * weighting once (cached), and the search falls back to the geodesic bound when it does not hold. Distances are
 * integers and each edge's bound keeps a millisecond of slack, so the heuristic is consistent exactly and the
 * search is exact. Landmarks are chosen on the graph's rim, one per angular sector around a central node
 * (the "planar" selection of the paper), among the nodes that node reaches.
 * <p>
 * Immutable and thread-safe.
 */
public final class Landmarks {
    /** Distance of a node the landmark does not reach (or that does not reach it). */
    public static final int UNREACHABLE = Integer.MAX_VALUE;

    private final int count;
    private final int[] nodes;
    /** Node-major: {@code [(v * count + l) * 2]} = d(L_l, v), {@code + 1} = d(v, L_l), milliseconds. */
    private final IntBuffer dist;
    /** The background check of distances mapped from a graph file; null when they are known intact. */
    private final Future<?> check;
    private final LowerBoundSpeeds speeds;
    private final int nodeCount;
    private final Map<Weighting, Boolean> admitted = Collections.synchronizedMap(new WeakHashMap<>());

    /**
     * @param nodes  the landmark node ids
     * @param dist   node-major distances as described in the class comment, milliseconds
     * @param speeds the metric they were computed on
     */
    public Landmarks(int[] nodes, int[] dist, LowerBoundSpeeds speeds) {
        this(nodes, IntBuffer.wrap(dist), speeds, null);
    }

    /**
     * Landmarks over distances that need not be on the heap: a graph file's section mapped into memory, whose pages
     * are read only where a search looks.
     *
     * @param dist  node-major distances as described in the class comment, milliseconds, from position 0
     * @param check verifies the distances (checksum, ranges) in the background and fails with a
     *              {@link DataException} when they are damaged; null when they are known intact
     */
    public Landmarks(int[] nodes, IntBuffer dist, LowerBoundSpeeds speeds, Future<?> check) {
        this.count = nodes.length;
        this.nodes = nodes.clone();
        this.dist = dist;
        this.speeds = speeds;
        this.check = check;
        if (count == 0 || dist.capacity() % (2 * count) != 0) {
            throw new IllegalArgumentException("landmark distances: " + dist.capacity() + " values for " + count
                    + " landmarks");
        }
        this.nodeCount = dist.capacity() / (2 * count);
    }

    /**
     * Chooses landmarks and computes their distances on the metric; see {@link LandmarkPreparation#compute}.
     *
     * @param count    landmarks wanted (fewer when the graph has fewer sectors with nodes)
     * @param progress receives "landmarks" progress; may cancel
     */
    public static Landmarks compute(Graph g, LowerBoundSpeeds speeds, int count, Progress progress) {
        return LandmarkPreparation.compute(g, speeds, count, progress);
    }

    /** @return number of landmarks */
    public int count() {
        return count;
    }

    /** @return the landmark node ids */
    public int[] nodes() {
        return nodes.clone();
    }

    /** @return the node-major distances (see the class comment), a read-only view from position 0 */
    public IntBuffer distances() {
        return dist.asReadOnlyBuffer();
    }

    /** @return number of distance values, 2 per node and landmark */
    public int distanceCount() {
        return dist.capacity();
    }

    /**
     * Waits for the background check of distances mapped from a graph file (at once when there is none).
     *
     * @throws DataException when the check found them damaged, naming the file and what is wrong
     */
    public void awaitIntact() {
        if (check == null) {
            return;
        }
        try {
            check.get();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new Progress.CancelledException();
        } catch (ExecutionException e) {
            if (e.getCause() instanceof DataException d) {
                throw new DataException(d.getMessage(), d);
            }
            throw new IllegalStateException(e.getCause());
        }
    }

    /** @return the metric the distances were computed on */
    public LowerBoundSpeeds speeds() {
        return speeds;
    }

    /** @return number of nodes the distances cover */
    public int nodeCount() {
        return nodeCount;
    }

    /**
     * @return true when no edge of the weighting's graph is cheaper under the weighting than its lower bound (with
     * the millisecond of slack), so the landmark heuristic is consistent for it; worked out once per weighting
     */
    public boolean admits(Weighting w) {
        // a search may use the distances only once they are known intact
        awaitIntact();
        Boolean cached = admitted.get(w);
        if (cached != null) {
            return cached;
        }
        Graph g = w.graph();
        boolean ok = g.nodeCount() == nodeCount;
        for (int e = 0, m = g.edgeCount(); ok && e < m; e++) {
            if (!g.isEdge(e)) {
                continue;
            }
            int b = speeds.boundMs(g, e);
            ok = b == 0 || w.weight(e) * 1000 >= b + 1;
        }
        admitted.put(w, ok);
        return ok;
    }

    /**
     * @return a consistent lower bound, seconds, of the cost from a node to the nearest of the targets under any
     * weighting this admits; +Infinity where the metric shows no target can be reached
     */
    public Heuristic toTargets(int[] targets) {
        int k = count;
        int[][] fromT = new int[targets.length][k];
        int[][] toT = new int[targets.length][k];
        for (int i = 0; i < targets.length; i++) {
            for (int l = 0; l < k; l++) {
                fromT[i][l] = dist.get((targets[i] * k + l) * 2);
                toT[i][l] = dist.get((targets[i] * k + l) * 2 + 1);
            }
        }
        return v -> {
            long bestMs = Long.MAX_VALUE;
            int base = v * k * 2;
            for (int i = 0; i < fromT.length; i++) {
                long h = bound(base, fromT[i], toT[i]);
                bestMs = Math.min(bestMs, h);
            }
            return bestMs == Long.MAX_VALUE ? Double.POSITIVE_INFINITY : bestMs * 0.001;
        };
    }

    /**
     * @return a consistent lower bound, seconds, of the cost from the nearest of the sources to a node; the
     * mirror of {@link #toTargets}
     */
    public Heuristic fromSources(int[] sources) {
        int k = count;
        int[][] fromS = new int[sources.length][k];
        int[][] toS = new int[sources.length][k];
        for (int i = 0; i < sources.length; i++) {
            for (int l = 0; l < k; l++) {
                fromS[i][l] = dist.get((sources[i] * k + l) * 2);
                toS[i][l] = dist.get((sources[i] * k + l) * 2 + 1);
            }
        }
        return v -> {
            long bestMs = Long.MAX_VALUE;
            int base = v * k * 2;
            for (int i = 0; i < fromS.length; i++) {
                long h = 0;
                for (int l = 0; l < k && h != Long.MAX_VALUE; l++) {
                    // d(s, v) >= d(L, v) - d(L, s) and >= d(s, L) - d(v, L)
                    int fv = dist.get(base + 2 * l);
                    int tv = dist.get(base + 2 * l + 1);
                    int fs = fromS[i][l];
                    int ts = toS[i][l];
                    if (fs != UNREACHABLE) {
                        h = fv == UNREACHABLE ? Long.MAX_VALUE : Math.max(h, (long) fv - fs);
                    }
                    if (h != Long.MAX_VALUE && tv != UNREACHABLE) {
                        h = ts == UNREACHABLE ? Long.MAX_VALUE : Math.max(h, (long) ts - tv);
                    }
                }
                bestMs = Math.min(bestMs, h);
            }
            return bestMs == Long.MAX_VALUE ? Double.POSITIVE_INFINITY : bestMs * 0.001;
        };
    }

    /**
     * @return the average potential (h_t - h_s) / 2, seconds, of the landmark bounds to the targets and from the
     * sources, for bidirectional search: consistent for the forward and (negated) the backward search alike. Finite
     * everywhere: a bound that would prove a node unreachable counts as 0 here.
     */
    public Heuristic averagePotential(int[] sources, int[] targets) {
        int k = count;
        int[][] fromT = ends(targets, 0);
        int[][] toT = ends(targets, 1);
        int[][] fromS = ends(sources, 0);
        int[][] toS = ends(sources, 1);
        return v -> {
            int base = v * k * 2;
            long ht = Long.MAX_VALUE;
            for (int i = 0; i < targets.length; i++) {
                ht = Math.min(ht, finiteBound(base, fromT[i], toT[i]));
            }
            long hs = Long.MAX_VALUE;
            for (int i = 0; i < sources.length; i++) {
                long h = 0;
                for (int l = 0; l < k; l++) {
                    int fv = dist.get(base + 2 * l);
                    int tv = dist.get(base + 2 * l + 1);
                    if (fromS[i][l] != UNREACHABLE && fv != UNREACHABLE) {
                        h = Math.max(h, (long) fv - fromS[i][l]);
                    }
                    if (tv != UNREACHABLE && toS[i][l] != UNREACHABLE) {
                        h = Math.max(h, (long) toS[i][l] - tv);
                    }
                }
                hs = Math.min(hs, h);
            }
            return (ht - hs) * 0.0005;
        };
    }

    private int[][] ends(int[] nodes, int offset) {
        int[][] out = new int[nodes.length][count];
        for (int i = 0; i < nodes.length; i++) {
            for (int l = 0; l < count; l++) {
                out[i][l] = dist.get((nodes[i] * count + l) * 2 + offset);
            }
        }
        return out;
    }

    /** @return the landmark bound to one target without the unreachability proof: the max of finite differences */
    private long finiteBound(int base, int[] fromT, int[] toT) {
        long h = 0;
        for (int l = 0; l < count; l++) {
            int fv = dist.get(base + 2 * l);
            int tv = dist.get(base + 2 * l + 1);
            if (fv != UNREACHABLE && fromT[l] != UNREACHABLE) {
                h = Math.max(h, (long) fromT[l] - fv);
            }
            if (toT[l] != UNREACHABLE && tv != UNREACHABLE) {
                h = Math.max(h, (long) tv - toT[l]);
            }
        }
        return h;
    }

    /** @return max over the landmarks of the bound from node {@code base / 2k} to one target; MAX_VALUE if none */
    private long bound(int base, int[] fromT, int[] toT) {
        long h = 0;
        for (int l = 0; l < count; l++) {
            // d(v, t) >= d(L, t) - d(L, v) and >= d(v, L) - d(t, L)
            int fv = dist.get(base + 2 * l);
            int tv = dist.get(base + 2 * l + 1);
            if (fv != UNREACHABLE) {
                if (fromT[l] == UNREACHABLE) {
                    return Long.MAX_VALUE;      // L reaches v but not t: v cannot reach t
                }
                h = Math.max(h, (long) fromT[l] - fv);
            }
            if (toT[l] != UNREACHABLE) {
                if (tv == UNREACHABLE) {
                    return Long.MAX_VALUE;      // t reaches L but v does not: v cannot reach t
                }
                h = Math.max(h, (long) tv - toT[l]);
            }
        }
        return h;
    }
}
