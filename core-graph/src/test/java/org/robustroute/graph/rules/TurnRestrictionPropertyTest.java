package org.robustroute.graph.rules;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.PriorityQueue;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.EdgeAttributes;
import org.robustroute.graph.Graph;
import org.robustroute.graph.RiskWeighting;
import org.robustroute.graph.GraphBuilder;
import org.robustroute.graph.NodeKind;
import org.robustroute.graph.RoadClass;
import org.robustroute.graph.TestGraphs;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.alt.Alternative;
import org.robustroute.graph.alt.AlternativeParams;
import org.robustroute.graph.alt.AlternativeRoutes;
import org.robustroute.graph.alt.AlternativeSet;
import org.robustroute.graph.alt.ParetoRoute;
import org.robustroute.graph.alt.ParetoRoutes;
import org.robustroute.graph.routing.Snap;
import org.robustroute.graph.routing.AlgorithmKind;
import org.robustroute.graph.routing.LandmarkAStar;
import org.robustroute.graph.routing.Landmarks;
import org.robustroute.graph.routing.LowerBoundSpeeds;
import org.robustroute.graph.routing.EdgePath;
import org.robustroute.graph.routing.Router;

/**
 * Every search honours random turn bans on random graphs: the routing algorithms, the router and the alternatives
 * on the turn-expanded graph give exactly the distance of a brute-force search over (node, last edges) states of
 * the original graph, which checks every window of the driven edge sequence against the bans that bind the
 * vehicle; and no route they return drives a banned sequence. Seeded, so a failure repeats.
 */
class TurnRestrictionPropertyTest {
    static final int ROUNDS = 120;

    /** Weight = length: exact sums make distances comparable to the millimetre. */
    record Metres(Graph graph) implements Weighting {
        @Override
        public double weight(int edge) {
            return graph.length(edge);
        }

        @Override
        public double minWeightPerMetre() {
            return 1;
        }

        @Override
        public String name() {
            return "metres";
        }
    }

    /** The rules weighting with a risk per edge that differs from its length, so the front has several routes. */
    record Risky(RulesWeighting rules) implements RiskWeighting {
        @Override
        public Graph graph() {
            return rules.graph();
        }

        @Override
        public double weight(int edge) {
            return rules.weight(edge);
        }

        @Override
        public double risk(int edge) {
            long way = graph().osmWayId(edge);
            return rules.allowed(edge) ? (way % 7) * 0.01 : Double.POSITIVE_INFINITY;
        }

        @Override
        public double minWeightPerMetre() {
            return 1;
        }

        @Override
        public String name() {
            return "risky";
        }
    }

    /** A random road graph: mostly two-way stretches (one way id per stretch), some one-way. */
    static Graph randomGraph(Random r) {
        GraphBuilder b = new GraphBuilder();
        int n = 4 + r.nextInt(20);
        for (int i = 0; i < n; i++) {
            b.addNode(50 + 0.01 * r.nextDouble(), 11.5 + 0.015 * r.nextDouble(), Float.NaN, NodeKind.ROAD);
        }
        EdgeAttributes a = new EdgeAttributes();
        int stretches = n + r.nextInt(2 * n);
        for (int k = 0; k < stretches; k++) {
            int s = r.nextInt(n);
            int t = r.nextInt(n);
            if (s == t) {
                continue;
            }
            a.reset();
            a.roadClass = RoadClass.RESIDENTIAL;
            a.osmWayId = 1000 + k;
            b.addEdge(s, t, a, null);
            if (r.nextInt(5) != 0) {
                b.addEdge(t, s, a, null);
            }
        }
        return b.build();
    }

    /** Whom a random ban binds: everyone, hgv only, motorcar only, or everyone except hgv. */
    enum Binds { ALL, HGV, MOTORCAR, EXCEPT_HGV }

    record Ban(int[] edges, Binds binds) {
        boolean bindsTruck() {
            return binds == Binds.ALL || binds == Binds.HGV;
        }
    }

