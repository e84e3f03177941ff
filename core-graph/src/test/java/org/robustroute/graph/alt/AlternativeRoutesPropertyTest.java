package org.robustroute.graph.alt;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.Arrays;
import java.util.HashSet;
import java.util.List;
import java.util.Random;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import org.robustroute.graph.FastestWeighting;
import org.robustroute.graph.Graph;
import org.robustroute.graph.TestGraphs;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.routing.AlgorithmKind;
import org.robustroute.graph.routing.EdgePath;
import org.robustroute.graph.routing.ReferenceDijkstra;
import org.robustroute.graph.routing.Router;
import org.robustroute.graph.routing.ShortestPathTree;
import org.robustroute.graph.routing.Snap;

/** Seeded random graphs: every route claims only what it is, checked by independent simple code. */
class AlternativeRoutesPropertyTest {

    /** The pruned two-way search settles every via node within the bound, with the labels of unpruned trees. */
    @Test
    void prunedSearchFindsExactlyTheCandidatesOfFullTrees() {
        for (long seed = 1; seed <= 25; seed++) {
            assertPrunedSearchMatchesFullTrees(TestGraphs.random(seed, 120, 3), seed, 15);
        }
    }

    /** The same on implicit terrain grids, whose empty cells' ids are no node: they are never candidates. */
    @Test
    void prunedSearchOnImplicitGridsFindsExactlyTheCandidatesOfFullTrees() {
        for (long seed = 1; seed <= 6; seed++) {
            Graph g = TestGraphs.randomGrid(seed, 40, 14, 12, seed % 2 == 0 ? 16 : 8);
            assertThat(g.liveNodeCount()).isLessThan(g.nodeCount());
            assertPrunedSearchMatchesFullTrees(g, seed, 10);
        }
    }

    private static void assertPrunedSearchMatchesFullTrees(Graph g, long seed, int queries) {
        FastestWeighting w = TestGraphs.fastest(g);
        TwoWaySearch search = new TwoWaySearch(w);
        Random r = new Random(seed);
        for (int q = 0; q < queries; q++) {
            int s = TestGraphs.randomNode(g, r);
            int t = TestGraphs.randomNode(g, r);
            ShortestPathTree f = ShortestPathTree.forward(w, s);
            ShortestPathTree b = ShortestPathTree.backward(w, t);
            double d = f.weight(t);
            double c = 1 + r.nextDouble();
            search.run(RouteEnds.of(g, s, t), c, s == t ? 0 : Double.POSITIVE_INFINITY);
            if (Double.isInfinite(d)) {
                assertThat(search.best()).isInfinite();
                continue;
            }
            assertThat(search.best()).as("seed %d q %d", seed, q).isCloseTo(d, within(1e-9));
            for (int v = 0; v < g.nodeCount(); v++) {
                if (!g.isNode(v)) {
                    assertThat(search.isCandidate(v)).as("seed %d q %d: id %d is no node", seed, q, v).isFalse();
                    continue;
                }
                boolean inside = f.weight(v) + b.weight(v) <= c * d * (1 - 1e-12);
                if (inside) {
                    assertThat(search.isCandidate(v)).as("seed %d q %d node %d", seed, q, v).isTrue();
                    assertThat(search.fwd.weight[v]).isCloseTo(f.weight(v), within(1e-9));
                    assertThat(search.bwd.weight[v]).isCloseTo(b.weight(v), within(1e-9));
                } else if (search.isCandidate(v)) {
                    assertThat(f.weight(v) + b.weight(v)).isLessThanOrEqualTo(c * d * (1 + 1e-9));
                }
            }
        }
    }

    /** Alternatives on implicit terrain grids: the best is the reference route, every route runs over edges. */
    @Test
    void alternativesOnImplicitGridsStartWithTheReferenceRoute() {
        int withAlternatives = 0;
        for (long seed = 1; seed <= 4; seed++) {
            Graph g = TestGraphs.randomGrid(seed, 40, 14, 12, seed % 2 == 0 ? 16 : 8);
            FastestWeighting w = TestGraphs.fastest(g);
            AlternativeRoutes alt = new AlternativeRoutes(w, AlternativeParams.defaults());
            Random r = new Random(seed * 7);
            for (int q = 0; q < 10; q++) {
                int s = TestGraphs.randomNode(g, r);
                int t = TestGraphs.randomNode(g, r);
                AlternativeSet set = alt.find(s, t);
                double ref = ReferenceDijkstra.cost(w, s, t);
                String ctx = "seed " + seed + " q " + q;
                if (Double.isInfinite(ref)) {
                    assertThat(set.found()).as(ctx).isFalse();
                    continue;
                }
                assertThat(set.best().weight()).as(ctx).isCloseTo(ref, within(1e-9));
                for (Alternative a : set.routes()) {
                    assertThat(Arrays.stream(a.path().edges()).allMatch(g::isEdge)).as(ctx).isTrue();
                    assertStartsAndEnds(g, a.path(), s, t, ctx);
                }
                withAlternatives += set.routes().size() > 1 ? 1 : 0;
            }
        }
        assertThat(withAlternatives).as("queries with an alternative").isGreaterThan(5);
    }

