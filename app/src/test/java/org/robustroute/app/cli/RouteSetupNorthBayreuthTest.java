package org.robustroute.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.Random;
import java.util.function.IntPredicate;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.robustroute.app.NeudrossenfeldGraph;
import org.robustroute.graph.FastestWeighting;
import org.robustroute.graph.Graph;
import org.robustroute.graph.ShortestWeighting;
import org.robustroute.graph.StronglyConnectedComponents;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.index.LocationIndex;
import org.robustroute.graph.routing.LandmarkConfig;
import org.robustroute.graph.routing.Landmarks;
import org.robustroute.graph.routing.LowerBoundSpeeds;
import org.robustroute.graph.routing.RoutingConfig;
import org.robustroute.graph.routing.Snap;
import org.robustroute.graph.rules.RuleVerdicts;
import org.robustroute.graph.rules.RulesWeighting;
import org.robustroute.robustness.Conditions;
import org.robustroute.robustness.ConditionsWeighting;
import org.robustroute.robustness.config.VehicleLoader;
import org.robustroute.graph.routing.AdmissibilityReference;

/**
 * What the route command works out before its search, on the real grid graph of North Bayreuth east of
 * Neudrossenfeld, is what the walks over every node and edge id gave: the largest strongly connected component
 * (found over merged grid regions), the destination-only edges opened for placing the ends (explicit edges
 * only), the snaps of the index for the given points (grid edges found from the cell arithmetic) and the
 * landmarks' admissibility check (one grid edge per kind where the weighting allows it).
 */
class RouteSetupNorthBayreuthTest {
    static NeudrossenfeldGraph fixture;
    static Graph g;
    static RoutingConfig rc;
    static List<RuleVerdicts> verdicts;

    @BeforeAll
    static void build() {
        fixture = NeudrossenfeldGraph.get();
        g = fixture.graph;
        assertThat(g.terrainCells()).isNotNull();
        rc = RoutingConfig.load(fixture.config);
        verdicts = List.of(new RuleVerdicts(g, VehicleLoader.load(fixture.config, "radar-truck").roadRules()),
                new RuleVerdicts(g, VehicleLoader.load(fixture.config, "tracked-carrier").roadRules()));
    }

    private static FastestWeighting fastest(double offRoadKmh) {
        return new FastestWeighting(g, fixture.speeds, rc.topSpeedKmh(), offRoadKmh);
    }

    @Test
    void largestComponentOverGridRegionsIsTarjansOverEveryCell() {
        assertThat(StronglyConnectedComponents.largestMask(g, e -> true))
                .containsExactly(StronglyConnectedComponents.of(g).largestMask());
        for (RuleVerdicts v : verdicts) {
            IntPredicate open = e -> v.verdict(e) != RuleVerdicts.CLOSED;
            boolean[] want = StronglyConnectedComponents.of(g, open).largestMask();
            int kept = 0;
            for (boolean b : want) {
                kept += b ? 1 : 0;
            }
            assertThat(kept).as("the largest component holds most nodes").isGreaterThan(g.liveNodeCount() / 2);
            assertThat(StronglyConnectedComponents.largestMask(g, open)).containsExactly(want);
        }
    }

    @Test
    void aLoneCellIsACellWithoutEdgesOutsideTheLargestComponent() {
        int want = -1;
        int[] buf = new int[g.maxDegree()];
        for (int n = g.explicitNodeCount(); n < g.nodeCount() && want < 0; n++) {
            if (g.isNode(n) && g.outEdges(n, buf) == 0 && g.inEdges(n, buf) == 0) {
                want = n;
            }
        }
        assertThat(StronglyConnectedComponents.loneCell(g)).isEqualTo(want);
        if (want >= 0) {
            assertThat(StronglyConnectedComponents.of(g).largestMask()[want]).isFalse();
        }
    }

    @Test
    void placingTheEndsOpensEveryDestinationOnlyEdgeAndNothingClosed() {
        int destinations = 0;
        for (RuleVerdicts v : verdicts) {
            RulesWeighting placing = new RulesWeighting(fastest(rc.offRoadSpeedKmh()), v).withAllDestinationsOpen();
            for (int e = 0; e < g.edgeCount(); e++) {
                if (g.isEdge(e)) {
                    assertThat(placing.allowed(e)).as("edge %d", e).isEqualTo(v.verdict(e) != RuleVerdicts.CLOSED);
                    destinations += v.verdict(e) == RuleVerdicts.DESTINATION ? 1 : 0;
                }
            }
        }
        assertThat(destinations).as("destination-only roads in the area").isPositive();
    }

    @Test
    void snapsOfTheIndexForGivenPointsAreThoseOfTheFullIndex() {
        LocationIndex full = new LocationIndex(g);
        Random r = new Random(8);
        RulesWeighting placing = new RulesWeighting(fastest(rc.offRoadSpeedKmh()), verdicts.get(0))
                .withAllDestinationsOpen();
        IntPredicate open = e -> placing.weight(e) < Double.POSITIVE_INFINITY;
        IntPredicate roads = e -> e < g.explicitEdgeCount();
        int onGrid = 0;
        for (int trial = 0; trial < 12; trial++) {
            double[] pts = new double[6];
            for (int i = 0; i < pts.length; i += 2) {
                // the area and 300 m around it
                pts[i] = 49.987 + 0.036 * r.nextDouble();
                pts[i + 1] = 11.516 + 0.048 * r.nextDouble();
            }
            double radius = trial % 2 == 0 ? rc.snapMaxDistanceM() : 30 + 200 * r.nextDouble();
            LocationIndex part = LocationIndex.forSnaps(g, radius, pts);
            for (int i = 0; i < pts.length; i += 2) {
                for (IntPredicate f : List.of(open, roads)) {
                    Snap want = full.snap(pts[i], pts[i + 1], radius, f);
                    assertThat(part.snap(pts[i], pts[i + 1], radius, f)).isEqualTo(want);
                    onGrid += want != null && want.edge() >= g.explicitEdgeCount() ? 1 : 0;
                }
            }
        }
        assertThat(onGrid).as("snaps onto grid edges").isGreaterThan(10);
    }

    @Test
    void admissibilityIsThatOfEveryEdge() {
        LowerBoundSpeeds bound = LandmarkConfig.load(fixture.config).speeds();
        Landmarks l = new Landmarks(new int[]{0}, new int[2 * g.nodeCount()], bound);
        ConditionsWeighting conditions = new ConditionsWeighting(g, fixture.speeds,
                Conditions.load(fixture.config, "radar-truck", "dry-summer", null));
        Weighting fast = fastest(rc.offRoadSpeedKmh());
        Weighting tooFast = fastest(bound.offRoadKmh() * 1.01);
        List<Weighting> all = List.of(fast, tooFast, new ShortestWeighting(fast), new RulesWeighting(fast,
                verdicts.get(0)), new RulesWeighting(tooFast, verdicts.get(1)).withAllDestinationsOpen(), conditions);
        int admitted = 0;
        for (Weighting w : all) {
            boolean want = AdmissibilityReference.everyEdge(w, bound);
            assertThat(l.admits(w)).as(w.name()).isEqualTo(want);
            admitted += want ? 1 : 0;
        }
        assertThat(admitted).as("all but the two too fast").isEqualTo(all.size() - 2);
    }
}
