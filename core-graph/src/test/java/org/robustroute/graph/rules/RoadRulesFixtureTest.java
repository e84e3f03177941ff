package org.robustroute.graph.rules;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.FastestWeighting;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Progress;
import org.robustroute.graph.ShortestWeighting;
import org.robustroute.graph.StronglyConnectedComponents;
import org.robustroute.graph.TestGraphs;
import org.robustroute.graph.osm.ImportResult;
import org.robustroute.graph.osm.OsmImporter;
import org.robustroute.graph.osm.RoadConfig;
import org.robustroute.graph.routing.AlgorithmKind;
import org.robustroute.graph.routing.EdgePath;
import org.robustroute.graph.routing.Router;
import org.robustroute.graph.routing.Snap;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

/** The road rules on the hand-written fixtures testdata/osm/rules-*.osm, imported and routed end to end. */
class RoadRulesFixtureTest {

    static Graph graph(String name) {
        Path p = Path.of(System.getProperty("robustroute.root"), "testdata", "osm", name);
        ImportResult r = OsmImporter.importFile(p, RoadConfig.load(), Progress.NONE);
        return r.graph();
    }

    static int node(Graph g, double lat, double lon) {
        for (int n = 0; n < g.nodeCount(); n++) {
            if (g.baseNode(n) == n && Math.abs(g.lat(n) - lat) < 1e-9 && Math.abs(g.lon(n) - lon) < 1e-9) {
                return n;
            }
        }
        throw new AssertionError("no node at " + lat + "," + lon);
    }

    static RulesWeighting rules(Graph g, VehicleProfile v) {
        return new RulesWeighting(metres(g), new RuleVerdicts(g, v));
    }

    static ShortestWeighting metres(Graph g) {
        return new ShortestWeighting(new FastestWeighting(g, RoadConfig.load(), 90, 30));
    }

    /** @return the OSM ways the route drives, in order, repeats of one way merged */
    static List<Long> ways(EdgePath p) {
        List<Long> out = new ArrayList<>();
        for (EdgePath.Segment s : p.segments()) {
            long w = p.graph().osmWayId(s.edge());
            if (out.isEmpty() || out.get(out.size() - 1) != w) {
                out.add(w);
            }
        }
        return out;
    }

    static EdgePath route(RulesWeighting w, int from, int to, AlgorithmKind kind) {
        return new Router(w, kind).route(from, to);
    }

    @Test
    void turnsFixtureStaysStronglyConnected() {
        Graph g = graph("rules-turns.osm");
        assertThat(g.turnCopyCount()).isPositive();
        assertThat(StronglyConnectedComponents.of(g).count()).isEqualTo(1);
    }

    // ------------------------------------------------------------------ turns (rules-turns.osm)

    static final double[] X = {50.0, 11.5};
    static final double[] W_END = {50.0, 11.4986};
    static final double[] N1_END = {50.0010794, 11.5};
    static final double[] S1_END = {49.9991, 11.5};
    static final double[] N2_END = {50.0008094, 11.5021};
    static final double[] S2_END = {49.9990106, 11.5021};
    static final double[] E_END = {50.0, 11.50392};

    static List<Long> turnRoute(VehicleProfile v, double[] a, double[] b, AlgorithmKind kind) {
        Graph g = TURNS;
        EdgePath p = route(rules(g, v), node(g, a[0], a[1]), node(g, b[0], b[1]), kind);
        assertThat(p).as("route").isNotNull();
        return ways(p);
    }

    static final Graph TURNS = graph("rules-turns.osm");

    @ParameterizedTest
    @EnumSource(AlgorithmKind.class)
    void noLeftTurnViaNodeIsAvoidedByAUTurnAtTheNearestArmEnd(AlgorithmKind kind) {
        // truck: 903 (no_right_turn from 32 to 31) has except=hgv, so the U-turn on the north arm serves
        assertThat(turnRoute(Profiles.truck(15, 2.9), S1_END, W_END, kind)).containsExactly(33L, 32L, 31L);
        // car: 903 binds it, so it turns round at Y instead (150 m arm each way)
        assertThat(turnRoute(Profiles.car(), S1_END, W_END, kind)).containsExactly(33L, 34L, 31L);
    }

    @ParameterizedTest
    @EnumSource(AlgorithmKind.class)
    void onlyRightTurnViaNodeAllowsNoOtherWayOn(AlgorithmKind kind) {
        assertThat(turnRoute(Profiles.truck(15, 2.9), W_END, N1_END, kind)).containsExactly(31L, 33L, 32L);
    }

