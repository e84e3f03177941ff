package org.robustroute.robustness;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.Arrays;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.EdgeAttributes;
import org.robustroute.graph.EdgeFlags;
import org.robustroute.graph.EdgeKind;
import org.robustroute.graph.GeoMath;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphBuilder;
import org.robustroute.graph.LasClass;
import org.robustroute.graph.NodeKind;
import org.robustroute.graph.RoadClass;
import org.robustroute.graph.RoadSpeeds;
import org.robustroute.graph.Surface;
import org.robustroute.graph.routing.Dijkstra;
import org.robustroute.graph.routing.EdgePath;
import org.robustroute.graph.routing.Router;
import org.robustroute.robustness.config.VehicleLoader;
import org.robustroute.robustness.config.WeatherLoader;
import org.robustroute.robustness.exposure.PointThreat;
import org.robustroute.robustness.exposure.ThreatKind;
import org.robustroute.robustness.exposure.ThreatZone;
import org.robustroute.robustness.exposure.Threats;
import org.robustroute.robustness.index.Factor;
import org.robustroute.robustness.index.RobustnessIndex;
import org.robustroute.robustness.index.RouteRobustness;
import org.robustroute.robustness.model.ProbabilityForm;
import org.robustroute.robustness.model.Soil;
import org.robustroute.robustness.model.SuccessProbability;

class ConditionsWeightingTest {
    private static final double LAT0 = 50.0;
    private static final double LON0 = 11.6;
    private static final RoadSpeeds SPEEDS = new RoadSpeeds(Map.of(RoadClass.TERTIARY, 50.0,
            RoadClass.RESIDENTIAL, 30.0), Map.of());
    private static final RoadSpeeds SPEEDS_WITH_TRACKS = new RoadSpeeds(Map.of(RoadClass.TRACK, 20.0), Map.of());

    private static final Conditions dry = Conditions.load(TestConfig.source(), "radar-truck", "dry-summer", null);
    private static final Conditions rain = Conditions.load(TestConfig.source(), "radar-truck", "after-rain", null);
    private static final Conditions frozen = Conditions.load(TestConfig.source(), "radar-truck", "frozen", null);
    private static final Conditions DRY_TRACKED = Conditions.load(TestConfig.source(), "tracked-carrier",
            "dry-summer", null);

    private static int node(GraphBuilder b, double northM, double eastM) {
        return b.addNode(LAT0 + northM / GeoMath.metresPerDegreeLat(), LON0 + eastM / GeoMath.metresPerDegreeLon(LAT0),
                400, NodeKind.ROAD);
    }

    private static EdgeAttributes road(double lengthM) {
        EdgeAttributes a = new EdgeAttributes();
        a.lengthM = lengthM;
        a.kind = EdgeKind.ROAD;
        a.roadClass = RoadClass.TERTIARY;
        a.surface = Surface.ASPHALT;
        a.grade = 0;
        a.crossSlope = 0;
        return a;
    }

    private static EdgeAttributes terrain(double lengthM, int landClass, float grade) {
        EdgeAttributes a = new EdgeAttributes();
        a.lengthM = lengthM;
        a.kind = EdgeKind.TERRAIN;
        a.surface = Surface.OFFROAD;
        a.landClass = landClass;
        a.grade = grade;
        a.crossSlope = 0;
        return a;
    }

    /** One directed edge 0 -> 1 with the attributes. */
    private static Graph single(EdgeAttributes a) {
        GraphBuilder b = new GraphBuilder();
        int s = node(b, 0, 0);
        int t = node(b, Double.isNaN(a.lengthM) ? 1000 : a.lengthM, 0);
        b.addEdge(s, t, a, null);
        return b.build();
    }

    private static ConditionsWeighting weighting(Graph g, Conditions c) {
        return new ConditionsWeighting(g, SPEEDS, c);
    }