    static List<Ban> randomBans(Graph g, Random r) {
        List<Ban> bans = new ArrayList<>();
        int count = g.edgeCount() == 0 ? 0 : r.nextInt(16);
        for (int i = 0; i < count; i++) {
            int len = 2 + (r.nextInt(3) == 0 ? 1 + r.nextInt(2) : 0);
            if (r.nextBoolean()) {
                // a window of a shortest path, so that the ban changes some distances
                EdgePath sp = new Router(new Metres(g), AlgorithmKind.DIJKSTRA).route(r.nextInt(g.nodeCount()),
                        r.nextInt(g.nodeCount()));
                if (sp != null && sp.edges().length >= len) {
                    int from = r.nextInt(sp.edges().length - len + 1);
                    bans.add(new Ban(Arrays.copyOfRange(sp.edges(), from, from + len),
                            Binds.values()[r.nextInt(Binds.values().length)]));
                    continue;
                }
            }
            int[] seq = new int[len];
            seq[0] = r.nextInt(g.edgeCount());
            boolean ok = true;
            for (int j = 1; j < len && ok; j++) {
                int[] out = TestGraphs.outEdges(g, g.target(seq[j - 1]));
                ok = out.length > 0;
                if (ok) {
                    seq[j] = out[r.nextInt(out.length)];
                }
            }
            if (ok) {
                bans.add(new Ban(seq, Binds.values()[r.nextInt(Binds.values().length)]));
            }
        }
        return bans;
    }

    static List<TurnBan> toTurnBans(List<Ban> bans, RoadRules.Builder table) {
        List<TurnBan> out = new ArrayList<>();
        for (int i = 0; i < bans.size(); i++) {
            Ban b = bans.get(i);
            List<RoadRules.Item> items = new ArrayList<>();
            items.add(RoadRules.Item.of(RoadRules.TURN, table.string("no_left_turn"), 0, 5000 + i));
            if (b.binds() == Binds.HGV || b.binds() == Binds.MOTORCAR) {
                String c = b.binds() == Binds.HGV ? "hgv" : "motorcar";
                items.add(RoadRules.Item.of(RoadRules.TURN_FOR, table.string(c), 0, 5000 + i));
            }
            if (b.binds() == Binds.EXCEPT_HGV) {
                items.add(RoadRules.Item.of(RoadRules.TURN_EXCEPT, table.string("hgv"), 0, 5000 + i));
            }
            out.add(new TurnBan(b.edges(), items));
        }
        return out;
    }

    /** Brute force: Dijkstra over (node, last L-1 edges) of the original graph; +Infinity when unreachable. */
    static double reference(Graph g, List<int[]> banned, int s, int t) {
        int keep = 0;
        for (int[] b : banned) {
            keep = Math.max(keep, b.length - 1);
        }
        Map<List<Integer>, Double> dist = new HashMap<>();
        PriorityQueue<Object[]> q = new PriorityQueue<>((x, y) -> Double.compare((double) x[0], (double) y[0]));
        List<Integer> start = new ArrayList<>(List.of(s));
        dist.put(start, 0.0);
        q.add(new Object[]{0.0, start});
        while (!q.isEmpty()) {
            Object[] top = q.poll();
            double d = (double) top[0];
            @SuppressWarnings("unchecked")
            List<Integer> state = (List<Integer>) top[1];
            if (d > dist.get(state)) {
                continue;
            }
            int v = state.get(0);
            if (v == t) {
                return d;
            }
            for (int f : TestGraphs.outEdges(g, v)) {
                List<Integer> seq = new ArrayList<>(state.subList(1, state.size()));
                seq.add(f);
                if (endsWithBan(seq, banned)) {
                    continue;
                }
                List<Integer> next = new ArrayList<>();
                next.add(g.target(f));
                next.addAll(seq.subList(Math.max(0, seq.size() - keep), seq.size()));
                double nd = d + g.length(f);
                if (nd < dist.getOrDefault(next, Double.POSITIVE_INFINITY)) {
                    dist.put(next, nd);
                    q.add(new Object[]{nd, next});
                }
            }
        }
        return Double.POSITIVE_INFINITY;
    }

    static boolean endsWithBan(List<Integer> seq, List<int[]> banned) {
        for (int[] b : banned) {
            if (b.length <= seq.size()) {
                boolean match = true;
                for (int i = 0; i < b.length && match; i++) {
                    match = seq.get(seq.size() - b.length + i) == b[i];
                }
                if (match) {
                    return true;
                }
            }
        }
        return false;
    }

    /** @return true when the route, in original edge ids, drives no banned sequence */
    static boolean drivesNoBan(Graph expanded, EdgePath p, List<int[]> banned) {
        List<Integer> seq = new ArrayList<>();
        for (EdgePath.Segment s : p.segments()) {
            seq.add(expanded.baseEdge(s.edge()));
            if (endsWithBan(seq, banned)) {
                return false;
            }
        }
        return true;
    }

    static double pathMetres(EdgePath p) {
        return Arrays.stream(p.edges()).mapToDouble(e -> p.graph().length(e)).sum();
    }