    @ParameterizedTest
    @EnumSource(AlgorithmKind.class)
    void noLeftTurnViaWayBansTheWholeSequence(AlgorithmKind kind) {
        // 33 -> 34 -> 35 is banned; the U-turn on the south arm 36 of Y is the cheapest way round (560 m)
        assertThat(turnRoute(Profiles.truck(15, 2.9), S1_END, N2_END, kind)).containsExactly(33L, 34L, 36L, 35L);
    }

    @ParameterizedTest
    @EnumSource(AlgorithmKind.class)
    void onlyRightTurnViaWayForcesTheTurnAfterTheViaWay(AlgorithmKind kind) {
        // 35 -> 34 must go on to 32; entering 34 from 36 instead is free
        assertThat(turnRoute(Profiles.car(), N2_END, W_END, kind)).containsExactly(35L, 36L, 34L, 31L);
        assertThat(turnRoute(Profiles.truck(15, 2.9), N2_END, W_END, kind)).containsExactly(35L, 36L, 34L, 31L);
    }

    @Test
    void restrictionForOtherVehiclesIsIgnoredAndRestrictionHgvBindsOnlyTrucks() {
        assertThat(turnRoute(Profiles.truck(15, 2.9), S2_END, E_END, AlgorithmKind.DIJKSTRA))
                .as("restriction:bicycle").containsExactly(36L, 37L);
        assertThat(turnRoute(Profiles.car(), E_END, S2_END, AlgorithmKind.DIJKSTRA)).containsExactly(37L, 36L);
        assertThat(turnRoute(Profiles.truck(15, 2.9), E_END, S2_END, AlgorithmKind.DIJKSTRA))
                .as("restriction:hgv").containsExactly(37L, 35L, 36L);
        assertThat(TURNS.metadata()).containsEntry("rules.restriction.read", "7")
                .containsEntry("rules.restriction.applied", "6")
                .containsEntry("rules.restriction.for_other_vehicles", "1");
    }

    @Test
    void withoutTheRulesWeightingTheExpandedGraphGivesTheUnrestrictedRoutes() {
        Graph g = TURNS;
        EdgePath p = new Router(metres(g), AlgorithmKind.DIJKSTRA).route(node(g, S1_END[0], S1_END[1]),
                node(g, W_END[0], W_END[1]));
        assertThat(ways(p)).containsExactly(33L, 31L);
    }

    @Test
    void bannedTurnIsExplainedWithTheRelation() {
        Graph g = TURNS;
        RulesWeighting w = rules(g, Profiles.car());
        List<String> why = new ArrayList<>();
        for (int e = 0; e < g.edgeCount(); e++) {
            if (!w.allowed(e)) {
                why.add(w.explain(e));
            }
        }
        assertThat(why).contains("no_left_turn (turn restriction, relation 901) on way 31",
                "no_right_turn (turn restriction, relation 903) on way 31");
    }

    // ------------------------------------------------------------------ limits (rules-bridge.osm)

    static final Graph BRIDGE = graph("rules-bridge.osm");

    static List<Long> bridgeRoute(VehicleProfile v, double[] a, double[] b) {
        Graph g = BRIDGE;
        return ways(route(rules(g, v), node(g, a[0], a[1]), node(g, b[0], b[1]), AlgorithmKind.BIDIJKSTRA));
    }

    @Test
    void bridgeBelowTheVehicleMassIsAvoidedAndTheDetourTaken() {
        double[] a = {50.0, 11.5};
        double[] b = {50.0, 11.504};
        assertThat(bridgeRoute(Profiles.truck(15, 2.9), a, b)).containsExactly(10L, 13L, 12L);
        assertThat(bridgeRoute(Profiles.truck(3.5, 2.9), a, b)).containsExactly(10L, 11L, 12L);
    }

    @Test
    void underpassOf32mBlocksA35mVehicleButNotA29mOne() {
        double[] a = {50.0, 11.504};
        double[] b = {50.0, 11.506};
        assertThat(bridgeRoute(Profiles.truck(15, 3.5), a, b)).containsExactly(15L);
        assertThat(bridgeRoute(Profiles.truck(15, 2.9), a, b)).containsExactly(14L);
    }