    /*
     *   T <---- 1000 m road ---- N
     *   ^                        ^
     *   | 600 m terrain          | 600 m road
     *   |  (class 2, flat)       |
     *   S ----- 1000 m road ---> W       (every edge in both directions)
     *
     * Road S-W-N-T: 72 + 43.2 + 72 = 187.2 s at 50 km/h; terrain S-T: 600 m at 30 km/h = 72 s.
     */
    private static Graph shortcutGraph() {
        GraphBuilder b = new GraphBuilder();
        int s = node(b, 0, 0);
        int w = node(b, 0, 1000);
        int n = node(b, 600, 1000);
        int t = node(b, 600, 0);
        for (int[] e : new int[][]{{s, w, 1000}, {w, n, 600}, {n, t, 1000}}) {
            b.addEdge(e[0], e[1], road(e[2]), null);
            b.addEdge(e[1], e[0], road(e[2]), null);
        }
        b.addEdge(s, t, terrain(600, 2, 0), null);
        b.addEdge(t, s, terrain(600, 2, 0), null);
        return b.build();
    }

    private static boolean usesTerrain(EdgePath p) {
        return Arrays.stream(p.edges()).anyMatch(e -> p.graph().edgeKind(e) == EdgeKind.TERRAIN);
    }

    @Test
    void dryRouteTakesTheTerrainShortcutThatRainCloses() {
        Graph g = shortcutGraph();
        ConditionsWeighting wDry = weighting(g, dry);
        ConditionsWeighting wRain = weighting(g, rain);
        EdgePath pDry = new Router(wDry, new Dijkstra(wDry)).route(0, 3);
        EdgePath pRain = new Router(wRain, new Dijkstra(wRain)).route(0, 3);
        assertThat(usesTerrain(pDry)).isTrue();
        assertThat(pDry.timeS()).isCloseTo(72, within(1e-9));
        assertThat(usesTerrain(pRain)).isFalse();
        assertThat(pRain.timeS()).isCloseTo(187.2, within(1e-9));

        // the dry route's index under both weathers: after rain its bearing factor fails at the terrain edge
        RobustnessIndex iDry = RouteRobustness.evaluate(pDry, wDry);
        RobustnessIndex iRain = RouteRobustness.evaluate(pDry, wRain);
        assertThat(iDry.value()).isGreaterThan(0.99);
        // saturated black soil: design q_f 47.8 kPa against the MMP 1119 kPa, P = Phi(-10.7) = 3e-27 on the edge,
        // closed; the 600 m unit counts (1 + 600 / 250) times
        assertThat(iRain.value()).isLessThan(1e-20);
        Factor weak = iRain.factor(ConditionsWeighting.BEARING);
        assertThat(weak.value()).isCloseTo(Math.pow(wRain.bearingProbability(pDry.edges()[0]), 1 + 600 / 250.0),
                org.assertj.core.api.Assertions.withinPercentage(1e-6));
        assertThat(weak.value()).isLessThan(1e-60);
        assertThat(weak.edge()).isEqualTo(pDry.edges()[0]);
        assertThat(weak.lat()).isCloseTo(LAT0 + 300 / GeoMath.metresPerDegreeLat(), within(1e-6));
        assertThat(weak.reason()).contains("closed: soil does not carry the vehicle").contains("black-soil at 37.5 %")
                .contains("weakest unit 600 m from 0 m along");
        assertThat(iRain.weakest().name()).isEqualTo(ConditionsWeighting.BEARING);
    }

