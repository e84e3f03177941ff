package org.robustroute.terrain;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.GeoMath;
import org.robustroute.graph.TerrainCells;

/** The short-segment distance used for terrain and link edges agrees with the exact geodesic. */
class ShortDistanceTest {
    @Test
    void agreesWithTheGeodesicToAMillimetreUpToHalfAKilometre() {
        Random r = new Random(7);
        for (int k = 0; k < 20_000; k++) {
            double lat = -80 + 160 * r.nextDouble();
            double lon = -180 + 360 * r.nextDouble();
            double d = 500 * r.nextDouble();
            double bearing = 2 * Math.PI * r.nextDouble();
            double lat2 = lat + d * Math.cos(bearing) / GeoMath.metresPerDegreeLat();
            double lon2 = lon + d * Math.sin(bearing) / GeoMath.metresPerDegreeLon(lat);
            assertThat(TerrainCells.shortDistance(lat, lon, lat2, lon2))
                    .isCloseTo(GeoMath.distance(lat, lon, lat2, lon2), within(1e-3));
        }
    }
}
