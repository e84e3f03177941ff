package org.robustroute.graph;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayDeque;
import java.util.Random;
import org.junit.jupiter.api.Test;

class StronglyConnectedComponentsTest {
    static Graph graph(int n, int[][] edges) {
        GraphBuilder b = new GraphBuilder();
        for (int i = 0; i < n; i++) {
            b.addNode(50 + i * 1e-4, 11, Float.NaN, NodeKind.ROAD);
        }
        EdgeAttributes a = new EdgeAttributes();
        for (int[] e : edges) {
            a.reset();
            a.lengthM = 1;
            b.addEdge(e[0], e[1], a, null);
        }
        return b.build();
    }

    @Test
    void cycleWithATailGivesOneComponentPerCycleAndSingletons() {
        //  0 -> 1 -> 2 -> 0,  2 -> 3,  3 <-> 4,  4 -> 5
        Graph g = graph(6, new int[][] {{0, 1}, {1, 2}, {2, 0}, {2, 3}, {3, 4}, {4, 3}, {4, 5}});
        StronglyConnectedComponents scc = StronglyConnectedComponents.of(g);
        assertThat(scc.count()).isEqualTo(3);
        assertThat(scc.component(0)).isEqualTo(scc.component(1)).isEqualTo(scc.component(2));
        assertThat(scc.component(3)).isEqualTo(scc.component(4)).isNotEqualTo(scc.component(0));
        assertThat(scc.component(5)).isNotEqualTo(scc.component(3)).isNotEqualTo(scc.component(0));
        assertThat(scc.size(scc.largest())).isEqualTo(3);
        assertThat(scc.largestMask()).containsExactly(true, true, true, false, false, false);
    }

    @Test
    void emptyGraphHasNoComponents() {
        StronglyConnectedComponents scc = StronglyConnectedComponents.of(graph(0, new int[0][]));
        assertThat(scc.count()).isZero();
        assertThat(scc.largest()).isEqualTo(-1);
        assertThat(scc.largestMask()).isEmpty();
    }

    @Test
    void componentsMatchMutualReachabilityOnRandomGraphs() {
        Random rnd = new Random(42);
        for (int round = 0; round < 300; round++) {
            int n = 1 + rnd.nextInt(40);
            int m = rnd.nextInt(3 * n + 1);
            int[][] edges = new int[m][];
            for (int i = 0; i < m; i++) {
                edges[i] = new int[] {rnd.nextInt(n), rnd.nextInt(n)};
            }
            Graph g = graph(n, edges);
            StronglyConnectedComponents scc = StronglyConnectedComponents.of(g);
            boolean[][] reach = new boolean[n][];
            for (int s = 0; s < n; s++) {
                reach[s] = reachable(g, s);
            }
            int total = 0;
            for (int c = 0; c < scc.count(); c++) {
                total += scc.size(c);
            }
            assertThat(total).isEqualTo(n);
            for (int u = 0; u < n; u++) {
                for (int v = 0; v < n; v++) {
                    boolean mutual = reach[u][v] && reach[v][u];
                    assertThat(scc.component(u) == scc.component(v))
                            .as("round %d: nodes %d and %d", round, u, v).isEqualTo(mutual);
                }
            }
        }
    }

    @Test
    void idsThatAreNoNodeOfAnImplicitGridBelongToNoComponent() {
        for (int neighbours : new int[]{8, 16}) {
            Graph g = TestGraphs.randomGrid(11, 30, 12, 10, neighbours);
            int n = g.nodeCount();
            assertThat(g.liveNodeCount()).isLessThan(n);
            StronglyConnectedComponents scc = StronglyConnectedComponents.of(g);
            boolean[] largest = scc.largestMask();
            boolean[][] reach = new boolean[n][];
            for (int s = 0; s < n; s++) {
                reach[s] = g.isNode(s) ? reachable(g, s) : null;
            }
            int total = 0;
            for (int c = 0; c < scc.count(); c++) {
                total += scc.size(c);
            }
            assertThat(total).isEqualTo(g.liveNodeCount());
            for (int u = 0; u < n; u++) {
                if (!g.isNode(u)) {
                    assertThat(scc.component(u)).isEqualTo(StronglyConnectedComponents.NOT_A_NODE);
                    assertThat(largest[u]).as("id %d is no node", u).isFalse();
                    continue;
                }
                assertThat(largest[u]).isEqualTo(scc.component(u) == scc.largest());
                for (int v = 0; v < n; v++) {
                    if (g.isNode(v)) {
                        assertThat(scc.component(u) == scc.component(v)).as("nodes %d and %d", u, v)
                                .isEqualTo(reach[u][v] && reach[v][u]);
                    }
                }
            }
        }
    }

