package org.robustroute.graph.routing;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Arrays;
import java.util.PriorityQueue;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.EdgeAttributes;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphBuilder;
import org.robustroute.graph.NodeKind;
import org.robustroute.graph.RoadClass;
import org.robustroute.graph.TestGraphs;
import org.robustroute.graph.index.NorthBayreuth;

/**
 * The landmark preparation against the plainest version of it: the chosen landmarks and every distance to and from
 * them equal those of a java.util.PriorityQueue Dijkstra over the same millisecond bounds and the same choice rule.
 */
class LandmarkDistancesTest {
    private static final LowerBoundSpeeds SPEEDS = LowerBoundSpeeds.of(90, 30, TestGraphs.speeds());

    @Test
    void distancesAndLandmarksEqualThePlainDijkstrasOnRandomGraphs() {
        for (long seed = 1; seed <= 12; seed++) {
            // degree 1 and 2 leave many nodes unreachable one way or both; 4 is well connected
            Graph g = TestGraphs.random(seed, 100 + (int) seed * 37, 1 + (int) (seed % 4));
            assertSameAsReference(g, 3 + (int) (seed % 6), "seed " + seed);
        }
    }

    @Test
    void distancesAndLandmarksEqualThePlainDijkstrasOnImplicitTerrainGrids() {
        for (long seed = 1; seed <= 4; seed++) {
            // a tenth of the cells hold no node and some directions no edge: ids that are neither are skipped
            Graph g = TestGraphs.randomGrid(seed, 60, 30 + (int) seed, 25, seed % 2 == 0 ? 16 : 8);
            assertThat(g.liveNodeCount()).isLessThan(g.nodeCount());
            assertSameAsReference(g, 6, "grid seed " + seed);
        }
    }

    @Test
    void theGridLayoutGivesTheGeneralLayoutsLandmarksAndDistancesInEveryTileSize() {
        for (long seed = 1; seed <= 4; seed++) {
            // sides that are no multiple of the tile side leave padding cells in the last tiles
            Graph g = TestGraphs.randomGrid(seed, 40, 57 + (int) seed, 23 + 2 * (int) seed, seed % 2 == 0 ? 8 : 16);
            Landmarks general = LandmarkPreparation.compute(g, SPEEDS, 7, null, -1);
            int[] want = new int[general.distanceCount()];
            general.distances().get(want);
            for (int tileBits = 0; tileBits <= 3; tileBits++) {
                Landmarks grid = LandmarkPreparation.compute(g, SPEEDS, 7, null, tileBits);
                int[] got = new int[grid.distanceCount()];
                grid.distances().get(got);
                assertThat(grid.nodes()).as("seed %d, tiles of %d", seed, 1 << tileBits)
                        .containsExactly(general.nodes());
                assertThat(java.util.Arrays.mismatch(got, want)).as("seed %d, tiles of %d: first difference", seed,
                        1 << tileBits).isEqualTo(-1);
            }
        }
    }

    @Test
    void gridBoundsPastSixteenBitsAreListedApartAndStayExact() {
        // class 3 at 2 km/h: its 60 m cells take 108,000 ms, past what a grid slot holds
        LowerBoundSpeeds slow = LowerBoundSpeeds.of(90, 30, TestGraphs.speeds(), java.util.Map.of(3, 2.0));
        Graph g = TestGraphs.randomGrid(5, 40, 45, 27, 8);
        int[] bound = bounds(g, slow);
        assertThat(Arrays.stream(bound).max().getAsInt()).isGreaterThan(GridBoundGraph.NONE);
        assertSameAsReference(g, 5, "slow grid", slow);
    }

    @Test
    void boundsTooLargeForOneIntAndOffsetsOutsideTheCommonOnesStayExact() {
        // a ring of roads, one of them 60 km at 1 km/h (216,000,000 ms, past the 27 bits an entry holds), and
        // chords between far ids
        GraphBuilder b = new GraphBuilder();
        int n = 40;
        for (int i = 0; i < n; i++) {
            double a = 2 * Math.PI * i / n;
            b.addNode(TestGraphs.LAT0 + 0.01 * Math.sin(a), TestGraphs.LON0 + 0.015 * Math.cos(a), Float.NaN,
                    NodeKind.ROAD);
        }
        EdgeAttributes attr = new EdgeAttributes();
        for (int i = 0; i < n; i++) {
            attr.reset();
            attr.roadClass = RoadClass.values()[1];
            attr.speedKmh = i == 7 ? 1 : 50;
            attr.lengthM = i == 7 ? 60_000 : Double.NaN;
            b.addEdge(i, (i + 1) % n, attr, null);
            if (i % 3 == 0) {
                attr.reset();
                attr.roadClass = RoadClass.values()[1];
                attr.speedKmh = 30;
                b.addEdge((i + 1) % n, i, attr, null);
                b.addEdge(i, (i * 7 + 11) % n, attr, null);
            }
        }
        Graph g = b.build();
        int[] bound = bounds(g);
        assertThat(Arrays.stream(bound).max().getAsInt()).isGreaterThan(1 << 27);
        assertSameAsReference(g, 4, "ring");
    }

    @Test
    void distancesAndLandmarksEqualThePlainDijkstrasOnTheRealRoadGraph() {
        assertThat(assertSameAsReference(NorthBayreuth.graph(), 8, "North Bayreuth").count()).isEqualTo(8);
    }

