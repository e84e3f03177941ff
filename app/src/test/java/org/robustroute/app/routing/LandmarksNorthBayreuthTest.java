package org.robustroute.app.routing;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.Random;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.robustroute.app.NeudrossenfeldGraph;
import org.robustroute.graph.FastestWeighting;
import org.robustroute.graph.Graph;
import org.robustroute.graph.ShortestWeighting;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.routing.BidirectionalLandmarkAStar;
import org.robustroute.graph.routing.Dijkstra;
import org.robustroute.graph.routing.LandmarkAStar;
import org.robustroute.graph.routing.RoutingConfig;
import org.robustroute.graph.routing.SearchResult;
import org.robustroute.robustness.Conditions;
import org.robustroute.robustness.ConditionsWeighting;

/**
 * The landmarks prepared once at preprocessing serve every vehicle and weather of config/ on the real merged
 * graph, and the landmark searches give the plain Dijkstra's costs.
 */
class LandmarksNorthBayreuthTest {
    static Graph graph;

    @BeforeAll
    static void build() {
        graph = NeudrossenfeldGraph.get().graph;
        assertThat(graph.landmarks()).as("preprocessing attaches the landmarks of routing.yaml").isNotNull();
        assertThat(graph.landmarks().count()).isEqualTo(32);
    }

    private static Weighting weighting(String vehicle, String weather) {
        NeudrossenfeldGraph f = NeudrossenfeldGraph.get();
        if (vehicle.equals("fastest") || vehicle.equals("shortest")) {
            RoutingConfig rc = RoutingConfig.load(f.config);
            FastestWeighting fw = new FastestWeighting(graph, f.speeds, rc.topSpeedKmh(), rc.offRoadSpeedKmh());
            return vehicle.equals("fastest") ? fw : new ShortestWeighting(fw);
        }
        return new ConditionsWeighting(graph, f.speeds, Conditions.load(f.config, vehicle, weather, null));
    }

    @ParameterizedTest
    @CsvSource({"radar-truck, dry-summer", "radar-truck, after-rain", "tracked-carrier, frozen", "fastest, -",
            "shortest, -"})
    void landmarkSearchesAreAdmittedAndExactForEveryVehicleAndWeather(String vehicle, String weather) {
        Weighting w = weighting(vehicle, weather);
        LandmarkAStar alt = new LandmarkAStar(w);
        BidirectionalLandmarkAStar bialt = new BidirectionalLandmarkAStar(w);
        assertThat(alt.usesLandmarks()).as("admitted").isTrue();
        assertThat(bialt.usesLandmarks()).isTrue();
        Dijkstra reference = new Dijkstra(w);
        Random r = new Random(vehicle.hashCode() * 31L + weather.hashCode());
        int found = 0;
        int roads = graph.countNodes(org.robustroute.graph.NodeKind.ROAD);
        for (int q = 0; q < 20; q++) {
            // road nodes come first; every other pair joins two of them, where most vehicles can go
            int s = node(r, q % 2 == 0 ? roads : graph.nodeCount());
            int t = node(r, q % 2 == 0 ? roads : graph.nodeCount());
            SearchResult ref = reference.search(s, t);
            SearchResult a = alt.search(s, t);
            SearchResult b = bialt.search(s, t);
            assertThat(a.found()).as("%d->%d", s, t).isEqualTo(ref.found());
            assertThat(b.found()).as("%d->%d", s, t).isEqualTo(ref.found());
            if (ref.found()) {
                assertThat(a.weight()).as("alt %d->%d", s, t).isCloseTo(ref.weight(), within(1e-6));
                assertThat(b.weight()).as("bialt %d->%d", s, t).isCloseTo(ref.weight(), within(1e-6));
                found++;
            }
        }
        assertThat(found).isGreaterThanOrEqualTo(3);
    }

    /** @return a random id below the bound that is a node (an implicit terrain grid leaves some ids empty) */
    private static int node(Random r, int bound) {
        int n;
        do {
            n = r.nextInt(bound);
        } while (!graph.isNode(n));
        return n;
    }
}
