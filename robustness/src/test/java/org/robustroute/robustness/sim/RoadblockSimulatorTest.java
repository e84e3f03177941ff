package org.robustroute.robustness.sim;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;
import static org.assertj.core.api.Assertions.withinPercentage;

import java.util.List;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphBuilder;
import org.robustroute.graph.Progress;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.index.LocationIndex;
import org.robustroute.graph.routing.EdgePath;

/**
 * A river town, x east and y north in metres, every street two-way at 50 km/h except the parallel street D-E
 * (30 km/h):
 * <pre>
 *   A(0,400) ---- B(500,400)
 *   |             |
 *   D(0,300) ---- E(500,300) ------------------------- F(2000,300)
 *                 |  near bridge                       |  far bridge
 *   ~~~~~~~~~~~~~~|~~~~~~~~~~~~~~ river ~~~~~~~~~~~~~~~|~~~~~~~~~~~
 *                 G(500,0) ---- H(1000,0) ------------ K(2000,0)
 *                               |  spur
 *                               T(1000,-300)
 * </pre>
 * Lengths are nominal (the fixture places nodes with a spherical metre, about 0.3 % off the geodesic one), so
 * expected penalties are checked to 0.5 %. The route A-B-E-G-H-T: a block on A-B has the parallel street A-D-E as a
 * cheap way round; a block on the near bridge sends the vehicle over the far bridge; a block on the spur cuts the
 * destination off.
 */
class RoadblockSimulatorTest {
    private static final double V50 = 50 / 3.6;
    private static final double V30 = 30 / 3.6;
    private static Graph graph;
    private static Weighting weighting;
    private static LocationIndex index;
    private static EdgePath route;

    @BeforeAll
    static void town() {
        GraphBuilder b = new GraphBuilder();
        int a = SimTestGraphs.node(b, 0, 400);
        int bb = SimTestGraphs.node(b, 500, 400);
        int d = SimTestGraphs.node(b, 0, 300);
        int e = SimTestGraphs.node(b, 500, 300);
        int f = SimTestGraphs.node(b, 2000, 300);
        int g = SimTestGraphs.node(b, 500, 0);
        int h = SimTestGraphs.node(b, 1000, 0);
        int k = SimTestGraphs.node(b, 2000, 0);
        int t = SimTestGraphs.node(b, 1000, -300);
        SimTestGraphs.twoWay(b, a, bb, 50, 1);
        SimTestGraphs.twoWay(b, a, d, 50, 2);
        SimTestGraphs.twoWay(b, d, e, 30, 3);
        SimTestGraphs.twoWay(b, bb, e, 50, 4);
        SimTestGraphs.twoWay(b, e, g, 50, 5);
        SimTestGraphs.twoWay(b, e, f, 50, 6);
        SimTestGraphs.twoWay(b, f, k, 50, 7);
        SimTestGraphs.twoWay(b, g, h, 50, 8);
        SimTestGraphs.twoWay(b, h, k, 50, 9);
        SimTestGraphs.twoWay(b, h, t, 50, 10);
        graph = b.build();
        weighting = SimTestGraphs.weighting(graph);
        index = new LocationIndex(graph);
        route = SimTestGraphs.route(weighting, index, lat(400), lon(0), lat(-300), lon(1000));
        assertThat(route.lengthM()).isCloseTo(1700, within(6.0));
    }

    private static double lat(double yM) {
        return SimTestGraphs.LAT0 + yM * SimTestGraphs.DLAT;
    }

    private static double lon(double xM) {
        return SimTestGraphs.LON0 + xM * SimTestGraphs.DLON;
    }

    private static RoadblockSimulator simulator(PenaltyModel model, DetourMethod method, int threads) {
        return new RoadblockSimulator(weighting, new EdgeLocator(index),
                SimTestGraphs.settings(50, 30, model, method, threads));
    }

    private static BlockVerdict blockAt(PenaltyModel model, double xM, double yM) {
        return simulator(model, DetourMethod.FAST, 1).evaluate(route, new CircleBlock(lat(yM), lon(xM), 30));
    }