    @Test
    void theSearchIsExactInAnyBucketWidthEvenWhenNodesAreScannedTwice() {
        for (long seed = 1; seed <= 6; seed++) {
            Graph g = TestGraphs.random(seed, 300, 3);
            int[] bound = bounds(g);
            BoundGraph forward = BoundGraph.forward(g, SPEEDS);
            BoundGraph backward = forward.transpose();
            for (int origin = 0; origin < g.nodeCount(); origin += 37) {
                int[] from = reference(g, bound, origin, true);
                int[] to = reference(g, bound, origin, false);
                // 0 orders exactly; 31 puts every distance in one bucket, scanned last-found first
                for (int shift : new int[]{0, 5, 12, 31}) {
                    assertThat(forward.distancesFrom(origin, shift)).as("seed %d from %d, shift %d", seed, origin,
                            shift).containsExactly(from);
                    assertThat(backward.distancesFrom(origin, shift)).as("seed %d to %d, shift %d", seed, origin,
                            shift).containsExactly(to);
                }
            }
        }
    }

    private static int[] bounds(Graph g) {
        return bounds(g, SPEEDS);
    }

    private static int[] bounds(Graph g, LowerBoundSpeeds speeds) {
        int[] bound = new int[g.edgeCount()];
        for (int e = 0; e < bound.length; e++) {
            bound[e] = g.isEdge(e) ? speeds.boundMs(g, e) : 0;
        }
        return bound;
    }

    private static Landmarks assertSameAsReference(Graph g, int count, String what) {
        return assertSameAsReference(g, count, what, SPEEDS);
    }

    private static Landmarks assertSameAsReference(Graph g, int count, String what, LowerBoundSpeeds speeds) {
        Landmarks l = Landmarks.compute(g, speeds, count, null);
        int[] bound = bounds(g, speeds);
        int[] nodes = l.nodes();
        assertThat(nodes).as(what).containsExactly(referenceChoice(g, bound, count));
        int k = nodes.length;
        int[] dist = new int[l.distanceCount()];
        l.distances().get(dist);
        assertThat(dist).as(what).hasSize(g.nodeCount() * 2 * k);
        for (int i = 0; i < k; i++) {
            int[] from = reference(g, bound, nodes[i], true);
            int[] to = reference(g, bound, nodes[i], false);
            for (int v = 0; v < g.nodeCount(); v++) {
                assertThat(dist[(v * k + i) * 2]).as("%s: d(L%d, %d)", what, i, v).isEqualTo(from[v]);
                assertThat(dist[(v * k + i) * 2 + 1]).as("%s: d(%d, L%d)", what, v, i).isEqualTo(to[v]);
            }
        }
        return l;
    }

    /** One landmark per sector around the node nearest the box centre: the farthest there and back. */
    private static int[] referenceChoice(Graph g, int[] bound, int count) {
        double cLat = (g.bounds().minLat() + g.bounds().maxLat()) / 2;
        double cLon = (g.bounds().minLon() + g.bounds().maxLon()) / 2;
        double cos = Math.cos(Math.toRadians(cLat));
        int centre = 0;
        double best = Double.POSITIVE_INFINITY;
        int[] buf = new int[g.maxDegree()];
        for (int v = 0; v < g.nodeCount(); v++) {
            double dy = g.lat(v) - cLat;
            double dx = (g.lon(v) - cLon) * cos;
            if (g.isNode(v) && g.outEdges(v, buf) > 0 && dx * dx + dy * dy < best) {
                best = dx * dx + dy * dy;
                centre = v;
            }
        }
        int[] from = reference(g, bound, centre, true);
        int[] to = reference(g, bound, centre, false);
        int[] pick = new int[count];
        long[] far = new long[count];
        Arrays.fill(pick, -1);
        for (int v = 0; v < g.nodeCount(); v++) {
            if (g.isNode(v) && from[v] != Landmarks.UNREACHABLE && to[v] != Landmarks.UNREACHABLE) {
                double a = Math.atan2(g.lat(v) - cLat, (g.lon(v) - cLon) * cos);
                int s = Math.min(count - 1, Math.max(0, (int) Math.floor((a + Math.PI) / (2 * Math.PI) * count)));
                long d = (long) from[v] + to[v];
                if (pick[s] < 0 || d > far[s]) {
                    pick[s] = v;
                    far[s] = d;
                }
            }
        }
        return Arrays.stream(pick).filter(v -> v >= 0).toArray();
    }

    /** Textbook Dijkstra: a PriorityQueue of (distance, node) with stale entries and a settled set. */
    static int[] reference(Graph g, int[] bound, int origin, boolean forward) {
        int[] d = new int[g.nodeCount()];
        Arrays.fill(d, Landmarks.UNREACHABLE);
        boolean[] settled = new boolean[g.nodeCount()];
        PriorityQueue<long[]> queue = new PriorityQueue<>((a, b) -> Long.compare(a[0], b[0]));
        int[] buf = new int[g.maxDegree()];
        d[origin] = 0;
        queue.add(new long[]{0, origin});
        while (!queue.isEmpty()) {
            int u = (int) queue.poll()[1];
            if (settled[u]) {
                continue;
            }
            settled[u] = true;
            int deg = forward ? g.outEdges(u, buf) : g.inEdges(u, buf);
            for (int i = 0; i < deg; i++) {
                int v = forward ? g.target(buf[i]) : g.source(buf[i]);
                long dv = (long) d[u] + bound[buf[i]];
                if (dv < d[v]) {
                    d[v] = (int) dv;
                    queue.add(new long[]{dv, v});
                }
            }
        }
        return d;
    }
}