    @Test
    void grade3TrackGripsLikeGravelAndCarriesWithHalfTheMoistureEffectOfAField() {
        EdgeAttributes field = road(300);
        field.roadClass = RoadClass.TRACK;
        field.surface = Surface.OFFROAD;
        EdgeAttributes mixed = road(300);
        mixed.roadClass = RoadClass.TRACK;
        mixed.surface = Surface.MIXED;
        EdgeAttributes gravel = road(300);
        gravel.roadClass = RoadClass.TRACK;
        gravel.surface = Surface.GRAVEL;
        BearingModel model = new BearingModel(rain.settings(), rain.vehicle());
        Soil soil = rain.settings().soils().soilFor(LasClass.NONE);
        double w = model.moisture(soil, rain.weather());
        assertThat(w).as("after rain the road soil is near saturation").isGreaterThan(37);
        // w_eff = 12 + 0.5 (w - 12) (soils.yaml mixed_track)
        double expected = model.assessAt(soil, 12 + 0.5 * (w - 12), rain.weather()).probability();
        ConditionsWeighting onField = new ConditionsWeighting(single(field), SPEEDS_WITH_TRACKS, rain);
        ConditionsWeighting onMixed = new ConditionsWeighting(single(mixed), SPEEDS_WITH_TRACKS, rain);
        ConditionsWeighting onGravel = new ConditionsWeighting(single(gravel), SPEEDS_WITH_TRACKS, rain);
        assertThat(onField.weight(0)).as("a grade4 track closes after rain like a field").isInfinite();
        // the mixed track carries the truck (P 0.988 at w_eff 24.8 %, design moisture 26.8 %)
        assertThat(onMixed.bearingProbability(0)).isCloseTo(expected, within(1e-6)).isBetween(0.98, 0.99);
        assertThat(onMixed.weight(0)).isFinite();
        assertThat(onMixed.explain(0).bearing().moisturePct()).isCloseTo(12 + 0.5 * (w - 12), within(1e-9));
        assertThat(onGravel.bearingProbability(0)).as("gravel is not checked for bearing").isEqualTo(1.0);
        // friction: gravel's
        assertThat(onMixed.explain(0).mu()).isEqualTo(onGravel.explain(0).mu());
        assertThat(onMixed.explain(0).surface()).isEqualTo(onGravel.explain(0).surface());
        // under a heavier load the reduced effect still shows: the mixed track is never weaker than the field
        for (String weather : List.of("dry-summer", "after-rain", "frozen")) {
            Conditions c = Conditions.load(TestConfig.source(), "radar-truck", weather, null);
            assertThat(new ConditionsWeighting(single(mixed), SPEEDS_WITH_TRACKS, c).bearingProbability(0))
                    .as(weather).isGreaterThanOrEqualTo(
                            new ConditionsWeighting(single(field), SPEEDS_WITH_TRACKS, c).bearingProbability(0));
        }
    }

    @Test
    void slopeSigmaGrowsWithTheDemPixelAboveTheReference() {
        assertThat(dry.settings().slopeSigmaDeg(Double.NaN)).isEqualTo(1.0);
        assertThat(dry.settings().slopeSigmaDeg(20)).as("finer than the 30 m reference").isEqualTo(1.0);
        assertThat(dry.settings().slopeSigmaDeg(92.6)).isCloseTo(3.087, within(1e-3));
        // a terrain edge near its climbing limit (28.8 deg of 33.0 on dry soil), on graphs from a 90 m DEM and none
        EdgeAttributes steep = terrain(100, org.robustroute.graph.LasClass.GROUND, 0.55f);
        GraphBuilder b = new GraphBuilder();
        b.addEdge(node(b, 0, 0), node(b, 100, 0), steep, null);
        b.putMetadata("terrain.dem.pixel_m", "90.0");
        ConditionsWeighting coarse = new ConditionsWeighting(b.build(), SPEEDS, dry);
        ConditionsWeighting plain = new ConditionsWeighting(single(steep), SPEEDS, dry);
        assertThat(coarse.slopeSigmaDeg()).isCloseTo(3.0, within(1e-12));
        assertThat(plain.slopeSigmaDeg()).isEqualTo(1.0);
        EdgeState st = coarse.explain(0);
        double expected = SuccessProbability.additive(ProbabilityForm.RELIABILITY, st.climbMaxDeg() - st.gradeDeg(),
                3.0) * SuccessProbability.additive(ProbabilityForm.RELIABILITY, st.tippingDeg() - st.crossSlopeDeg(),
                3.0);
        assertThat(coarse.slopeProbability(0)).isCloseTo(expected, within(1e-6)).isBetween(0.85, 0.95);
        assertThat(plain.slopeProbability(0)).isGreaterThan(0.9999);
    }