    @Test
    void blockedBridgeCostsFarMoreThanABlockOnAStreetWithAParallelStreet() {
        BlockVerdict street = blockAt(PenaltyModel.DISCOVERED, 250, 400);
        BlockVerdict bridge = blockAt(PenaltyModel.DISCOVERED, 500, 150);
        // A-D-E at 30 km/h instead of A-B-E at 50 km/h
        assertThat(street.penalty()).isCloseTo(100 / V50 + 500 / V30 - 600 / V50, withinPercentage(0.5));
        // from E over the far bridge: E-F-K-H instead of E-G-H
        assertThat(bridge.penalty()).isCloseTo((1500 + 300 + 1000 - 800) / V50, withinPercentage(0.5));
        assertThat(bridge.penalty()).isGreaterThan(4 * street.penalty());
        assertThat(bridge.rerouteAlongM()).isCloseTo(600, withinPercentage(0.5));
    }

    @Test
    void blockThatDisconnectsTheDestinationIsCutNotALargeNumber() {
        BlockVerdict v = blockAt(PenaltyModel.DISCOVERED, 1000, -150);
        assertThat(v.cut()).isTrue();
        assertThat(v.detour()).isNull();
        assertThat(v.penalty()).isEqualTo(Double.POSITIVE_INFINITY);
        assertThat(v.within(1e9)).isFalse();
    }

    @Test
    void discoveredBlockJustAfterTheBridgeCostsTheDriveBack() {
        // a block on G-H is discovered at G, after the bridge: the vehicle drives back over it
        BlockVerdict known = blockAt(PenaltyModel.KNOWN, 750, 0);
        BlockVerdict discovered = blockAt(PenaltyModel.DISCOVERED, 750, 0);
        assertThat(known.penalty()).isCloseTo((1500 + 300 + 1000 - 800) / V50, withinPercentage(0.5));
        assertThat(discovered.penalty() - known.penalty()).isCloseTo(2 * 300 / V50, withinPercentage(0.5));
        assertThat(discovered.rerouteAlongM()).isCloseTo(900, withinPercentage(0.5));
        assertThat(known.rerouteAlongM()).isZero();
    }

    @Test
    void blockAwayFromTheRouteCostsNothing() {
        BlockVerdict v = blockAt(PenaltyModel.DISCOVERED, 2000, 150);
        assertThat(v.affected()).isFalse();
        assertThat(v.penalty()).isZero();
        assertThat(v.closedEdges()).hasSize(2);
    }

    @Test
    void blockAroundTheStartLetsTheVehicleLeaveAlongItsStartEdge() {
        // the start A lies inside: A-B and A-D close, but the vehicle may still drive off along A-B
        BlockVerdict v = blockAt(PenaltyModel.DISCOVERED, 0, 390);
        assertThat(v.closedEdges()).hasSize(4);
        assertThat(v.affected()).isTrue();
        assertThat(v.cut()).isFalse();
        assertThat(v.penalty()).isCloseTo(0, within(1e-6));
    }

    @Test
    void blockOnTheStartEdgeAheadOfAStartOutsideItMakesTheVehicleTurnBack() {
        // start 100 m along A-B (outside the block at 300 m): only the piece ahead closes, the way back to A is open
        EdgePath r = SimTestGraphs.route(weighting, index, lat(400), lon(100), lat(-300), lon(1000));
        BlockVerdict v = simulator(PenaltyModel.DISCOVERED, DetourMethod.FAST, 1)
                .evaluate(r, new CircleBlock(lat(400), lon(300), 30));
        BlockVerdict naive = simulator(PenaltyModel.DISCOVERED, DetourMethod.NAIVE, 1)
                .evaluate(r, new CircleBlock(lat(400), lon(300), 30));
        // back to A, then A-D-E at 30 km/h; planned 400 m to B and 100 m to E
        assertThat(v.penalty()).isCloseTo(200 / V50 + 500 / V30 - 500 / V50, withinPercentage(0.5));
        assertThat(naive.penalty()).isCloseTo(v.penalty(), within(1e-3));
    }

