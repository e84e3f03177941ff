package org.robustroute.graph.index;

import java.util.Random;
import org.robustroute.graph.EdgeAttributes;
import org.robustroute.graph.EdgeKind;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphBuilder;
import org.robustroute.graph.LasClass;
import org.robustroute.graph.NodeKind;
import org.robustroute.graph.RoadClass;
import org.robustroute.graph.Surface;

/**
 * Seeded random graphs for tests: nodes scattered over a box near Bayreuth, edges between random nearby and far
 * nodes, some with inner geometry points, random attributes, names with non-ASCII letters, NaN elevations and
 * grades, and metadata.
 */
public final class RandomGraphs {
    /** Box the nodes are scattered over, degrees. */
    public static final double MIN_LAT = 49.95;
    public static final double MAX_LAT = 50.00;
    public static final double MIN_LON = 11.55;
    public static final double MAX_LON = 11.65;

    private static final String[] NAMES = {"Bayreuther Straße", "B 2", "Am Roten Main", "Weg ü€ 𝄞", "A 9"};

    private RandomGraphs() {
    }

    /** @return a random graph with the given node count and about {@code edgesPerNode} edges per node */
    public static Graph random(long seed, int nodes, double edgesPerNode) {
        return builder(seed, nodes, edgesPerNode).build();
    }

    /** @return the builder of {@link #random}, for tests that add more */
    public static GraphBuilder builder(long seed, int nodes, double edgesPerNode) {
        Random rnd = new Random(seed);
        GraphBuilder b = new GraphBuilder();
        for (int i = 0; i < nodes; i++) {
            float ele = rnd.nextInt(4) == 0 ? Float.NaN : 300 + 200 * rnd.nextFloat();
            double lat = MIN_LAT + (MAX_LAT - MIN_LAT) * rnd.nextDouble();
            double lon = MIN_LON + (MAX_LON - MIN_LON) * rnd.nextDouble();
            b.addNode(lat, lon, ele, rnd.nextInt(3) == 0 ? NodeKind.TERRAIN : NodeKind.ROAD);
        }
        EdgeAttributes a = new EdgeAttributes();
        int edges = nodes < 2 ? 0 : (int) Math.round(nodes * edgesPerNode);
        for (int i = 0; i < edges; i++) {
            int s = rnd.nextInt(nodes);
            int t = rnd.nextInt(nodes);
            if (rnd.nextInt(4) != 0) {
                // mostly short edges, as in a road network: pick the nearest of a few candidates
                double best = Double.POSITIVE_INFINITY;
                for (int k = 0; k < 6; k++) {
                    int c = rnd.nextInt(nodes);
                    double d = Math.hypot(b.lat(c) - b.lat(s), b.lon(c) - b.lon(s));
                    if (c != s && d < best) {
                        best = d;
                        t = c;
                    }
                }
            }
            a.reset();
            a.kind = EdgeKind.values()[rnd.nextInt(EdgeKind.values().length)];
            a.roadClass = RoadClass.values()[rnd.nextInt(RoadClass.values().length)];
            a.surface = Surface.values()[rnd.nextInt(Surface.values().length)];
            a.speedKmh = rnd.nextInt(3) == 0 ? Float.NaN : 10 + rnd.nextInt(120);
            a.grade = rnd.nextInt(3) == 0 ? Float.NaN : (float) (rnd.nextGaussian() * 0.05);
            a.crossSlope = rnd.nextInt(3) == 0 ? Float.NaN : (float) Math.abs(rnd.nextGaussian() * 0.03);
            a.landClass = rnd.nextBoolean() ? LasClass.NONE : LasClass.GROUND;
            a.flags = rnd.nextInt(64);
            a.osmWayId = rnd.nextBoolean() ? 0 : rnd.nextLong() & Long.MAX_VALUE;
            a.name = rnd.nextInt(3) == 0 ? null : NAMES[rnd.nextInt(NAMES.length)];
            int inner = rnd.nextInt(3) == 0 ? rnd.nextInt(6) : 0;
            double[] geom = new double[2 * inner];
            for (int k = 0; k < inner; k++) {
                double f = (k + 1.0) / (inner + 1);
                geom[2 * k] = b.lat(s) + f * (b.lat(t) - b.lat(s)) + (rnd.nextDouble() - 0.5) * 0.002;
                geom[2 * k + 1] = b.lon(s) + f * (b.lon(t) - b.lon(s)) + (rnd.nextDouble() - 0.5) * 0.002;
            }
            b.addEdge(s, t, a, geom);
        }
        b.putMetadata("seed", Long.toString(seed));
        b.putMetadata("source.sha256", "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
        b.putMetadata("note", "Grüße, 北");
        return b;
    }
}