    @Test
    void flatRoadTimeFromTheClassSpeed() {
        // 1000 m tertiary at 50 km/h: 72 s; the truck's 90 km/h cap does not bite
        ConditionsWeighting w = weighting(single(road(1000)), dry);
        assertThat(w.weight(0)).isCloseTo(72, within(1e-9));
        assertThat(w.risk(0)).isCloseTo(0, within(1e-12));
    }

    @Test
    void gradeSlowsByTheCosineLaw() {
        // grade 0.1 = 5.711 deg on dry off-road (mu 0.65, max 33.024 deg): v = 30 cos(pi/2 * 5.711 / 33.024)
        // = 28.900 km/h; 1000 m -> 124.567 s
        ConditionsWeighting w = weighting(single(terrain(1000, 2, 0.1f)), dry);
        assertThat(w.weight(0)).isCloseTo(1000 / (28.900068 / 3.6), within(1e-3));
        // downhill the same
        assertThat(weighting(single(terrain(1000, 2, -0.1f)), dry).weight(0)).isCloseTo(w.weight(0), within(1e-3));
    }

    @Test
    void landClassFactorsAndImpassableClasses() {
        // class 4 (medium vegetation) factor 0.4: 12 km/h -> 1000 m in 300 s
        assertThat(weighting(single(terrain(1000, 4, 0)), dry).weight(0)).isCloseTo(300, within(1e-9));
        // class 5 (forest): impassable for the truck, open (slowly) for the tracked carrier: 35 * 0.15 km/h
        ConditionsWeighting truck = weighting(single(terrain(1000, 5, 0)), dry);
        assertThat(truck.weight(0)).isInfinite();
        assertThat(truck.risk(0)).isInfinite();
        assertThat(truck.explain(0).closedReason()).isEqualTo("land class 5 is impassable for radar-truck");
        Conditions tracked = dry.withVehicle(VehicleLoader.load(TestConfig.source(), "tracked-carrier"));
        assertThat(weighting(single(terrain(1000, 5, 0)), tracked).weight(0))
                .isCloseTo(1000 / (35 * 0.15 / 3.6), within(1e-6));
        // buildings never
        assertThat(weighting(single(terrain(1000, 6, 0)), tracked).weight(0)).isInfinite();
    }

    @Test
    void steepAsphaltClosesWhenWet() {
        // grade 0.5 = 26.57 deg: dry asphalt allows atan(0.75) = 36.87 deg, wet atan(0.45) = 24.23 deg
        EdgeAttributes a = road(1000);
        a.grade = 0.5f;
        Graph g = single(a);
        assertThat(weighting(g, dry).weight(0)).isFinite();
        ConditionsWeighting wet = weighting(g, rain);
        assertThat(wet.weight(0)).isInfinite();
        assertThat(wet.explain(0).closedReason()).isEqualTo("grade 26.6 deg reaches the 24.2 deg limit on asphalt");
    }

    @Test
    void continuousWetnessInterpolatesTheLimit() {
        // 5 mm with the continuous model: s = 0.5, mu = 0.75 - 0.5 * 0.30 = 0.60, limit atan(0.6) = 30.96 deg;
        // the threshold model calls 5 mm wet (limit 24.23 deg)
        EdgeAttributes a = road(1000);
        a.grade = 0.5f;
        Graph g = single(a);
        Weather w = WeatherLoader.load(TestConfig.source(), "dry-summer").withRain(5);
        assertThat(weighting(g, dry.withWeather(w)).weight(0)).isInfinite();
        Weather c = new Weather("c", 18, 5, 20, 0, 0, org.robustroute.robustness.model.Wetness.Model.CONTINUOUS);
        EdgeState st = weighting(g, dry.withWeather(c)).explain(0);
        assertThat(st.open()).isTrue();
        assertThat(st.mu()).isCloseTo(0.60, within(1e-12));
        assertThat(st.climbMaxDeg()).isCloseTo(30.964, within(1e-3));
    }

