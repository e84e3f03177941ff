package org.robustroute.robustness.exposure;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;
import org.robustroute.graph.GeoMath;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphBuilder;
import org.robustroute.graph.NodeKind;

class GridElevationModelTest {
    private static final double LAT0 = 50.0;
    private static final double LON0 = 11.6;

    /** Nodes every 20 m on a 1 km square, elevation 400 m + 0.05 * metres east (a 5 % plane). */
    private static Graph plane() {
        GraphBuilder b = new GraphBuilder();
        double mLat = GeoMath.metresPerDegreeLat();
        double mLon = GeoMath.metresPerDegreeLon(LAT0);
        for (int i = 0; i <= 50; i++) {
            for (int j = 0; j <= 50; j++) {
                b.addNode(LAT0 + 20 * i / mLat, LON0 + 20 * j / mLon, (float) (400 + 0.05 * 20 * j), NodeKind.TERRAIN);
            }
        }
        b.addNode(LAT0 + 0.5, LON0, Float.NaN, NodeKind.ROAD);
        return b.build();
    }

    @Test
    void reproducesAPlaneBetweenNodes() {
        GridElevationModel m = GridElevationModel.of(plane(), 30);
        double mLon = GeoMath.metresPerDegreeLon(LAT0);
        double mLat = GeoMath.metresPerDegreeLat();
        for (double east = 100; east <= 900; east += 37) {
            // averaging nodes into 30 m cells and interpolating between cell centres keeps a plane to within
            // half a node spacing of slope: 0.05 * 10 m = 0.5 m
            assertThat(m.elevation(LAT0 + 500 / mLat, LON0 + east / mLon)).isCloseTo(400 + 0.05 * east, within(0.5));
        }
    }

    @Test
    void unknownOutsideTheNodes() {
        GridElevationModel m = GridElevationModel.of(plane(), 30);
        assertThat(m.elevation(LAT0 - 0.1, LON0)).isNaN();
    }

    @Test
    void graphWithoutElevationsHasNoModel() {
        GraphBuilder b = new GraphBuilder();
        b.addNode(LAT0, LON0, Float.NaN, NodeKind.ROAD);
        assertThat(GridElevationModel.of(b.build(), 30)).isNull();
    }
}