    /** The same with snapped ends: several roots per side, each with the cost of its partial edge. */
    @Test
    void prunedSearchFromSnappedEndsMatchesMultiRootTrees() {
        for (long seed = 1; seed <= 20; seed++) {
            Graph g = TestGraphs.random(seed, 100, 3);
            FastestWeighting w = TestGraphs.fastest(g);
            TwoWaySearch search = new TwoWaySearch(w);
            Random r = new Random(seed);
            for (int q = 0; q < 15; q++) {
                RouteEnds ends = RouteEnds.of(w, new Snap(r.nextInt(g.edgeCount()), r.nextDouble(), 0, 0, 0, 0, 0),
                        new Snap(r.nextInt(g.edgeCount()), r.nextDouble(), 0, 0, 0, 0, 0));
                ShortestPathTree f = new ShortestPathTree(w, false, ends.sourceNodes, ends.sourceCosts,
                        Double.POSITIVE_INFINITY);
                ShortestPathTree b = new ShortestPathTree(w, true, ends.targetNodes, ends.targetCosts,
                        Double.POSITIVE_INFINITY);
                double d = Double.POSITIVE_INFINITY;
                for (int v = 0; v < g.nodeCount(); v++) {
                    d = Math.min(d, f.weight(v) + b.weight(v));
                }
                double c = 1.4;
                search.run(ends, c, Double.POSITIVE_INFINITY);
                if (Double.isInfinite(d)) {
                    assertThat(search.best()).isInfinite();
                    continue;
                }
                assertThat(search.best()).isCloseTo(d, within(1e-9));
                for (int v = 0; v < g.nodeCount(); v++) {
                    if (f.weight(v) + b.weight(v) <= c * d * (1 - 1e-12)) {
                        assertThat(search.isCandidate(v)).as("seed %d q %d node %d", seed, q, v).isTrue();
                        assertThat(search.fwd.weight[v]).isCloseTo(f.weight(v), within(1e-9));
                        assertThat(search.bwd.weight[v]).isCloseTo(b.weight(v), within(1e-9));
                    }
                }
            }
        }
    }

    @ParameterizedTest
    @EnumSource(AlternativeParams.Ranking.class)
    void everyRouteSatisfiesTheStretchSharingLoopAndLocalOptimalityItClaims(AlternativeParams.Ranking ranking) {
        int alternatives = 0;
        for (long seed = 1; seed <= 30; seed++) {
            Graph g = TestGraphs.random(seed, 150, 3);
            FastestWeighting w = TestGraphs.fastest(g);
            Random r = new Random(seed * 31);
            AlternativeParams params = AlternativeParams.defaults().withRanking(ranking)
                    .withMaxStretch(1.2 + 0.6 * r.nextDouble()).withMaxShare(0.3 + 0.6 * r.nextDouble())
                    .withMaxRoutes(2 + r.nextInt(4));
            AlternativeRoutes alt = new AlternativeRoutes(w, params);
            Router check = new Router(w, AlgorithmKind.DIJKSTRA);
            for (int q = 0; q < 20; q++) {
                int s = r.nextInt(g.nodeCount());
                int t = r.nextInt(g.nodeCount());
                AlternativeSet set = alt.find(s, t);
                double ref = ReferenceDijkstra.cost(w, s, t);
                if (Double.isInfinite(ref)) {
                    assertThat(set.found()).isFalse();
                    continue;
                }
                String ctx = "seed " + seed + " q " + q;
                assertThat(set.best().weight()).as(ctx).isCloseTo(ref, within(1e-9));
                assertThat(set.routes().size()).isLessThanOrEqualTo(params.maxRoutes());
                if (s == t) {
                    assertThat(set.routes()).hasSize(1);
                    continue;
                }
                List<Alternative> routes = set.routes();
                for (int i = 0; i < routes.size(); i++) {
                    EdgePath p = routes.get(i).path();
                    assertStartsAndEnds(g, p, s, t, ctx);
                    assertThat(routes.get(i).stretch()).as(ctx).isCloseTo(p.weight() / ref, within(1e-9));
                    assertThat(p.weight()).as(ctx).isLessThanOrEqualTo(params.maxStretch() * ref * (1 + 1e-9));
                    int[] nodes = p.nodes();
                    assertThat(Arrays.stream(nodes).distinct().count()).as(ctx + " loop").isEqualTo(nodes.length);
                    for (int j = 0; j < i; j++) {
                        EdgePath q2 = routes.get(j).path();
                        assertThat(sharedM(g, p, q2) / q2.lengthM()).as(ctx + " share")
                                .isLessThanOrEqualTo(params.maxShare() + 1e-9);
                    }
                    assertThat(routes.get(i).sharingWithBest()).isCloseTo(
                            Math.min(1, sharedM(g, p, routes.get(0).path()) / routes.get(0).lengthM()), within(1e-9));
                    if (i > 0) {
                        alternatives++;
                        assertThat(routes.get(i).locallyOptimal()).isTrue();
                        assertLocallyOptimal(w, check, p, routes.get(i).viaNode(), params.localOptimality() * ref,
                                ctx);
                    }
                }
            }
        }
        assertThat(alternatives).as("the property must be exercised").isGreaterThan(50);
    }