    @Test
    void crossSlopeBeyondTheTippingAngleCloses() {
        // tipping atan(2.5 / 2.9) = 40.76 deg; cross-slope 0.9 = 41.99 deg closes, 0.5 = 26.57 deg does not
        EdgeAttributes a = road(1000);
        a.crossSlope = 0.9f;
        assertThat(weighting(single(a), dry).weight(0)).isInfinite();
        a.crossSlope = 0.5f;
        ConditionsWeighting w = weighting(single(a), dry);
        assertThat(w.weight(0)).isCloseTo(72, within(1e-9));
        // margin 14.2 deg at sigma 1 deg: P = 1 to double precision
        assertThat(w.slopeProbability(0)).isCloseTo(1, within(1e-9));
    }

    @Test
    void frozenWeatherTurnsOffRoadToSnowAndWetRoadsToIce() {
        // frozen: off-road becomes snow (mu 0.15, limit 8.53 deg): a 10 % grade (5.71 deg) still goes, 20 %
        // (11.3 deg) does not
        assertThat(weighting(single(terrain(1000, 2, 0.1f)), frozen).explain(0).surface())
                .isEqualTo(org.robustroute.robustness.model.FrictionSurface.SNOW);
        assertThat(weighting(single(terrain(1000, 2, 0.2f)), frozen).weight(0)).isInfinite();
        // dry frozen roads stay asphalt; after precipitation below 0 they are ice (limit atan(0.07) = 4.0 deg)
        EdgeAttributes a = road(1000);
        a.grade = 0.1f;
        assertThat(weighting(single(a), frozen).weight(0)).isFinite();
        Weather icy = WeatherLoader.load(TestConfig.source(), "frozen").withRain(3);
        ConditionsWeighting w = weighting(single(a), frozen.withWeather(icy));
        assertThat(w.explain(0).surface()).isEqualTo(org.robustroute.robustness.model.FrictionSurface.ICE);
        assertThat(w.weight(0)).isInfinite();
    }

    @Test
    void lakeOpensOnlyAboveTheGoldThickness() {
        EdgeAttributes a = terrain(500, 9, 0);
        a.flags = EdgeFlags.WATER;
        Graph g = single(a);
        assertThat(weighting(g, dry).weight(0)).isInfinite();
        assertThat(weighting(g, dry).explain(0).closedReason()).isEqualTo("open water");
        Weather base = WeatherLoader.load(TestConfig.source(), "frozen");
        // 15 t at A = 3.5 needs 65.47 cm: thinner ice is closed whatever its P; from there P = Phi((h - 65.47) / 2)
        // starts at 0.5, above edges.min_success_probability 0.05
        for (double h = 0; h <= 100; h += 0.25) {
            ConditionsWeighting w = weighting(g, frozen.withWeather(base.withIce(h)));
            boolean open = w.weight(0) < Double.POSITIVE_INFINITY;
            if (open) {
                assertThat(h).isGreaterThanOrEqualTo(65.465);
            }
            if (h >= 65.465 + 0.18) {
                assertThat(open).as("ice %s cm", h).isTrue();
            }
        }
        // 70 cm: P = Phi((70 - 65.465) / 2) = Phi(2.2674) = 0.98832; ice at class-9 factor 0.5: 15 km/h -> 120 s
        ConditionsWeighting w = weighting(g, frozen);
        assertThat(w.bearingProbability(0)).isCloseTo(0.98832, within(1e-5));
        assertThat(w.weight(0)).isCloseTo(120, within(1e-9));
        // a bridge over the water is a road, not ice
        EdgeAttributes bridge = road(500);
        bridge.flags = EdgeFlags.WATER | EdgeFlags.BRIDGE;
        assertThat(weighting(single(bridge), dry).weight(0)).isCloseTo(36, within(1e-9));
    }

