package org.robustroute.robustness.sim;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.EnumSet;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.PriorityQueue;
import java.util.Random;
import java.util.Set;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import net.jqwik.api.constraints.LongRange;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Progress;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.index.LocationIndex;
import org.robustroute.graph.routing.AlgorithmKind;
import org.robustroute.graph.routing.EdgePath;
import org.robustroute.graph.routing.Router;
import org.robustroute.graph.rules.AccessConfig;
import org.robustroute.graph.rules.AccessValue;
import org.robustroute.graph.rules.RoadRules;
import org.robustroute.graph.rules.RuleVerdicts;
import org.robustroute.graph.rules.RulesWeighting;
import org.robustroute.graph.rules.TurnBan;
import org.robustroute.graph.rules.TurnExpansion;

/**
 * Roadblock penalties honour turn bans: on random street grids with random bans (turn-expanded), the fast detour
 * search equals one Dijkstra per block, and the known-block penalty equals a brute-force search over
 * (node, last edges) states of the original grid with the block's edges closed and every banned sequence refused.
 */
class TurnBanSimulationTest {

    @Property(tries = 40)
    void penaltiesMatchTheBruteForceTurnSearchWithTheBlockClosed(
            @ForAll @LongRange(min = 1, max = 1_000_000) long seed, @ForAll @IntRange(min = 10, max = 60) int radiusM) {
        Graph g = SimTestGraphs.randomGrid(seed, 7, 110);
        Weighting open = SimTestGraphs.weighting(g);
        Random rnd = new Random(seed);
        List<int[]> bans = new ArrayList<>();
        for (int i = 0; i < 12; i++) {
            EdgePath sp = new Router(open, AlgorithmKind.DIJKSTRA).route(rnd.nextInt(g.nodeCount()),
                    rnd.nextInt(g.nodeCount()));
            int len = 2 + rnd.nextInt(2);
            if (sp != null && sp.edges().length >= len) {
                int from = rnd.nextInt(sp.edges().length - len + 1);
                bans.add(Arrays.copyOfRange(sp.edges(), from, from + len));
            }
        }
        RoadRules.Builder table = new RoadRules.Builder(g.rules());
        List<TurnBan> turnBans = new ArrayList<>();
        for (int i = 0; i < bans.size(); i++) {
            turnBans.add(new TurnBan(bans.get(i), List.of(RoadRules.Item.of(RoadRules.TURN,
                    table.string("no_straight_on"), 0, 7000 + i))));
        }
        Graph x = TurnExpansion.apply(g, turnBans, table);
        AccessConfig ac = AccessConfig.load();
        RuleVerdicts verdicts = new RuleVerdicts(x, ac.profile("truck", 15, 5, 2.9, 2.5, 8, Double.NaN,
                List.of("hgv"), EnumSet.noneOf(AccessValue.class), Set.of()));
        Weighting w = new RulesWeighting(SimTestGraphs.weighting(x), verdicts);
        int s = rnd.nextInt(g.nodeCount());
        int t = rnd.nextInt(g.nodeCount());
        EdgePath route = new Router(w, AlgorithmKind.DIJKSTRA).route(s, t);
        double d = reference(g, open, bans, Set.of(), s, t);
        if (route == null || route.isEmpty()) {
            assertThat(route == null).isEqualTo(Double.isInfinite(d));
            return;
        }
        assertThat(route.weight()).isCloseTo(d, within(1e-6));
        LocationIndex index = new LocationIndex(x);
        EdgeLocator locator = new EdgeLocator(index);
        SimulationSettings known = SimTestGraphs.settings(37, radiusM, PenaltyModel.KNOWN, DetourMethod.FAST, 1)
                .withMergeRuns(false);
        RouteSimulation fast = new RoadblockSimulator(w, locator, known).simulate(route, Progress.NONE);
        RouteSimulation naive = new RoadblockSimulator(w, locator, known.withMethod(DetourMethod.NAIVE))
                .simulate(route, Progress.NONE);
        FastMatchesNaiveTest.assertSame(fast.samples(), naive.samples());
        for (SampleResult r : fast.samples()) {
            Set<Integer> closed = new HashSet<>();
            for (int e : r.verdict().closedEdges()) {
                closed.add(x.baseEdge(e));
            }
            // as the simulator does: an end inside the block may still be left or entered along its own edge
            int[] edges = route.edges();
            if (inside(r, radiusM, g.lat(s), g.lon(s))) {
                closed.remove(x.baseEdge(edges[0]));
                closed.remove(g.reverseEdge(x.baseEdge(edges[0])));
            }
            if (inside(r, radiusM, g.lat(t), g.lon(t))) {
                closed.remove(x.baseEdge(edges[edges.length - 1]));
                closed.remove(g.reverseEdge(x.baseEdge(edges[edges.length - 1])));
            }
            double blocked = reference(g, open, bans, closed, s, t);
            if (Double.isInfinite(blocked)) {
                assertThat(r.verdict().cut()).as("cut at %.0f m", r.point().alongM()).isTrue();
            } else {
                assertThat(r.verdict().cut()).isFalse();
                assertThat(r.verdict().penalty()).as("penalty at %.0f m", r.point().alongM())
                        .isCloseTo(blocked - d, within(1e-3));
            }
        }
        SimulationSettings discovered = known.withModel(PenaltyModel.DISCOVERED);
        FastMatchesNaiveTest.assertSame(new RoadblockSimulator(w, locator, discovered).simulate(route, Progress.NONE)
                .samples(), new RoadblockSimulator(w, locator, discovered.withMethod(DetourMethod.NAIVE))
                .simulate(route, Progress.NONE).samples());
    }

