package org.robustroute.robustness.sim;

import static org.assertj.core.api.Assertions.assertThat;
import org.robustroute.graph.routing.EdgePath;

import java.nio.file.Path;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.FastestWeighting;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Progress;
import org.robustroute.graph.RoadSpeeds;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.index.LocationIndex;
import org.robustroute.graph.osm.OsmImporter;
import org.robustroute.graph.osm.RoadConfig;
import org.robustroute.graph.routing.RoutingConfig;

/**
 * The simulator on the real North Bayreuth road network (../shared/data). The Roter Main has four car bridges
 * (PROVENANCE.md); blocking one sends a vehicle to another, far away, while a block on Lohweg costs only the
 * short way round over Waldhüttenstraße and the B 85.
 */
class NorthBayreuthSimulationTest {
    private static final long[] BRIDGE_WAYS = {14178466L, 14178463L, 25444767L, 14178505L};
    /** where each bridge crosses the river, {lat, lon} (PROVENANCE.md) */
    private static final double[][] BRIDGE_AT = {{50.01235, 11.48970}, {50.01293, 11.49903}, {49.98829, 11.51154},
            {49.97802, 11.52764}};
    private static Graph graph;
    private static Weighting weighting;
    private static LocationIndex index;
    private static EdgeLocator locator;

    @BeforeAll
    static void importNorthBayreuth() {
        String root = System.getProperty("robustroute.root");
        assertThat(root).as("system property robustroute.root (set by surefire)").isNotNull();
        Path data = Path.of(root).resolve("../shared/data/north-bayreuth.osm.pbf").normalize();
        assertThat(data).as("real data file %s (see PROVENANCE.md)", data).exists();
        ConfigSource config = new ConfigSource(Path.of(root).resolve("config"));
        RoadSpeeds speeds = RoadConfig.load(config);
        RoutingConfig routing = RoutingConfig.load(config);
        graph = OsmImporter.importFile(data, speeds, Progress.NONE).graph();
        weighting = new FastestWeighting(graph, speeds, routing.topSpeedKmh(), routing.offRoadSpeedKmh());
        index = new LocationIndex(graph);
        locator = new EdgeLocator(index);
    }

    private static RoadblockSimulator simulator(PenaltyModel model, DetourMethod method) {
        return new RoadblockSimulator(weighting, locator, SimTestGraphs.settings(25, 30, model, method, 2));
    }

    /** @return a route crossing the bridge, from 300 m before it to 300 m after it along the bridge's direction */
    private static EdgePath routeOver(int bridge) {
        double la = BRIDGE_AT[bridge][0];
        double lo = BRIDGE_AT[bridge][1];
        int best = -1;
        double bestD = Double.POSITIVE_INFINITY;
        for (int e = 0; e < graph.edgeCount(); e++) {
            if (graph.osmWayId(e) == BRIDGE_WAYS[bridge]) {
                double d = LocationIndex.distanceToEdgeM(graph, e, la, lo);
                if (d < bestD) {
                    bestD = d;
                    best = e;
                }
            }
        }
        assertThat(bestD).as("bridge way %d passes its crossing point", BRIDGE_WAYS[bridge]).isLessThan(15);
        double dy = (graph.lat(graph.target(best)) - graph.lat(graph.source(best))) / SimTestGraphs.DLAT;
        double dx = (graph.lon(graph.target(best)) - graph.lon(graph.source(best))) / SimTestGraphs.DLON;
        double n = Math.hypot(dx, dy);
        double off = 300;
        EdgePath r = SimTestGraphs.route(weighting, index,
                la + dy / n * off * SimTestGraphs.DLAT, lo + dx / n * off * SimTestGraphs.DLON,
                la - dy / n * off * SimTestGraphs.DLAT, lo - dx / n * off * SimTestGraphs.DLON);
        assertThat(r).isNotNull();
        boolean uses = false;
        for (int e : r.edges()) {
            uses |= graph.osmWayId(e) == BRIDGE_WAYS[bridge];
        }
        assertThat(uses).as("route over bridge way %d uses it", BRIDGE_WAYS[bridge]).isTrue();
        return r;
    }