    @Test
    void exposureHazardAtTheEdgeSpeed() {
        // eye-inverse, range 40 km: f = 1 within 10 km; lambda 0.06 / min = 0.001 / s; 1000 m at 30 km/h takes
        // 120 s: P = exp(-0.001 * 120) = 0.88692
        Threats t = new Threats(List.of(new PointThreat("op", ThreatKind.EYE_INVERSE, LAT0 - 0.01, LON0, 40_000,
                0.06, 2)), List.of(), "test");
        ConditionsWeighting w = weighting(single(terrain(1000, 2, 0)), dry.withThreats(t));
        assertThat(w.exposureProbability(0)).isCloseTo(0.88692, within(1e-4));
        // search cost of the success probability: slope and bearing per correlation length (100 m, 250 m), exposure
        // whole: risk = 10 (-ln P_s) + 4 (-ln P_b) - ln 0.88692 = 0.12 when the dry ground is certain
        double expected = -(10 * Math.log(w.slopeProbability(0)) + 4 * Math.log(w.bearingProbability(0))
                + Math.log(w.exposureProbability(0)));
        assertThat(w.risk(0)).isCloseTo(expected, within(1e-6));
        assertThat(w.risk(0)).isCloseTo(0.12, within(1e-4));
        assertThat(w.explain(0).exposureReason()).isEqualTo("in view of op (eye-inverse, range 40000 m)");
    }

    @Test
    void penaltyZoneAddsCostButNotTime() {
        double d = 100 / GeoMath.metresPerDegreeLon(LAT0);
        double s = LAT0 + 200 / GeoMath.metresPerDegreeLat();
        double n = LAT0 + 400 / GeoMath.metresPerDegreeLat();
        List<double[][]> rings = new java.util.ArrayList<>();
        rings.add(new double[][]{{s, s, n, n, s}, {LON0 - d, LON0 + d, LON0 + d, LON0 - d, LON0 - d}});
        Threats pen = new Threats(List.of(), List.of(new ThreatZone("z", ThreatZone.Mode.PENALTY, 3, rings)), "t");
        // 200 of 1000 m inside a 3 s/s zone: cost 72 * (1 + 0.6) = 115.2 s, time 72 s; the share inside is
        // sampled every 25 m, so it is known to one sample (25 m * 3 s/s / 13.9 m/s = 5.4 s)
        ConditionsWeighting w = weighting(single(road(1000)), dry.withThreats(pen));
        assertThat(w.time(0)).isCloseTo(72, within(1e-9));
        assertThat(w.weight(0)).isCloseTo(115.2, within(5.4));
        Threats nogo = new Threats(List.of(), List.of(new ThreatZone("z", ThreatZone.Mode.NO_GO, 0, rings)), "t");
        ConditionsWeighting x = weighting(single(road(1000)), dry.withThreats(nogo));
        assertThat(x.weight(0)).isInfinite();
        assertThat(x.explain(0).closedReason()).isEqualTo("inside a no-go zone");
    }

