package org.robustroute.robustness.sim;

import java.util.Map;
import java.util.Random;
import org.robustroute.graph.EdgeAttributes;
import org.robustroute.graph.FastestWeighting;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphBuilder;
import org.robustroute.graph.NodeKind;
import org.robustroute.graph.RoadClass;
import org.robustroute.graph.RoadSpeeds;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.index.LocationIndex;
import org.robustroute.graph.routing.AlgorithmKind;
import org.robustroute.graph.routing.EdgePath;
import org.robustroute.graph.routing.Router;
import org.robustroute.graph.routing.Snap;

/** Graphs for the simulator tests: seeded random street grids and small hand-drawn fixtures near Bayreuth. */
final class SimTestGraphs {
    static final double LAT0 = 50.0;
    static final double LON0 = 11.5;
    /** degrees per metre, roughly, at LAT0 */
    static final double DLAT = 1 / 111_195.0;
    static final double DLON = 1 / (111_195.0 * Math.cos(Math.toRadians(LAT0)));

    private SimTestGraphs() {
    }

    /** @return the default weighting of the tests: edge speeds from their speed attribute, capped at 90 km/h */
    static Weighting weighting(Graph g) {
        return new FastestWeighting(g, new RoadSpeeds(Map.of(RoadClass.RESIDENTIAL, 30.0, RoadClass.PRIMARY, 70.0),
                Map.of()), 90, 30);
    }

    /**
     * A jittered street grid of {@code n x n} junctions about {@code cellM} apart; each street exists with
     * probability 0.8, is one-way with probability 0.1, may bend (one inner geometry point) and has a random
     * speed; a few diagonals are added.
     */
    static Graph randomGrid(long seed, int n, double cellM) {
        Random rnd = new Random(seed);
        GraphBuilder b = new GraphBuilder();
        int[][] id = new int[n][n];
        for (int i = 0; i < n; i++) {
            for (int j = 0; j < n; j++) {
                double y = i * cellM + (rnd.nextDouble() - 0.5) * cellM * 0.4;
                double x = j * cellM + (rnd.nextDouble() - 0.5) * cellM * 0.4;
                id[i][j] = b.addNode(LAT0 + y * DLAT, LON0 + x * DLON, Float.NaN, NodeKind.ROAD);
            }
        }
        for (int i = 0; i < n; i++) {
            for (int j = 0; j < n; j++) {
                if (j + 1 < n && rnd.nextDouble() < 0.8) {
                    street(b, rnd, id[i][j], id[i][j + 1]);
                }
                if (i + 1 < n && rnd.nextDouble() < 0.8) {
                    street(b, rnd, id[i][j], id[i + 1][j]);
                }
                if (i + 1 < n && j + 1 < n && rnd.nextDouble() < 0.1) {
                    street(b, rnd, id[i][j], id[i + 1][j + 1]);
                }
            }
        }
        return b.build();
    }

    private static void street(GraphBuilder b, Random rnd, int u, int v) {
        EdgeAttributes a = new EdgeAttributes();
        a.roadClass = RoadClass.RESIDENTIAL;
        a.speedKmh = 20 + rnd.nextInt(60);
        a.osmWayId = 1000 + b.edgeCount();
        double[] inner = null;
        if (rnd.nextDouble() < 0.3) {
            double la = (b.lat(u) + b.lat(v)) / 2 + (rnd.nextDouble() - 0.5) * 20 * DLAT;
            double lo = (b.lon(u) + b.lon(v)) / 2 + (rnd.nextDouble() - 0.5) * 20 * DLON;
            inner = new double[]{la, lo};
        }
        int r = rnd.nextInt(10);
        if (r != 0) {
            b.addEdge(u, v, a, inner);
        }
        if (r != 1) {
            b.addEdge(v, u, a, reversed(inner));
        }
    }

    static double[] reversed(double[] inner) {
        if (inner == null) {
            return null;
        }
        double[] out = new double[inner.length];
        for (int i = 0; i < inner.length / 2; i++) {
            out[2 * i] = inner[inner.length - 2 - 2 * i];
            out[2 * i + 1] = inner[inner.length - 1 - 2 * i];
        }
        return out;
    }

    /** Adds a two-way straight street of the given speed. */
    static void twoWay(GraphBuilder b, int u, int v, double speedKmh, long way) {
        EdgeAttributes a = new EdgeAttributes();
        a.roadClass = RoadClass.RESIDENTIAL;
        a.speedKmh = (float) speedKmh;
        a.osmWayId = way;
        b.addEdge(u, v, a, null);
        b.addEdge(v, u, a, null);
    }

    /** @return a node at x metres east and y metres north of the fixtures' origin */
    static int node(GraphBuilder b, double xM, double yM) {
        return b.addNode(LAT0 + yM * DLAT, LON0 + xM * DLON, Float.NaN, NodeKind.ROAD);
    }

    /** @return the fastest route between the snapped points, or null */
    static EdgePath route(Weighting w, LocationIndex index, double lat1, double lon1, double lat2, double lon2) {
        Snap a = index.snap(lat1, lon1);
        Snap b = index.snap(lat2, lon2);
        if (a == null || b == null) {
            return null;
        }
        return new Router(w, AlgorithmKind.DIJKSTRA).route(a, b);
    }

    /** @return test settings: the given spacing and radius, 15 min tolerance, the given model, method, threads */
    static SimulationSettings settings(double spacingM, double radiusM, PenaltyModel model, DetourMethod method,
                                       int threads) {
        return new SimulationSettings(spacingM, 0, 1, radiusM, 900, model, threads, true, 10, 1.96, method);
    }
}
