package org.robustroute.robustness.exposure;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.EdgeAttributes;
import org.robustroute.graph.EdgeKind;
import org.robustroute.graph.GeoMath;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphBuilder;
import org.robustroute.graph.NodeKind;
import org.robustroute.graph.Surface;

class ExposureModelsTest {
    private static final double LAT0 = 50.0;
    private static final double LON0 = 11.6;
    private static final double M_LAT = GeoMath.metresPerDegreeLat();

    @Test
    void eyeModelsAreOneAtTheCentreAndHalfAtHalfRange() {
        for (ThreatKind k : List.of(ThreatKind.EYE_LINEAR, ThreatKind.EYE_EXPONENTIAL, ThreatKind.EYE_INVERSE)) {
            assertThat(k.rate(0, 1000, 1)).as(k.configName()).isEqualTo(1);
            assertThat(k.rate(500, 1000, 1)).as(k.configName()).isCloseTo(0.5, within(1e-12));
            assertThat(k.rate(1001, 1000, 1)).as(k.configName()).isZero();
        }
        // linear at 3/4 range: 0.25; exponential at r_max: 2^-2 = 0.25; inverse at r_max: 1000 / 4000 = 0.25,
        // inverse at r_max / 8: min(1, 2) = 1
        assertThat(ThreatKind.EYE_LINEAR.rate(750, 1000, 1)).isCloseTo(0.25, within(1e-12));
        assertThat(ThreatKind.EYE_EXPONENTIAL.rate(1000, 1000, 1)).isCloseTo(0.25, within(1e-12));
        assertThat(ThreatKind.EYE_INVERSE.rate(1000, 1000, 1)).isCloseTo(0.25, within(1e-12));
        assertThat(ThreatKind.EYE_INVERSE.rate(125, 1000, 1)).isEqualTo(1);
    }

    @Test
    void radarAspectFactorOfTheTruck() {
        // l_w 2.5 m, l_l 8 m. Heading at the radar (theta 0): L = l_w -> 2.5 / 8 = 0.3125; broadside: 1;
        // 45 deg: sqrt((6.25 + 64) / 2) / 8 = 0.740829
        assertThat(ThreatKind.aspectFactor(1, 2.5, 8)).isCloseTo(0.3125, within(1e-12));
        assertThat(ThreatKind.aspectFactor(0, 2.5, 8)).isCloseTo(1, within(1e-12));
        assertThat(ThreatKind.aspectFactor(Math.cos(Math.PI / 4), 2.5, 8)).isCloseTo(0.740829, within(1e-6));
        assertThat(ThreatKind.RADAR.rate(900, 1000, 0.3125)).isEqualTo(0.3125);
        assertThat(ThreatKind.RADAR.rate(1100, 1000, 0.3125)).isZero();
    }

    /** Flat ground at 400 m with a ridge 60 m high and 100 m wide, 500 m north of (LAT0, LON0). */
    private static final ElevationModel RIDGE = (lat, lon) -> {
        double north = (lat - LAT0) * M_LAT;
        return 400 + 60 * Math.exp(-Math.pow((north - 500) / 50, 2));
    };

    private static final ElevationModel FLAT = (lat, lon) -> 400;

    @Test
    void hillBetweenThreatAndVehicleHidesTheVehicle() {
        LineOfSight flat = new LineOfSight(FLAT, 10);
        LineOfSight ridge = new LineOfSight(RIDGE, 10);
        double latBehind = LAT0 + 1000 / M_LAT;
        double latBefore = LAT0 + 300 / M_LAT;
        assertThat(flat.visible(LAT0, LON0, 2, latBehind, LON0, 3)).isTrue();
        // sight line from 402 m to 403 m passes the 460 m ridge top: hidden
        assertThat(ridge.visible(LAT0, LON0, 2, latBehind, LON0, 3)).isFalse();
        // in front of the ridge nothing blocks
        assertThat(ridge.visible(LAT0, LON0, 2, latBefore, LON0, 3)).isTrue();
        // on a 200 m mast the observer looks over it
        assertThat(ridge.visible(LAT0, LON0, 200, latBehind, LON0, 3)).isTrue();
    }

    /** One terrain edge and its reverse going north from {@code fromM} to {@code toM} metres of (LAT0, LON0). */
    private static Graph northEdge(double fromM, double toM) {
        GraphBuilder b = new GraphBuilder();
        int a = b.addNode(LAT0 + fromM / M_LAT, LON0, 400, NodeKind.TERRAIN);
        int c = b.addNode(LAT0 + toM / M_LAT, LON0, 400, NodeKind.TERRAIN);
        EdgeAttributes at = new EdgeAttributes();
        at.kind = EdgeKind.TERRAIN;
        at.surface = Surface.OFFROAD;
        at.landClass = 2;
        b.addEdge(a, c, at, null);
        b.addEdge(c, a, at, null);
        return b.build();
    }

