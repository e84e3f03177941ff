package org.robustroute.graph.routing;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Progress;
import org.robustroute.graph.util.TaskFailures;

/**
 * The landmark preparation: chooses the landmarks of a graph and computes their distances on the lower-bound metric
 * ({@link Landmarks} holds and uses them). Runs the one-to-all searches of {@link BoundGraph} on up to two threads.
 */
public final class LandmarkPreparation {
    /** Landmarks searched (both ways) before their distances are copied into the node-major array. */
    private static final int PER_ROUND = 4;

    private LandmarkPreparation() {
    }

    /**
     * Chooses landmarks and computes their distances on the metric.
     *
     * @param count    landmarks wanted (fewer when the graph has fewer sectors with nodes)
     * @param progress receives "landmark metric" (the bound graph and the choice) and "landmarks" progress; may
     *                 cancel
     */
    public static Landmarks compute(Graph g, LowerBoundSpeeds speeds, int count, Progress progress) {
        return compute(g, speeds, count, progress, GridBoundGraph.TILE_BITS);
    }

    /**
     * As {@link #compute(Graph, LowerBoundSpeeds, int, Progress)}; on a graph with an implicit terrain grid the
     * searches run over {@link GridBoundGraph} in tiles of {@code 2^tileBits} cells a side, -1: over
     * {@link BoundGraph} (the general layout, the reference the tests compare the grid's with).
     */
    static Landmarks compute(Graph g, LowerBoundSpeeds speeds, int count, Progress progress, int tileBits) {
        if (count < 1 || count > 64) {
            throw new IllegalArgumentException("landmark count must be 1..64, got " + count);
        }
        Progress p = progress == null ? Progress.NONE : progress;
        int n = g.nodeCount();
        int threads = Math.max(1, Math.min(2, Runtime.getRuntime().availableProcessors()));
        ExecutorService pool = Executors.newFixedThreadPool(threads, r -> {
            Thread t = new Thread(r, "landmarks");
            t.setDaemon(true);
            return t;
        });
        try {
            p.update("landmark metric", 0, 1);
            BoundSearch forward;
            BoundSearch backward;
            if (tileBits >= 0 && GridBoundGraph.fits(g, tileBits)) {
                GridBoundGraph[] both = GridBoundGraph.build(g, speeds, tileBits, pool, threads);
                forward = both[0];
                backward = both[1];
            } else {
                BoundGraph f = BoundGraph.forward(g, speeds);
                forward = f;
                backward = f.transpose();
            }
            int[] chosen = new int[0];
            if (n > 0) {
                int centre = centre(g, forward);
                Future<int[]> from = pool.submit(() -> forward.distancesFrom(centre));
                Future<int[]> to = pool.submit(() -> backward.distancesFrom(centre));
                chosen = choose(g, centre, from.get(), to.get(), count);
            }
            p.update("landmark metric", 1, 1);
            int k = chosen.length;
            int[] landmarks = chosen;
            int[] dist = new int[n * 2 * k];
            // a few landmarks' searches at a time, then their distances go into the node-major array together:
            // one search's alone would touch a cache line of it per node
            int searches = 2 * k;
            int done = 0;
            for (int l0 = 0; l0 < k; l0 += PER_ROUND) {
                int l1 = Math.min(k, l0 + PER_ROUND);
                List<Future<int[]>> round = new ArrayList<>();
                for (int l = l0; l < l1; l++) {
                    int origin = landmarks[l];
                    round.add(pool.submit(() -> forward.distancesFrom(origin)));
                    round.add(pool.submit(() -> backward.distancesFrom(origin)));
                }
                int[][] d = new int[round.size()][];
                for (int i = 0; i < d.length; i++) {
                    p.checkCancelled();
                    d[i] = round.get(i).get();
                    p.update("landmarks", ++done, searches);
                }
                int first = 2 * l0;
                List<Future<?>> copies = new ArrayList<>();
                for (int t = 0; t < threads; t++) {
                    int from = (int) ((long) n * t / threads);
                    int to = (int) ((long) n * (t + 1) / threads);
                    copies.add(pool.submit(() -> interleave(d, dist, first, 2 * k, from, to)));
                }
                for (Future<?> c : copies) {
                    c.get();
                }
            }
            return new Landmarks(chosen, dist, speeds);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new Progress.CancelledException();
        } catch (ExecutionException e) {
            throw TaskFailures.unwrap(e);
        } finally {
            pool.shutdownNow();
        }
    }

    /** Writes {@code d[i][v]} to {@code dist[v * stride + first + i]} for the nodes {@code from .. to - 1}. */
    private static void interleave(int[][] d, int[] dist, int first, int stride, int from, int to) {
        int m = d.length;
        for (int v = from; v < to; v++) {
            int base = v * stride + first;
            for (int i = 0; i < m; i++) {
                dist[base + i] = d[i][v];
            }
        }
    }

    /** @return the node nearest the box centre among those with an edge leaving them */
    private static int centre(Graph g, BoundSearch forward) {
        double cLat = (g.bounds().minLat() + g.bounds().maxLat()) / 2;
        double cLon = (g.bounds().minLon() + g.bounds().maxLon()) / 2;
        double cos = Math.cos(Math.toRadians(cLat));
        int centre = 0;
        double best = Double.POSITIVE_INFINITY;
        for (int v = 0, n = g.nodeCount(); v < n; v++) {
            if (!g.isNode(v) || !forward.hasEdges(v)) {
                continue;
            }
            double dy = g.lat(v) - cLat;
            double dx = (g.lon(v) - cLon) * cos;
            double d = dx * dx + dy * dy;
            if (d < best) {
                best = d;
                centre = v;
            }
        }
        return centre;
    }

    /**
     * One landmark per angular sector around the centre: the node farthest from it there and back in the metric
     * ({@code from} and {@code to} its distances, milliseconds), among those it reaches both ways. Sectors without
     * such nodes are skipped.
     */
    private static int[] choose(Graph g, int centre, int[] from, int[] to, int count) {
        double cLat = (g.bounds().minLat() + g.bounds().maxLat()) / 2;
        double cLon = (g.bounds().minLon() + g.bounds().maxLon()) / 2;
        double cos = Math.cos(Math.toRadians(cLat));
        int[] pick = new int[count];
        long[] far = new long[count];
        Arrays.fill(pick, -1);
        for (int v = 0, n = g.nodeCount(); v < n; v++) {
            if (!g.isNode(v) || from[v] == Landmarks.UNREACHABLE || to[v] == Landmarks.UNREACHABLE) {
                continue;
            }
            double a = Math.atan2(g.lat(v) - cLat, (g.lon(v) - cLon) * cos);
            int s = (int) Math.floor((a + Math.PI) / (2 * Math.PI) * count);
            s = Math.min(count - 1, Math.max(0, s));
            long d = (long) from[v] + to[v];
            if (pick[s] < 0 || d > far[s]) {
                pick[s] = v;
                far[s] = d;
            }
        }
        return Arrays.stream(pick).filter(v -> v >= 0).toArray();
    }
}