    @Test
    void everyAlgorithmTheRouterAndTheAlternativesMatchTheBruteForceTurnSearch() {
        Random r = new Random(20261215);
        int checked = 0;
        int restrictedDiffers = 0;
        for (int round = 0; round < ROUNDS; round++) {
            Graph g = randomGraph(r);
            List<Ban> bans = randomBans(g, r);
            RoadRules.Builder table = new RoadRules.Builder(g.rules());
            Graph x = TurnExpansion.apply(g, toTurnBans(bans, table), table);
            if (round % 2 == 0) {
                // landmarks on the expanded graph: alt and bialt then search with the landmark bound through the
                // turn-state copies (the other rounds they fall back to the geodesic bound)
                x.attachLandmarks(Landmarks.compute(x, LowerBoundSpeeds.of(90, 30, TestGraphs.speeds()), 4, null));
            }
            // original nodes and their edges keep their ids in the expanded graph
            for (int e = 0; e < g.edgeCount(); e++) {
                assertThat(x.source(e)).isEqualTo(g.source(e));
                assertThat(x.baseNode(x.target(e))).isEqualTo(g.target(e));
            }
            for (boolean truck : new boolean[]{true, false}) {
                VehicleProfile v = truck ? Profiles.truck(15, 2.9) : Profiles.car();
                List<int[]> binding = new ArrayList<>();
                for (Ban b : bans) {
                    boolean binds = truck ? b.bindsTruck() : b.binds() != Binds.HGV;
                    if (binds) {
                        binding.add(b.edges());
                    }
                }
                RulesWeighting w = new RulesWeighting(new Metres(x), new RuleVerdicts(x, v));
                if (x.landmarks() != null) {
                    assertThat(new LandmarkAStar(w).usesLandmarks()).as("landmarks admit the rules weighting").isTrue();
                }
                for (int q = 0; q < 6; q++) {
                    int s = r.nextInt(g.nodeCount());
                    int t = r.nextInt(g.nodeCount());
                    if (!bans.isEmpty() && r.nextBoolean()) {
                        // from the start of a ban to its end, where the ban matters most
                        int[] b = bans.get(r.nextInt(bans.size())).edges();
                        s = g.source(b[0]);
                        t = g.target(b[b.length - 1]);
                    }
                    double ref = reference(g, binding, s, t);
                    double free = reference(g, List.of(), s, t);
                    restrictedDiffers += ref != free ? 1 : 0;
                    for (AlgorithmKind kind : AlgorithmKind.values()) {
                        EdgePath p = new Router(w, kind).route(s, t);
                        String what = "round " + round + " " + kind + " " + s + "->" + t + (truck ? " truck" : " car");
                        if (Double.isInfinite(ref)) {
                            assertThat(p).as(what).isNull();
                            continue;
                        }
                        assertThat(p).as(what).isNotNull();
                        assertThat(p.weight()).as(what).isCloseTo(ref, within(1e-6));
                        assertThat(pathMetres(p)).as(what).isCloseTo(ref, within(1e-6));
                        assertThat(drivesNoBan(x, p, binding)).as(what).isTrue();
                        checked++;
                    }
                    if (s != t && TestGraphs.outEdges(g, s).length > 0 && TestGraphs.outEdges(g, t).length > 0) {
                        // the Pareto front and via points run through the router: every route keeps the bans
                        Snap a = Snap.atSource(x, TestGraphs.outEdges(x, s)[0]);
                        Snap b = Snap.atSource(x, TestGraphs.outEdges(x, t)[0]);
                        for (ParetoRoute pr : new ParetoRoutes(new Risky(w)).front(a, b)) {
                            assertThat(drivesNoBan(x, pr.path(), binding)).as("Pareto route, round %d", round).isTrue();
                        }
                        EdgePath via = new Router(w, AlgorithmKind.BIASTAR).routeVia(List.of(a, b, a));
                        if (via != null) {
                            for (EdgePath leg : new Router(w, AlgorithmKind.BIASTAR).routeLegs(List.of(a, b, a))) {
                                assertThat(drivesNoBan(x, leg, binding)).as("via leg, round %d", round).isTrue();
                            }
                        }
                    }
                    AlternativeSet alts = new AlternativeRoutes(w, AlternativeParams.defaults()).find(s, t);
                    if (Double.isInfinite(ref)) {
                        assertThat(alts.found()).isFalse();
                        continue;
                    }
                    assertThat(alts.best().weight()).as("best alternative, round %d", round).isCloseTo(ref, within(1e-6));
                    for (Alternative a : alts.routes()) {
                        assertThat(drivesNoBan(x, a.path(), binding)).as("alternative, round %d", round).isTrue();
                        assertThat(a.weight()).isGreaterThanOrEqualTo(ref - 1e-6);
                    }
                }
            }
        }
        assertThat(checked).isGreaterThan(1000);
        assertThat(restrictedDiffers).as("queries where a ban changed the distance").isGreaterThan(30);
    }
}