    @Test
    void polygonOverTheBridgeClosesWhatTheCircleCloses() {
        PolygonBlock poly = new PolygonBlock(new double[]{lat(120), lat(120), lat(180), lat(180)},
                new double[]{lon(450), lon(550), lon(550), lon(450)});
        BlockVerdict p = simulator(PenaltyModel.DISCOVERED, DetourMethod.FAST, 1).evaluate(route, poly);
        BlockVerdict c = blockAt(PenaltyModel.DISCOVERED, 500, 150);
        assertThat(p.closedEdges()).isEqualTo(c.closedEdges());
        assertThat(p.penalty()).isCloseTo(c.penalty(), within(1e-9));
    }

    @Test
    void consecutivePointsOnTheBridgeMergeIntoOneStretch() {
        RouteSimulation sim = simulator(PenaltyModel.DISCOVERED, DetourMethod.FAST, 2).simulate(route, Progress.NONE);
        assertThat(sim.samples()).hasSize(35);
        Stretch bridge = sim.stretches().stream().filter(s -> s.fromM() < 750 && s.toM() > 750).findFirst()
                .orElseThrow();
        // the bridge runs from 600 m to 900 m along the route; points 30 m and more from its ends share a verdict
        assertThat(bridge.lastSample() - bridge.firstSample()).isGreaterThanOrEqualTo(3);
        assertThat(bridge.verdict().penalty()).isCloseTo((1500 + 300 + 1000 - 800) / V50, withinPercentage(0.5));
        double covered = sim.stretches().stream().mapToDouble(s -> s.toM() - s.fromM()).sum();
        assertThat(covered).isCloseTo(sim.lengthM(), within(1e-6));
        assertThat(sim.stretches().size()).isLessThan(sim.samples().size());
        // merging only skips searches: the same verdicts as one search per point
        RouteSimulation each = new RoadblockSimulator(weighting, new EdgeLocator(index),
                SimTestGraphs.settings(50, 30, PenaltyModel.DISCOVERED, DetourMethod.FAST, 1).withMergeRuns(false))
                .simulate(route, Progress.NONE);
        FastMatchesNaiveTest.assertSame(sim.samples(), each.samples());
    }

    @Test
    void reroutabilityIsTheShareOfLengthWithinTolerance() {
        RouteSimulation sim = new RoadblockSimulator(weighting, new EdgeLocator(index),
                SimTestGraphs.settings(50, 30, PenaltyModel.DISCOVERED, DetourMethod.FAST, 1).withTolerance(60))
                .simulate(route, Progress.NONE);
        double within = 0;
        double cut = 0;
        for (SampleResult r : sim.samples()) {
            if (r.verdict().within(60)) {
                within += r.point().weightM();
            }
            if (r.verdict().cut()) {
                cut += r.point().weightM();
            }
        }
        RouteStatistics st = sim.statistics();
        assertThat(st.reroutability()).isCloseTo(within / sim.lengthM(), within(1e-9));
        assertThat(st.cutShare()).isCloseTo(cut / sim.lengthM(), within(1e-9));
        // the bridge and the spur are beyond a minute; the parallel street is not
        assertThat(st.reroutability()).isBetween(0.1, 0.9);
        assertThat(st.cutPoints()).isPositive();
        assertThat(st.p90()).isEqualTo(Double.POSITIVE_INFINITY);
        assertThat(st.ciLow()).isNaN();
    }

