package org.robustroute.robustness.sim;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import java.util.Random;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import net.jqwik.api.constraints.LongRange;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Progress;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.index.LocationIndex;
import org.robustroute.graph.routing.EdgePath;

/** The exact fast method (A* on the backward tree with the clean-node exit) against one Dijkstra per block. */
class FastMatchesNaiveTest {

    @Property(tries = 60)
    void fastPenaltiesEqualOneDijkstraPerBlockOnRandomGraphs(@ForAll @LongRange(min = 1, max = 1_000_000) long seed,
                                                            @ForAll PenaltyModel model,
                                                            @ForAll @IntRange(min = 5, max = 80) int radiusM) {
        Graph g = SimTestGraphs.randomGrid(seed, 9, 110);
        Weighting w = SimTestGraphs.weighting(g);
        LocationIndex index = new LocationIndex(g);
        Random rnd = new Random(seed);
        EdgePath route = null;
        for (int attempt = 0; attempt < 20 && (route == null || route.lengthM() < 200); attempt++) {
            route = SimTestGraphs.route(w, index, lat(rnd), lon(rnd), lat(rnd), lon(rnd));
        }
        if (route == null || route.lengthM() < 200) {
            return; // disconnected draw; the property is about routes that exist
        }
        EdgeLocator locator = new EdgeLocator(index);
        // merging off so that every point is searched by both methods
        SimulationSettings fast = SimTestGraphs.settings(23, radiusM, model, DetourMethod.FAST, 1).withMergeRuns(false);
        RouteSimulation f = new RoadblockSimulator(w, locator, fast).simulate(route, Progress.NONE);
        RouteSimulation n = new RoadblockSimulator(w, locator, fast.withMethod(DetourMethod.NAIVE))
                .simulate(route, Progress.NONE);
        assertSame(f.samples(), n.samples());
    }

    @Property(tries = 30)
    void fastEqualsNaiveOnRoutesThroughViaPointsThatSplitEdges(@ForAll @LongRange(min = 1, max = 1_000_000) long seed,
                                                               @ForAll PenaltyModel model) {
        Graph g = SimTestGraphs.randomGrid(seed, 9, 110);
        Weighting w = SimTestGraphs.weighting(g);
        LocationIndex index = new LocationIndex(g);
        Random rnd = new Random(seed);
        List<org.robustroute.graph.routing.Snap> points = List.of(index.snap(lat(rnd), lon(rnd)),
                index.snap(lat(rnd), lon(rnd)), index.snap(lat(rnd), lon(rnd)));
        EdgePath route = new org.robustroute.graph.routing.Router(w, org.robustroute.graph.routing.AlgorithmKind.DIJKSTRA)
                .routeVia(points);
        if (route == null || route.isEmpty()) {
            return;
        }
        EdgeLocator locator = new EdgeLocator(index);
        SimulationSettings s = SimTestGraphs.settings(19, 30, model, DetourMethod.FAST, 2).withMergeRuns(false);
        RouteSimulation fast = new RoadblockSimulator(w, locator, s).simulate(route, Progress.NONE);
        RouteSimulation naive = new RoadblockSimulator(w, locator, s.withMethod(DetourMethod.NAIVE))
                .simulate(route, Progress.NONE);
        RouteSimulation merged = new RoadblockSimulator(w, locator, s.withMergeRuns(true))
                .simulate(route, Progress.NONE);
        assertSame(fast.samples(), naive.samples());
        assertSame(merged.samples(), fast.samples());
    }

    @Property(tries = 40)
    void discoveredIsNeverCheaperThanKnownForTheSameBlock(@ForAll @LongRange(min = 1, max = 1_000_000) long seed,
                                                         @ForAll @IntRange(min = 5, max = 80) int radiusM) {
        Graph g = SimTestGraphs.randomGrid(seed, 9, 110);
        Weighting w = SimTestGraphs.weighting(g);
        LocationIndex index = new LocationIndex(g);
        Random rnd = new Random(seed);
        EdgePath route = SimTestGraphs.route(w, index, lat(rnd), lon(rnd), lat(rnd), lon(rnd));
        if (route == null || route.isEmpty()) {
            return;
        }
        EdgeLocator locator = new EdgeLocator(index);
        SimulationSettings s = SimTestGraphs.settings(17, radiusM, PenaltyModel.KNOWN, DetourMethod.FAST, 1);
        RouteSimulation known = new RoadblockSimulator(w, locator, s).simulate(route, Progress.NONE);
        RouteSimulation disc = new RoadblockSimulator(w, locator, s.withModel(PenaltyModel.DISCOVERED))
                .simulate(route, Progress.NONE);
        for (int i = 0; i < known.samples().size(); i++) {
            BlockVerdict k = known.samples().get(i).verdict();
            BlockVerdict d = disc.samples().get(i).verdict();
            assertThat(d.penalty()).as("point %d", i).isGreaterThanOrEqualTo(k.penalty() - 1e-9);
            if (k.cut()) {
                assertThat(d.cut()).as("point %d", i).isTrue();
            }
        }
    }

    static void assertSame(List<SampleResult> fast, List<SampleResult> naive) {
        assertThat(fast).hasSameSizeAs(naive);
        for (int i = 0; i < fast.size(); i++) {
            BlockVerdict a = fast.get(i).verdict();
            BlockVerdict b = naive.get(i).verdict();
            assertThat(a.closedEdges()).as("closed edges at point %d", i).isEqualTo(b.closedEdges());
            assertThat(a.affected()).as("affected at point %d", i).isEqualTo(b.affected());
            assertThat(a.cut()).as("cut at point %d", i).isEqualTo(b.cut());
            if (!a.cut()) {
                // to the millisecond
                assertThat(a.penalty()).as("penalty at point %d", i).isCloseTo(b.penalty(), within(1e-3));
            }
            if (a.detour() != null) {
                // the fast detour is a real route of the cost it claims
                assertThat(a.rerouteAlongM()).isEqualTo(b.rerouteAlongM());
                assertThat(b.detour()).isNotNull();
                assertThat(a.detour().weight()).isCloseTo(b.detour().weight(), within(1e-3));
                assertThat(a.detour().weight()).isLessThan(Double.POSITIVE_INFINITY);
            }
        }
    }

    private static double lat(Random r) {
        return SimTestGraphs.LAT0 + r.nextDouble() * 900 * SimTestGraphs.DLAT;
    }

    private static double lon(Random r) {
        return SimTestGraphs.LON0 + r.nextDouble() * 900 * SimTestGraphs.DLON;
    }
}