    @Test
    void bestRouteBetweenSnappedPointsCostsWhatTheRouterFinds() {
        for (long seed = 1; seed <= 20; seed++) {
            Graph g = TestGraphs.random(seed, 80, 3);
            FastestWeighting w = TestGraphs.fastest(g);
            AlternativeRoutes alt = new AlternativeRoutes(w, AlternativeParams.defaults());
            Router router = new Router(w, AlgorithmKind.DIJKSTRA);
            Random r = new Random(seed);
            for (int q = 0; q < 20; q++) {
                Snap a = new Snap(r.nextInt(g.edgeCount()), r.nextDouble(), 0, 0, 0, 0, 0);
                Snap b = q % 5 == 0 ? new Snap(a.edge(), r.nextDouble(), 0, 0, 0, 0, 0)
                        : new Snap(r.nextInt(g.edgeCount()), r.nextDouble(), 0, 0, 0, 0, 0);
                EdgePath best = router.route(a, b);
                AlternativeSet set = alt.find(a, b);
                if (best == null) {
                    assertThat(set.found()).isFalse();
                    continue;
                }
                assertThat(set.best().weight()).as("seed %d q %d", seed, q).isCloseTo(best.weight(), within(1e-9));
                for (Alternative x : set.routes()) {
                    assertThat(x.weight()).isLessThanOrEqualTo(1.4 * best.weight() * (1 + 1e-9) + 1e-9);
                    assertThat(alt.hasLoop(x.path())).isFalse();
                }
            }
        }
    }

    private static void assertStartsAndEnds(Graph g, EdgePath p, int s, int t, String ctx) {
        if (s == t) {
            return;
        }
        int[] nodes = p.nodes();
        assertThat(nodes[0]).as(ctx).isEqualTo(s);
        assertThat(nodes[nodes.length - 1]).as(ctx).isEqualTo(t);
        for (int i = 1; i < p.segments().size(); i++) {
            assertThat(g.source(p.segments().get(i).edge())).isEqualTo(g.target(p.segments().get(i - 1).edge()));
        }
    }

    /** Metres of p on roads (either direction) that q also drives; whole edges only (node-to-node queries). */
    private static double sharedM(Graph g, EdgePath p, EdgePath q) {
        Set<Long> roads = new HashSet<>();
        for (int e : q.edges()) {
            roads.add(road(g, e));
        }
        double shared = 0;
        for (int e : p.edges()) {
            if (roads.contains(road(g, e))) {
                shared += g.length(e);
            }
        }
        return shared;
    }

    private static long road(Graph g, int e) {
        long a = Math.min(g.source(e), g.target(e));
        long b = Math.max(g.source(e), g.target(e));
        return a * g.nodeCount() + b;
    }

    /** The stretch of cost T around the via node, clipped to the route, is no longer than a shortest path. */
    private static void assertLocallyOptimal(Weighting w, Router check, EdgePath p, int via, double window, String ctx) {
        double xv = 0;
        for (EdgePath.Segment s : p.segments()) {
            if (w.graph().source(s.edge()) == via) {
                break;
            }
            xv += w.weight(s.edge());
        }
        double a = Math.max(0, xv - window / 2);
        double b = Math.min(p.weight(), xv + window / 2);
        if (b - a < 1e-9) {
            return;
        }
        EdgePath shortest = check.route(pointAt(w, p, a), pointAt(w, p, b));
        assertThat(shortest.weight()).as(ctx + " T-test").isGreaterThanOrEqualTo((b - a) * (1 - 1e-6) - 1e-6);
    }

    private static Snap pointAt(Weighting w, EdgePath p, double cost) {
        double acc = 0;
        for (EdgePath.Segment s : p.segments()) {
            double we = w.weight(s.edge());
            if (acc + we >= cost) {
                return new Snap(s.edge(), Math.min(1, Math.max(0, (cost - acc) / we)), 0, 0, 0, 0, 0);
            }
            acc += we;
        }
        EdgePath.Segment last = p.segments().get(p.segments().size() - 1);
        return new Snap(last.edge(), 1, 0, 0, 0, 0, 0);
    }
}