    @Test
    void rerouteFactorIsTheReroutabilityPlacedAtTheWorstBlock() {
        RouteSimulation sim = simulator(PenaltyModel.DISCOVERED, DetourMethod.FAST, 1).simulate(route, Progress.NONE);
        org.robustroute.robustness.index.Factor f = sim.rerouteFactor();
        assertThat(f.name()).isEqualTo("reroute");
        assertThat(f.value()).isEqualTo(sim.statistics().reroutability());
        // the worst blocks are cuts; the first along the route is at junction E, the north bank's only way to
        // either bridge (the spur to T is cut too, later)
        assertThat(f.reason()).contains("re-routable within 15 min").endsWith("a block here cuts the route");
        assertThat(f.lon()).isCloseTo(lon(500), within(2 * SimTestGraphs.DLON));
        assertThat(f.lat()).isBetween(lat(270), lat(330));
    }

    @Test
    void coloursAreNormalisedByTheWorstFinitePenaltyOfAllRoutes() {
        EdgePath other = SimTestGraphs.route(weighting, index, lat(400), lon(0), lat(0), lon(2000));
        SimulationRun run = simulator(PenaltyModel.DISCOVERED, DetourMethod.FAST, 2)
                .simulate(List.of(route, other), Progress.NONE);
        double worst = Math.max(run.routes().get(0).statistics().maxFinite(),
                run.routes().get(1).statistics().maxFinite());
        assertThat(run.worstFinitePenalty()).isEqualTo(worst).isPositive();
        for (RouteSimulation r : run.routes()) {
            for (SampleResult s : r.samples()) {
                double c = run.colourValue(s.verdict());
                if (s.verdict().cut()) {
                    assertThat(c).isNaN();
                } else {
                    assertThat(c).isBetween(0.0, 1.0).isCloseTo(s.verdict().penalty() / worst, within(1e-12));
                }
            }
        }
    }

    @Test
    void randomSamplingIsSeededAndGivesAConfidenceInterval() {
        SimulationSettings s = SimTestGraphs.settings(50, 30, PenaltyModel.DISCOVERED, DetourMethod.FAST, 2)
                .withRandom(200, 42);
        RouteSimulation a = new RoadblockSimulator(weighting, new EdgeLocator(index), s).simulate(route, Progress.NONE);
        RouteSimulation b = new RoadblockSimulator(weighting, new EdgeLocator(index), s).simulate(route, Progress.NONE);
        RouteSimulation c = new RoadblockSimulator(weighting, new EdgeLocator(index), s.withRandom(200, 43))
                .simulate(route, Progress.NONE);
        assertThat(a.samples()).hasSize(200);
        assertThat(a.samples().stream().map(x -> x.point().alongM()).toList())
                .isEqualTo(b.samples().stream().map(x -> x.point().alongM()).toList())
                .isNotEqualTo(c.samples().stream().map(x -> x.point().alongM()).toList())
                .isSorted();
        RouteStatistics st = a.statistics();
        assertThat(st.ciLow()).isLessThan(st.mean());
        assertThat(st.ciHigh()).isGreaterThan(st.mean());
        double half = 1.96 * Math.sqrt(st.variance() / (st.points() - st.cutPoints()));
        assertThat(st.ciHigh() - st.mean()).isCloseTo(half, within(1e-9));
    }

    @Test
    void absurdSamplingIsRefusedWithTheReason() {
        RoadblockSimulator tiny = new RoadblockSimulator(weighting, new EdgeLocator(index),
                SimTestGraphs.settings(0.001, 30, PenaltyModel.KNOWN, DetourMethod.FAST, 1));
        assertThatThrownBy(() -> tiny.simulate(route, Progress.NONE)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageStartingWith("a spacing of 0.001 m gives ").hasMessageEndingWith("; use a larger spacing");
    }

    @Test
    void routeOnAnotherGraphIsRefused() {
        Graph other = SimTestGraphs.randomGrid(3, 4, 100);
        RoadblockSimulator sim = new RoadblockSimulator(SimTestGraphs.weighting(other), new EdgeLocator(other),
                SimTestGraphs.settings(50, 30, PenaltyModel.KNOWN, DetourMethod.FAST, 1));
        assertThatThrownBy(() -> sim.simulate(route, Progress.NONE)).isInstanceOf(IllegalArgumentException.class)
                .hasMessage("the route belongs to another graph than the weighting");
    }
}
