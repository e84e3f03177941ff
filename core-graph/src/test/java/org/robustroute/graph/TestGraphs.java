package org.robustroute.graph;

import java.util.Random;

/** Small graphs for tests, laid out on a grid near Bayreuth so that geodesic lengths are realistic. */
public final class TestGraphs {
    /** Latitude of grid row 0, degrees. */
    public static final double LAT0 = 50.0;
    /** Longitude of grid column 0, degrees. */
    public static final double LON0 = 11.5;
    /** Grid step, degrees (about 111 m north-south, 71 m east-west). */
    public static final double STEP = 0.001;

    private TestGraphs() {
    }

    /** @return the edges leaving the node, in the graph's order (a fresh array: for tests, not for searches) */
    public static int[] outEdges(Graph g, int node) {
        int[] buf = new int[g.maxDegree()];
        return java.util.Arrays.copyOf(buf, g.outEdges(node, buf));
    }

    /** @return a node id drawn uniformly from the ids that are nodes (the graph has at least one) */
    public static int randomNode(Graph g, Random r) {
        while (true) {
            int n = r.nextInt(g.nodeCount());
            if (g.isNode(n)) {
                return n;
            }
        }
    }

    /** @return the edges entering the node, in the graph's order (a fresh array: for tests, not for searches) */
    public static int[] inEdges(Graph g, int node) {
        int[] buf = new int[g.maxDegree()];
        return java.util.Arrays.copyOf(buf, g.inEdges(node, buf));
    }

    /** A builder helper that places nodes at grid positions and adds road edges of a given speed. */
    public static final class Grid {
        public final GraphBuilder builder = new GraphBuilder();
        private final EdgeAttributes a = new EdgeAttributes();

        /** @return a node at column x, row y (row 0 at the top, growing south) */
        public int node(int x, int y) {
            return builder.addNode(LAT0 - y * STEP, LON0 + x * STEP, Float.NaN, NodeKind.ROAD);
        }

        /** Adds a two-way road with the given legal speed (km/h). */
        public Grid road(int from, int to, double speedKmh) {
            oneway(from, to, speedKmh);
            oneway(to, from, speedKmh);
            return this;
        }

        /** Adds a one-way road. */
        public Grid oneway(int from, int to, double speedKmh) {
            a.reset();
            a.roadClass = RoadClass.RESIDENTIAL;
            a.speedKmh = (float) speedKmh;
            builder.addEdge(from, to, a, null);
            return this;
        }

        public Graph build() {
            return builder.build();
        }
    }

    /** @return road speeds with every class drivable at 50 km/h */
    public static RoadSpeeds speeds() {
        java.util.Map<RoadClass, Double> m = new java.util.EnumMap<>(RoadClass.class);
        for (RoadClass c : RoadClass.values()) {
            if (c != RoadClass.NONE) {
                m.put(c, 50.0);
            }
        }
        return new RoadSpeeds(m, java.util.Map.of());
    }

    /** @return the fastest weighting with top speed 90 km/h and off-road 30 km/h */
    public static FastestWeighting fastest(Graph g) {
        return new FastestWeighting(g, speeds(), 90, 30);
    }

    /**
     * A random graph of {@code n} nodes scattered over a few kilometres with about {@code n * degree} one-way
     * edges to near neighbours and random speeds; some edges are two-way, some not, so it need not be strongly
     * connected.
     */
    public static Graph random(long seed, int n, int degree) {
        Random r = new Random(seed);
        GraphBuilder b = new GraphBuilder();
        for (int i = 0; i < n; i++) {
            b.addNode(LAT0 + r.nextDouble() * 0.03, LON0 + r.nextDouble() * 0.04, Float.NaN, NodeKind.ROAD);
        }
        EdgeAttributes a = new EdgeAttributes();
        java.util.Set<Long> used = new java.util.HashSet<>();
        for (int i = 0; i < n * degree; i++) {
            int u = r.nextInt(n);
            int v = (u + 1 + r.nextInt(Math.max(1, Math.min(n - 1, 12)))) % n;
            // no parallel edges: two edges with one geometry would make "the reverse edge" ambiguous
            if (!used.add((long) Math.min(u, v) * n + Math.max(u, v))) {
                continue;
            }
            a.reset();
            a.roadClass = RoadClass.values()[1 + r.nextInt(RoadClass.values().length - 1)];
            a.speedKmh = 10 + r.nextInt(100);
            if (r.nextInt(4) == 0) {
                // a winding road: longer than the straight line, never shorter (A* relies on that)
                a.lengthM = GeoMath.distance(b.lat(u), b.lon(u), b.lat(v), b.lon(v)) * (1 + r.nextDouble());
            }
            b.addEdge(u, v, a, null);
            if (r.nextBoolean()) {
                b.addEdge(v, u, a, null);
            }
        }
        return b.build();
    }

    /**
     * A random graph with an implicit terrain grid: a random road graph over the same few kilometres, an
     * {@code nx x ny} grid at 60 m whose cells are nodes with probability 0.9 (random heights, classes and
     * cross-slopes, edges accepted with probability 0.85), and each road node linked both ways to the nearest
     * present cell.
     */
    public static Graph randomGrid(long seed, int roads, int nx, int ny, int neighbours) {
        Random r = new Random(seed);
        Graph road = random(seed, roads, 2);
        GraphBuilder b = GraphBuilder.from(road);
        double kx = GeoMath.metresPerDegreeLon(LAT0);
        double ky = GeoMath.metresPerDegreeLat();
        TerrainCells c = TerrainCells.create(nx, ny, neighbours, LON0, LAT0, 60, kx, ky);
        for (int cell = 0; cell < nx * ny; cell++) {
            if (r.nextDouble() < 0.9) {
                c.setNode(cell, 300 + r.nextFloat() * 40);
            }
        }
        int[][] fwd = neighbours == 16 ? TerrainCells.FORWARD_16 : TerrainCells.FORWARD_8;
        for (int j = 0; j < ny; j++) {
            for (int i = 0; i < nx; i++) {
                for (int f = 0; f < fwd.length; f++) {
                    int ti = i + fwd[f][0];
                    int tj = j + fwd[f][1];
                    if (ti >= 0 && ti < nx && tj < ny && c.isPresent(j * nx + i) && c.isPresent(tj * nx + ti)
                            && r.nextDouble() < 0.85) {
                        c.acceptEdge(j * nx + i, f, 1 + r.nextInt(5), r.nextInt(10) == 0, r.nextFloat() * 0.3f);
                    }
                }
            }
        }
        b.attachCells(c);
        EdgeAttributes a = new EdgeAttributes();
        for (int n = 0; n < road.nodeCount(); n++) {
            int i = (int) Math.round((road.lon(n) - LON0) * kx / 60);
            int j = (int) Math.round((road.lat(n) - LAT0) * ky / 60);
            if (i < 0 || j < 0 || i >= nx || j >= ny || b.cellNode(j * nx + i) < 0) {
                continue;
            }
            int cellNode = b.cellNode(j * nx + i);
            a.reset();
            a.kind = EdgeKind.LINK;
            a.surface = Surface.OFFROAD;
            a.landClass = 2;
            a.grade = 0;
            b.addEdge(n, cellNode, a, null);
            b.addEdge(cellNode, n, a, null);
        }
        return b.build();
    }
}