    /**
     * Whether a route end lies in the block, by the block's own geometry (its local plane): the geodesic distance
     * differs from it by about 0.3 %, which decided a point 15.04 m from a 15 m block differently (jqwik seed 15,
     * radius 15: the reference kept the destination's edge closed and expected a cut the simulator rightly did not
     * make).
     */
    static boolean inside(SampleResult r, double radiusM, double lat, double lon) {
        return new CircleBlock(r.point().lat(), r.point().lon(), radiusM).contains(lat, lon);
    }

    @org.junit.jupiter.api.Test
    void aDestinationOnTheBlocksRimCountsAsInsideItAsTheSimulatorHasIt() {
        penaltiesMatchTheBruteForceTurnSearchWithTheBlockClosed(15, 15);
    }

    /** Dijkstra over (node, last edges) of the original graph, refusing closed edges and banned sequences. */
    static double reference(Graph g, Weighting w, List<int[]> banned, Set<Integer> closed, int s, int t) {
        Map<List<Integer>, Double> dist = new HashMap<>();
        PriorityQueue<Object[]> q = new PriorityQueue<>((a, b) -> Double.compare((double) a[0], (double) b[0]));
        List<Integer> start = List.of(s);
        dist.put(start, 0.0);
        q.add(new Object[]{0.0, start});
        int[] out = new int[g.maxDegree()];
        while (!q.isEmpty()) {
            Object[] top = q.poll();
            double dd = (double) top[0];
            @SuppressWarnings("unchecked")
            List<Integer> state = (List<Integer>) top[1];
            if (dd > dist.get(state)) {
                continue;
            }
            if (state.get(0) == t) {
                return dd;
            }
            int v = state.get(0);
            for (int fi = 0, fn = g.outEdges(v, out); fi < fn; fi++) {
                int f = out[fi];
                double c = w.weight(f);
                if (closed.contains(f) || !(c < Double.POSITIVE_INFINITY)) {
                    continue;
                }
                List<Integer> seq = new ArrayList<>(state.subList(1, state.size()));
                seq.add(f);
                boolean bannedHere = false;
                for (int[] b : banned) {
                    if (b.length <= seq.size()) {
                        boolean m = true;
                        for (int i = 0; i < b.length && m; i++) {
                            m = seq.get(seq.size() - b.length + i) == b[i];
                        }
                        bannedHere |= m;
                    }
                }
                if (bannedHere) {
                    continue;
                }
                List<Integer> next = new ArrayList<>();
                next.add(g.target(f));
                next.addAll(seq.subList(Math.max(0, seq.size() - 2), seq.size()));
                double nd = dd + c;
                if (nd < dist.getOrDefault(next, Double.POSITIVE_INFINITY)) {
                    dist.put(next, nd);
                    q.add(new Object[]{nd, next});
                }
            }
        }
        return Double.POSITIVE_INFINITY;
    }
}
