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

/**
 * The landmark preparation: chooses the landmarks of a graph and computes their distances on the lower-bound metric
 * ({@link Landmarks} holds and uses them). Runs the one-to-all searches of {@link BoundGraph} on up to two threads.
 */
public final class LandmarkPreparation {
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
            BoundGraph forward = BoundGraph.forward(g, speeds);
            BoundGraph backward = forward.transpose();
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
            List<Future<?>> jobs = new ArrayList<>();
            for (int l = 0; l < k; l++) {
                for (int off = 0; off < 2; off++) {
                    int li = l;
                    int o = off;
                    jobs.add(pool.submit(() -> {
                        int[] d = (o == 0 ? forward : backward).distancesFrom(landmarks[li]);
                        for (int v = 0, i = li * 2 + o; v < n; v++, i += 2 * k) {
                            dist[i] = d[v];
                        }
                    }));
                }
            }
            for (int i = 0; i < jobs.size(); i++) {
                p.checkCancelled();
                jobs.get(i).get();
                p.update("landmarks", i + 1, jobs.size());
            }
            return new Landmarks(chosen, dist, speeds);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new Progress.CancelledException();
        } catch (ExecutionException e) {
            if (e.getCause() instanceof RuntimeException re) {
                throw re;
            }
            throw new IllegalStateException(e.getCause());
        } finally {
            pool.shutdownNow();
        }
    }

    /** @return the node nearest the box centre among those with an edge leaving them */
    private static int centre(Graph g, BoundGraph forward) {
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