    @Test
    void blockOnEachCarBridgeCostsFarMoreThanABlockOnAStreetWithAParallelStreet() {
        EdgePath lohweg = SimTestGraphs.route(weighting, index, 49.98726, 11.508915,
                49.98541, 11.50699);
        CircleBlock onLohweg = new CircleBlock(49.98629, 11.50803, 30);
        assertThat(graph.name(index.snap(49.98629, 11.50803).edge())).isEqualTo("Lohweg");
        BlockVerdict street = simulator(PenaltyModel.DISCOVERED, DetourMethod.FAST).evaluate(lohweg, onLohweg);
        assertThat(street.affected()).isTrue();
        assertThat(street.cut()).isFalse();
        assertThat(street.penalty()).isBetween(1.0, 60.0);
        for (int b = 0; b < BRIDGE_WAYS.length; b++) {
            EdgePath r = routeOver(b);
            CircleBlock block = new CircleBlock(BRIDGE_AT[b][0], BRIDGE_AT[b][1], 30);
            BlockVerdict bridge = simulator(PenaltyModel.DISCOVERED, DetourMethod.FAST).evaluate(r, block);
            BlockVerdict naive = simulator(PenaltyModel.DISCOVERED, DetourMethod.NAIVE).evaluate(r, block);
            assertThat(bridge.cut()).as("bridge %d", BRIDGE_WAYS[b]).isFalse();
            assertThat(bridge.penalty()).as("bridge %d", BRIDGE_WAYS[b]).isGreaterThan(10 * street.penalty())
                    .isGreaterThan(180);
            assertThat(bridge.penalty()).isCloseTo(naive.penalty(), org.assertj.core.api.Assertions.within(1e-3));
            // the detour crosses the river on another car bridge
            long otherBridges = java.util.Arrays.stream(bridge.detour().edges())
                    .mapToLong(graph::osmWayId).filter(w -> w != 0 && java.util.Arrays.stream(BRIDGE_WAYS)
                            .anyMatch(x -> x == w)).distinct().count();
            assertThat(otherBridges).as("bridges used by the detour around %d", BRIDGE_WAYS[b]).isPositive();
        }
    }

    @ParameterizedTest
    @EnumSource(PenaltyModel.class)
    void fastEqualsOneDijkstraPerBlockAlongALongRoute(PenaltyModel model) {
        // across the study area, north-east to south-west, over the river
        EdgePath r = SimTestGraphs.route(weighting, index, 50.040, 11.600, 49.975,
                11.490);
        assertThat(r).isNotNull();
        assertThat(r.lengthM()).isGreaterThan(8000);
        SimulationSettings s = SimTestGraphs.settings(25, 30, model, DetourMethod.FAST, 2).withMergeRuns(false);
        RouteSimulation fast = new RoadblockSimulator(weighting, locator, s).simulate(r, Progress.NONE);
        RouteSimulation naive = new RoadblockSimulator(weighting, locator, s.withMethod(DetourMethod.NAIVE))
                .simulate(r, Progress.NONE);
        assertThat(fast.samples()).hasSizeGreaterThan(320);
        FastMatchesNaiveTest.assertSame(fast.samples(), naive.samples());
        // the point of the fast method: far less work
        assertThat(fast.settledNodes() * 5).isLessThan(naive.settledNodes());
    }

    @Test
    void blockThatDisconnectsTheDestinationIsCut() {
        // the destination lies on a dead-end track; a block on its only access cuts it off
        EdgePath r = SimTestGraphs.route(weighting, index, 49.98726, 11.508915, 49.98420,
                11.536344);
        assertThat(r).isNotNull();
        RouteSimulation sim = simulator(PenaltyModel.DISCOVERED, DetourMethod.FAST).simulate(r, Progress.NONE);
        assertThat(sim.statistics().cutPoints()).isPositive();
        SampleResult cut = sim.samples().stream().filter(x -> x.verdict().cut()).findFirst().orElseThrow();
        BlockVerdict naive = simulator(PenaltyModel.DISCOVERED, DetourMethod.NAIVE).evaluate(r,
                new CircleBlock(cut.point().lat(), cut.point().lon(), 30));
        assertThat(naive.cut()).isTrue();
        assertThat(cut.verdict().penalty()).isEqualTo(Double.POSITIVE_INFINITY);
    }
}