    @Test
    void minWeightPerMetreBoundsEveryEdge() {
        java.util.Random rnd = new java.util.Random(7);
        GraphBuilder b = new GraphBuilder();
        for (int i = 0; i < 60; i++) {
            node(b, rnd.nextDouble() * 3000, rnd.nextDouble() * 3000);
        }
        for (int i = 0; i < 400; i++) {
            int u = rnd.nextInt(60);
            int v = rnd.nextInt(60);
            EdgeAttributes a = rnd.nextBoolean() ? road(Double.NaN) : terrain(Double.NaN, 1 + rnd.nextInt(5),
                    (float) (rnd.nextGaussian() * 0.2));
            a.roadClass = a.kind == EdgeKind.ROAD ? (rnd.nextBoolean() ? RoadClass.TERTIARY : RoadClass.RESIDENTIAL)
                    : RoadClass.NONE;
            a.crossSlope = (float) Math.abs(rnd.nextGaussian() * 0.2);
            b.addEdge(u, v, a, null);
        }
        Graph g = b.build();
        for (Conditions c : List.of(dry, rain, frozen)) {
            ConditionsWeighting w = weighting(g, c);
            assertThat(w.minWeightPerMetre()).isGreaterThan(0);
            for (int e = 0; e < g.edgeCount(); e++) {
                if (g.length(e) > 0) {
                    assertThat(w.weight(e) / g.length(e)).isGreaterThanOrEqualTo(w.minWeightPerMetre());
                }
                // the array read equals the explanation worked out again
                assertThat(w.weight(e)).isEqualTo(w.explain(e).weight());
            }
        }
    }

    @Test
    void explanationNamesEveryFactor() {
        String text = weighting(single(terrain(1000, 2, 0.1f)), rain).explain(0).describe();
        assertThat(text).startsWith("edge 0: closed: soil does not carry the vehicle (P 0.0000): black-soil at 37.5 %"
                + " moisture");
        assertThat(text).contains("slope    P 1.0000: grade 5.7 deg vs max 21.8 deg on offroad (mu 0.40)");
        assertThat(text).contains("bearing  P 0.0000");
        assertThat(text).contains("exposure P 1.0000: no threat in view");
    }

    @Test
    void newWeatherIsANewWeightingOverTheSameGraph() {
        Graph g = shortcutGraph();
        ConditionsWeighting a = weighting(g, dry);
        ConditionsWeighting b = weighting(g, rain);
        assertThat(b.graph()).isSameAs(a.graph());
        assertThat(a.name()).isEqualTo("conditions(radar-truck, dry-summer)");
        assertThat(b.name()).isEqualTo("conditions(radar-truck, after-rain)");
    }

    @Test
    void routeThroughImpassableGroundScoresZero() {
        // the tracked carrier's route through forest (class 5) scored for the truck: bearing 0 with the reason
        Graph g = single(terrain(1000, 5, 0));
        Conditions tracked = DRY_TRACKED;
        ConditionsWeighting wTracked = weighting(g, tracked);
        ConditionsWeighting wTruck = weighting(g, dry);
        EdgePath p = EdgePath.ofEdges(wTracked, new int[]{0}, 0);
        assertThat(RouteRobustness.evaluate(p, wTracked).value()).isGreaterThan(0.99);
        Factor b = RouteRobustness.evaluate(p, wTruck).factor(ConditionsWeighting.BEARING);
        assertThat(b.value()).isZero();
        assertThat(b.reason()).contains("closed: land class 5 is impassable for radar-truck");
    }

    @Test
    void routeThroughANoGoZoneHasZeroExposureFactor() {
        double d = 100 / GeoMath.metresPerDegreeLon(LAT0);
        double s = LAT0 + 200 / GeoMath.metresPerDegreeLat();
        double n = LAT0 + 400 / GeoMath.metresPerDegreeLat();
        List<double[][]> rings = new java.util.ArrayList<>();
        rings.add(new double[][]{{s, s, n, n, s}, {LON0 - d, LON0 + d, LON0 + d, LON0 - d, LON0 - d}});
        Threats nogo = new Threats(List.of(), List.of(new ThreatZone("z", ThreatZone.Mode.NO_GO, 0, rings)), "t");
        Graph g = single(road(1000));
        EdgePath p = EdgePath.ofEdges(weighting(g, dry), new int[]{0}, 0);
        Factor x = RouteRobustness.evaluate(p, weighting(g, dry.withThreats(nogo)))
                .factor(ConditionsWeighting.EXPOSURE);
        assertThat(x.value()).isZero();
        assertThat(x.reason()).startsWith("weakest P 0.0000, closed: inside a no-go zone");
    }
}
