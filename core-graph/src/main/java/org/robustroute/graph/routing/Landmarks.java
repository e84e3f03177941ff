package org.robustroute.graph.routing;

import java.nio.IntBuffer;
import java.util.Collections;
import java.util.Map;
import java.util.WeakHashMap;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.Future;
import org.robustroute.graph.DataException;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GridEdgeClasses;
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
    /** Most landmarks a graph may have. */
    public static final int MAX_COUNT = 64;

    private final int count;
    private final int[] nodes;
    /** Node-major: {@code [(v * count + l) * 2]} = d(L_l, v), {@code + 1} = d(v, L_l), milliseconds. */
    private final IntBuffer dist;
    /** The background check of distances mapped from a graph file; null when they are known intact. */
    private final Future<?> check;
    private final LowerBoundSpeeds speeds;
    private final int nodeCount;
    /** The landmark-major copy the searches read, filled as they go. */
    private final LandmarkColumns columns;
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
        this.columns = new LandmarkColumns(dist, count, nodeCount);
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
        boolean ok;
        if (g.nodeCount() != nodeCount) {
            ok = false;
        } else if (w.atLeast() != null && w.atLeast().graph() == g && admits(w.atLeast())) {
            // no edge is cheaper under w than under a weighting the bound holds for: road rules only close edges,
            // a time-and-risk trade-off only adds risk to the time
            ok = true;
        } else {
            int explicit = g.explicitEdgeCount();
            ok = edgesAdmitted(g, w, 0, explicit)
                    && (w.gridCostByClass() ? gridKindsAdmitted(g, w) : edgesAdmitted(g, w, explicit, g.edgeCount()));
        }
        admitted.put(w, ok);
        return ok;
    }

    /** @return true when no edge with an id from {@code from} to {@code to} - 1 is cheaper than its bound */
    private boolean edgesAdmitted(Graph g, Weighting w, int from, int to) {
        for (int e = from; e < to; e++) {
            if (g.isEdge(e) && !admitted(g, w, e)) {
                return false;
            }
        }
        return true;
    }

    /**
     * @return true when no terrain grid edge is cheaper than its bound, for a weighting whose grid edges cost the
     * same where they agree in length, land class and water flag: so does the bound, so one edge of each kind
     * ({@link GridEdgeClasses}) and its reverse stand for all (a few thousand instead of millions of edges)
     */
    private boolean gridKindsAdmitted(Graph g, Weighting w) {
        for (int e : GridEdgeClasses.representatives(g)) {
            if (!admitted(g, w, e) || !admitted(g, w, g.reverseEdge(e))) {
                return false;
            }
        }
        return true;
    }

    private boolean admitted(Graph g, Weighting w, int edge) {
        int b = speeds.boundMs(g, edge);
        return b == 0 || w.weight(edge) * 1000 >= b + 1;
    }

    /**
     * @return a consistent lower bound, seconds, of the cost from a node to the nearest of the targets under any
     * weighting this admits; +Infinity where the metric shows no target can be reached
     */
    public Heuristic toTargets(int[] targets) {
        LandmarkBounds b = LandmarkBounds.all(this, dist, new int[0], targets);
        return v -> seconds(b.toTargets(v));
    }

    /**
     * @return a consistent lower bound, seconds, of the cost from the nearest of the sources to a node; the
     * mirror of {@link #toTargets}
     */
    public Heuristic fromSources(int[] sources) {
        LandmarkBounds b = LandmarkBounds.all(this, dist, sources, new int[0]);
        return v -> seconds(b.fromSources(v));
    }

    /**
     * @return the average potential (h_t - h_s) / 2, seconds, of the landmark bounds to the targets and from the
     * sources, for bidirectional search: consistent for the forward and (negated) the backward search alike. Finite
     * everywhere: a bound that would prove a node unreachable counts as 0 here.
     */
    public Heuristic averagePotential(int[] sources, int[] targets) {
        LandmarkBounds b = LandmarkBounds.all(this, dist, sources, targets);
        return v -> (b.finiteToTargets(v) - b.finiteFromSources(v)) * 0.0005;
    }

    /**
     * @param active how many landmarks to evaluate: those that bound the cost from the sources to the targets
     *               best; all of them when there are no more
     * @return the bounds of one query on its active landmarks
     */
    LandmarkBounds activeBounds(int[] sources, int[] targets, int active) {
        return LandmarkBounds.active(this, dist, active, sources, targets);
    }

    /**
     * @return bytes of heap the searches' landmark-major copy of the distances takes so far: it grows with the area
     * they reach, up to {@code 4 * distanceCount()}
     */
    public long copiedBytes() {
        return columns.copiedBytes();
    }

    /** @return the landmark-major copy of the distances that the searches read */
    LandmarkColumns columns() {
        return columns;
    }

    private static double seconds(long ms) {
        return ms == LandmarkBounds.UNREACHABLE_MS ? Double.POSITIVE_INFINITY : ms * 0.001;
    }
}