    /**
     * The largest component found over merged grid regions is the one Tarjan finds over every cell: on random grids
     * with empty cells and links, for all edges, for filters that close edges in both directions or only one (a
     * region then splits or joins one way), and for a filter that leaves ties (many single-node components).
     */
    @Test
    void largestMaskOverGridRegionsIsTarjansOverEveryCell() {
        int compared = 0;
        for (int neighbours : new int[]{8, 16}) {
            for (long seed = 1; seed <= 6; seed++) {
                Graph g = TestGraphs.randomGrid(seed + 30, 40, 9 + (int) seed, 8, neighbours);
                Random r = new Random(seed);
                int salt = r.nextInt();
                java.util.List<java.util.function.IntPredicate> filters = java.util.List.of(
                        e -> true,
                        e -> (g.reverseEdge(e) < 0 ? e : Math.min(e, g.reverseEdge(e))) * 31 % 7 != salt % 7,
                        e -> (e * 0x9E3779B1 ^ salt) % 5 != 0,
                        e -> e < g.explicitEdgeCount(),
                        e -> false);
                for (java.util.function.IntPredicate f : filters) {
                    boolean[] want = StronglyConnectedComponents.of(g, f).largestMask();
                    assertThat(StronglyConnectedComponents.largestMask(g, f)).containsExactly(want);
                    compared++;
                }
            }
        }
        Graph plain = graph(6, new int[][] {{0, 1}, {1, 2}, {2, 0}, {2, 3}, {3, 4}, {4, 3}, {4, 5}});
        assertThat(StronglyConnectedComponents.largestMask(plain, e -> true))
                .containsExactly(true, true, true, false, false, false);
        assertThat(compared).isEqualTo(60);
    }

    /**
     * A lone cell (a node without any edge) is the lowest cell whose lists of out- and in-edges are empty, and it
     * is never in the largest component of a graph with other nodes: the road rules skip their search then.
     */
    @Test
    void loneCellIsTheFirstCellWithoutEdgesAndOutsideTheLargestComponent() {
        int lone = 0;
        for (int neighbours : new int[]{8, 16}) {
            for (long seed = 1; seed <= 8; seed++) {
                Graph g = sparseGrid(seed, 9 + (int) seed, 7, neighbours);
                int want = -1;
                for (int n = g.explicitNodeCount(); n < g.nodeCount() && want < 0; n++) {
                    if (g.isNode(n) && TestGraphs.outEdges(g, n).length == 0 && TestGraphs.inEdges(g, n).length == 0) {
                        want = n;
                    }
                }
                assertThat(StronglyConnectedComponents.loneCell(g)).as("seed %d", seed).isEqualTo(want);
                if (want >= 0) {
                    lone++;
                    assertThat(StronglyConnectedComponents.of(g).largestMask()[want]).isFalse();
                }
            }
        }
        assertThat(lone).as("grids with a lone cell").isPositive();
        assertThat(StronglyConnectedComponents.loneCell(graph(2, new int[0][]))).isEqualTo(-1);
    }

    /** A grid of 60 m cells (nine in ten nodes) where only one edge in three passes: some cells are walled in. */
    private static Graph sparseGrid(long seed, int nx, int ny, int neighbours) {
        Random r = new Random(seed);
        GraphBuilder b = GraphBuilder.from(TestGraphs.random(seed, 5, 2));
        TerrainCells c = TerrainCells.create(nx, ny, neighbours, TestGraphs.LON0, TestGraphs.LAT0, 60,
                GeoMath.metresPerDegreeLon(TestGraphs.LAT0), GeoMath.metresPerDegreeLat());
        for (int cell = 0; cell < nx * ny; cell++) {
            if (r.nextDouble() < 0.9) {
                c.setNode(cell, 300);
            }
        }
        int[][] fwd = neighbours == 16 ? TerrainCells.FORWARD_16 : TerrainCells.FORWARD_8;
        for (int j = 0; j < ny; j++) {
            for (int i = 0; i < nx; i++) {
                for (int f = 0; f < fwd.length; f++) {
                    int ti = i + fwd[f][0];
                    int tj = j + fwd[f][1];
                    if (ti >= 0 && ti < nx && tj < ny && c.isPresent(j * nx + i) && c.isPresent(tj * nx + ti)
                            && r.nextDouble() < 0.3) {
                        c.acceptEdge(j * nx + i, f, 1, false, 0);
                    }
                }
            }
        }
        b.attachCells(c);
        return b.build();
    }

    @Test
    void longRingNeedsNoRecursion() {
        int n = 300_000;
        int[][] edges = new int[n][];
        for (int i = 0; i < n; i++) {
            edges[i] = new int[] {i, (i + 1) % n};
        }
        StronglyConnectedComponents scc = StronglyConnectedComponents.of(graph(n, edges));
        assertThat(scc.count()).isEqualTo(1);
        assertThat(scc.size(0)).isEqualTo(n);
    }

    static boolean[] reachable(Graph g, int s) {
        boolean[] seen = new boolean[g.nodeCount()];
        ArrayDeque<Integer> q = new ArrayDeque<>();
        seen[s] = true;
        q.add(s);
        while (!q.isEmpty()) {
            int v = q.poll();
            for (int e : TestGraphs.outEdges(g, v)) {
                int w = g.target(e);
                if (!seen[w]) {
                    seen[w] = true;
                    q.add(w);
                }
            }
        }
        return seen;
    }
}
