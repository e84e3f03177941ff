package org.robustroute.app.sim;

import org.robustroute.app.NeudrossenfeldGraph;
import org.robustroute.graph.routing.EdgePath;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.EdgeKind;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Progress;
import org.robustroute.graph.RoadSpeeds;
import org.robustroute.graph.index.LocationIndex;
import org.robustroute.graph.routing.AlgorithmKind;
import org.robustroute.graph.routing.EdgePath.Segment;
import org.robustroute.graph.routing.Router;
import org.robustroute.robustness.Conditions;
import org.robustroute.robustness.ConditionsWeighting;
import org.robustroute.robustness.sim.BlockVerdict;
import org.robustroute.robustness.sim.EdgeLocator;
import org.robustroute.robustness.sim.RoadblockSimulator;
import org.robustroute.robustness.sim.RouteSimulation;
import org.robustroute.robustness.sim.SimulationConfig;
import org.robustroute.robustness.sim.SimulationSettings;

/**
 * The study's Fig. 4.4 against Fig. 4.5 on the real merged road + terrain graph of North Bayreuth (a 2.9 km x
 * 3.3 km part east of Neudrossenfeld, 20 m grid): in dry summer a blocked road can be bypassed across the fields;
 * after rain the soil no longer carries the truck, the fields close and the same blocks cost more.
 */
class WeatherRoadblockSimulationTest {
    static final double[] FROM = NeudrossenfeldGraph.FROM;
    static final double[] TO = NeudrossenfeldGraph.TO;

    static Graph graph;
    static RoadSpeeds speeds;
    static ConfigSource config;

    @BeforeAll
    static void buildMergedGraph() {
        NeudrossenfeldGraph fixture = NeudrossenfeldGraph.get();
        graph = fixture.graph;
        speeds = fixture.speeds;
        config = fixture.config;
    }

    private static int nearestRoadNode(double[] ll) {
        return NeudrossenfeldGraph.get().nearestRoadNode(ll);
    }

    private static boolean crossesOpenGround(EdgePath p) {
        for (Segment s : p.segments()) {
            if (graph.edgeKind(s.edge()) == EdgeKind.TERRAIN) {
                return true;
            }
        }
        return false;
    }

    @Test
    void sameBlocksCostMoreAfterRainWhereTheDryDetourCrossesTheFields() {
        ConditionsWeighting dry = new ConditionsWeighting(graph, speeds, Conditions.load(config, null, "dry-summer",
                null));
        ConditionsWeighting wet = new ConditionsWeighting(graph, speeds, Conditions.load(config, null, "after-rain",
                null));
        LocationIndex index = new LocationIndex(graph);
        // the route that works in both weathers: the after-rain route keeps to the roads
        EdgePath route = new Router(wet, AlgorithmKind.ASTAR).route(nearestRoadNode(FROM),
                nearestRoadNode(TO));
        assertThat(route).isNotNull();
        assertThat(crossesOpenGround(route)).isFalse();
        SimulationSettings s = SimulationConfig.load(config).withThreads(2);
        EdgeLocator locator = new EdgeLocator(index);
        RouteSimulation simDry = new RoadblockSimulator(dry, locator, s).simulate(route, Progress.NONE);
        RouteSimulation simWet = new RoadblockSimulator(wet, locator, s).simulate(route, Progress.NONE);
        assertThat(simWet.samples()).hasSameSizeAs(simDry.samples());

        int overFields = 0;
        int dearerAfterRain = 0;
        for (int i = 0; i < simDry.samples().size(); i++) {
            BlockVerdict d = simDry.samples().get(i).verdict();
            BlockVerdict w = simWet.samples().get(i).verdict();
            if (d.detour() == null || !crossesOpenGround(d.detour())) {
                continue;
            }
            overFields++;
            // rain only closes ground and slows the truck: no block gets cheaper
            assertThat(w.cut() || w.penalty() >= d.penalty() - 1e-6).as("point %d", i).isTrue();
            if (w.cut() || w.penalty() > d.penalty() + 30) {
                dearerAfterRain++;
            }
        }
        System.out.printf(java.util.Locale.ROOT, "%d points; dry detour over the fields at %d, of which %d cost "
                        + "more than 30 s extra after rain; mean penalty dry %.0f s, after rain %.0f s%n",
                simDry.samples().size(), overFields, dearerAfterRain, simDry.statistics().mean(),
                simWet.statistics().mean());
        assertThat(overFields).isGreaterThan(5);
        assertThat(dearerAfterRain).isGreaterThan(overFields / 2);
        assertThat(simWet.statistics().mean()).isGreaterThan(simDry.statistics().mean());
        assertThat(simWet.statistics().reroutability()).isLessThanOrEqualTo(simDry.statistics().reroutability());
    }
}