    @Test
    void linearEyeAlongARadiusIntegratesToHalfTheRange() {
        // edge from the observer out to r_max = 1000 m: integral of (1 - r / 1000) dr = 500 m;
        // lambda = 0.06 / min = 0.001 / s -> 0.5 (metres per second; divide by the speed for the hazard)
        Graph g = northEdge(0, 1000);
        Threats t = new Threats(List.of(new PointThreat("op", ThreatKind.EYE_LINEAR, LAT0, LON0, 1000, 0.06, 2)),
                List.of(), "test");
        EdgeExposure x = new EdgeExposure(g, t, 2.5, 8, 3, new LineOfSight(FLAT, 10), 5);
        assertThat(x.hazardMetres(0)).isCloseTo(0.5, within(1e-3));
        assertThat(x.hazardMetres(1)).isCloseTo(0.5, within(1e-3));
        assertThat(x.worstThreat(0).name()).isEqualTo("op");
    }

    @Test
    void edgeBehindTheRidgeIsNotExposed() {
        Graph g = northEdge(700, 900);
        Threats t = new Threats(List.of(new PointThreat("op", ThreatKind.EYE_LINEAR, LAT0, LON0, 1000, 0.06, 2)),
                List.of(), "test");
        assertThat(new EdgeExposure(g, t, 2.5, 8, 3, new LineOfSight(FLAT, 10), 5).hazardMetres(0))
                .isGreaterThan(0);
        assertThat(new EdgeExposure(g, t, 2.5, 8, 3, new LineOfSight(RIDGE, 10), 5).hazardMetres(0)).isZero();
    }

    @Test
    void radarSeesTheNarrowFaceOfARadialEdge() {
        // radar range 2 km, edge 0 .. 1000 m radial: f = aspect 2.5 / 8 throughout -> 0.3125 * 1000 m * 0.001
        Graph g = northEdge(0, 1000);
        Threats t = new Threats(List.of(new PointThreat("r", ThreatKind.RADAR, LAT0, LON0, 2000, 0.06, 2)),
                List.of(), "test");
        EdgeExposure x = new EdgeExposure(g, t, 2.5, 8, 3, new LineOfSight(null, 10), 5);
        assertThat(x.hazardMetres(0)).isCloseTo(0.3125, within(1e-3));
    }

    private static ThreatZone square(ThreatZone.Mode mode, double penalty, double southM, double northM) {
        double d = 100 / GeoMath.metresPerDegreeLon(LAT0);
        double s = LAT0 + southM / M_LAT;
        double n = LAT0 + northM / M_LAT;
        double[][] ring = {{s, s, n, n, s}, {LON0 - d, LON0 + d, LON0 + d, LON0 - d, LON0 - d}};
        List<double[][]> rings = new java.util.ArrayList<>();
        rings.add(ring);
        return new ThreatZone("z", mode, penalty, rings);
    }

    @Test
    void zonesContainAndTouch() {
        ThreatZone z = square(ThreatZone.Mode.NO_GO, 0, 200, 400);
        assertThat(z.contains(LAT0 + 300 / M_LAT, LON0)).isTrue();
        assertThat(z.contains(LAT0 + 500 / M_LAT, LON0)).isFalse();
        // a segment passing straight through touches although both ends are outside
        assertThat(z.touches(LAT0, LON0, LAT0 + 600 / M_LAT, LON0)).isTrue();
        assertThat(z.touches(LAT0 + 500 / M_LAT, LON0, LAT0 + 600 / M_LAT, LON0)).isFalse();
    }

    @Test
    void penaltyZoneAddsSecondsForTheShareInside() {
        // a 1000 m edge with 200 m inside a 3 s/s zone: average penalty 3 * 0.2 = 0.6 s per s
        Graph g = northEdge(0, 1000);
        Threats t = new Threats(List.of(), List.of(square(ThreatZone.Mode.PENALTY, 3, 200, 400)), "test");
        EdgeExposure x = new EdgeExposure(g, t, 2.5, 8, 3, new LineOfSight(null, 10), 5);
        assertThat(x.penaltyRate(0)).isCloseTo(0.6, within(0.01));
        assertThat(x.noGo(0)).isFalse();
        Threats nogo = new Threats(List.of(), List.of(square(ThreatZone.Mode.NO_GO, 0, 200, 400)), "test");
        assertThat(new EdgeExposure(g, nogo, 2.5, 8, 3, new LineOfSight(null, 10), 5).noGo(1)).isTrue();
    }
}