    @Test
    void closedEdgeSaysWhyInWordsAndOpenLimitsShowTheirMargin() {
        Graph g = BRIDGE;
        int bridge = -1;
        int underpass = -1;
        for (int e = 0; e < g.edgeCount(); e++) {
            bridge = g.osmWayId(e) == 11 ? e : bridge;
            underpass = g.osmWayId(e) == 14 ? e : underpass;
        }
        assertThat(rules(g, Profiles.truck(15, 3.5)).explain(bridge))
                .isEqualTo("maxweight 7.5 t < vehicle 15 t on way 11");
        assertThat(rules(g, Profiles.truck(15, 3.5)).explain(underpass))
                .isEqualTo("maxheight 3.2 m < vehicle 3.5 m on way 14");
        assertThat(rules(g, Profiles.truck(3.5, 2.9)).explain(bridge)).isEmpty();
        assertThat(new RuleVerdicts(g, Profiles.truck(3.5, 2.9)).limits(bridge))
                .containsExactly("maxweight 7.5 t, vehicle 3.5 t");
    }

    // ------------------------------------------------------------------ barriers (rules-bollard.osm)

    static final Graph BOLLARD = graph("rules-bollard.osm");

    @Test
    void bollardSplitsItsWayAndNoRoutePassesIt() {
        Graph g = BOLLARD;
        int bollard = node(g, 50.0, 11.502);
        RulesWeighting w = rules(g, Profiles.truck(15, 2.9));
        assertThat(ways(route(w, node(g, 50.0, 11.5), node(g, 50.0, 11.504), AlgorithmKind.ASTAR)))
                .containsExactly(20L, 21L, 20L);
        EdgePath toBollard = route(w, node(g, 50.0, 11.5), bollard, AlgorithmKind.ASTAR);
        assertThat(ways(toBollard)).as("a route may end at the bollard").containsExactly(20L);
        assertThat(toBollard.lengthM()).isBetween(140.0, 145.0);
        List<String> why = new ArrayList<>();
        for (int e = 0; e < g.edgeCount(); e++) {
            if (!w.allowed(e)) {
                why.add(w.explain(e));
            }
        }
        assertThat(why).containsOnly("barrier=bollard at node 3 on way 20",
                "barrier=gate with access=private at node 11 on way 23",
                "reachable only over roads closed to truck on way 23");
    }

    @Test
    void liftGateIsPassableAndPrivateGateNeedsThePrivatePermit() {
        Graph g = BOLLARD;
        int from = node(g, 50.0, 11.504);
        int to = node(g, 50.0, 11.508);
        assertThat(route(rules(g, Profiles.truck(15, 2.9)), from, to, AlgorithmKind.DIJKSTRA)).isNull();
        assertThat(ways(route(rules(g, Profiles.truckWith(AccessValue.PRIVATE)), from, to, AlgorithmKind.DIJKSTRA)))
                .containsExactly(22L, 23L);
    }

    // ------------------------------------------------------------------ destination (rules-destination.osm)

    @Test
    void destinationStreetsAreUsedOnlyAtTheEndsOfARoute() {
        Graph g = graph("rules-destination.osm");
        RulesWeighting w = rules(g, Profiles.truck(15, 2.9));
        int firstOf40 = edgeOf(g, 40, node(g, 50.0, 11.5));
        int lastOf40 = -1;
        int to7 = -1;
        for (int e = 0; e < g.edgeCount(); e++) {
            if (g.osmWayId(e) == 40 && g.target(e) == node(g, 50.0, 11.505)) {
                lastOf40 = e;
            }
            if (g.osmWayId(e) == 43 && g.target(e) == node(g, 49.999, 11.503)) {
                to7 = e;
            }
        }
        Snap start = Snap.atSource(g, firstOf40);
        Snap end4 = new Snap(lastOf40, 1, 50.0, 11.505, 50.0, 11.505, 0);
        Snap end7 = new Snap(to7, 1, 49.999, 11.503, 49.999, 11.503, 0);
        assertThat(ways(new Router(w.withEnds(firstOf40, lastOf40), AlgorithmKind.BIASTAR).route(start, end4)))
                .as("through traffic keeps to the main road").containsExactly(40L);
        assertThat(ways(new Router(w.withEnds(firstOf40, to7), AlgorithmKind.BIASTAR).route(start, end7)))
                .containsExactly(40L, 41L, 43L);
        assertThat(ways(new Router(metres(g), AlgorithmKind.BIASTAR).route(start, end4)))
                .as("without the rules the short cut is taken").containsExactly(40L, 41L, 42L);
    }

    static int edgeOf(Graph g, long way, int from) {
        for (int e : TestGraphs.outEdges(g, from)) {
            if (g.osmWayId(e) == way) {
                return e;
            }
        }
        throw new AssertionError("no edge of way " + way + " leaves node " + from);
    }
}
