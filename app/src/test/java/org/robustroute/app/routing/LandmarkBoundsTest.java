package org.robustroute.app.routing;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.robustroute.app.NeudrossenfeldGraph;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.RoadClass;
import org.robustroute.graph.RoadSpeeds;
import org.robustroute.graph.osm.RoadConfig;
import org.robustroute.graph.routing.LandmarkConfig;
import org.robustroute.graph.routing.LowerBoundSpeeds;
import org.robustroute.graph.routing.RoutingConfig;
import org.robustroute.robustness.Vehicle;
import org.robustroute.robustness.config.VehicleLoader;

/** The landmark bounds of routing.yaml hold for every vehicle of config/vehicles and the plain weightings. */
class LandmarkBoundsTest {
    private static final ConfigSource CONFIG = new ConfigSource(NeudrossenfeldGraph.ROOT.resolve("config"));

    private static List<String> vehicles() throws IOException {
        try (Stream<Path> s = Files.list(NeudrossenfeldGraph.ROOT.resolve("config/vehicles"))) {
            return s.map(p -> p.getFileName().toString()).filter(n -> n.endsWith(".yaml"))
                    .map(n -> n.substring(0, n.length() - 5)).sorted().toList();
        }
    }

    @Test
    void noVehicleNorPlainWeightingIsFasterThanTheBounds() throws IOException {
        LowerBoundSpeeds b = LandmarkConfig.load(CONFIG).speeds();
        RoutingConfig rc = RoutingConfig.load(CONFIG);
        RoadSpeeds roads = RoadConfig.load(CONFIG);
        assertThat(rc.topSpeedKmh()).isLessThanOrEqualTo(b.roadKmh());
        for (RoadClass c : RoadClass.values()) {
            if (roads.speedKmh(c) > 0) {
                assertThat(Math.min(roads.speedKmh(c), b.roadKmh())).as("class %s", c)
                        .isLessThanOrEqualTo(b.classKmh()[c.ordinal()]);
            }
        }
        List<String> names = vehicles();
        assertThat(names).contains("radar-truck", "tracked-carrier");
        for (int lc = 0; lc < 256; lc++) {
            assertThat(rc.offRoadSpeedKmh()).as("plain off-road on class %d", lc).isLessThanOrEqualTo(b.landKmh(lc));
        }
        for (String name : names) {
            Vehicle v = VehicleLoader.load(CONFIG, name);
            assertThat(v.topSpeedKmh()).as(name).isLessThanOrEqualTo(b.roadKmh());
            for (int lc = 1; lc < 256; lc++) {
                assertThat(v.offRoadSpeedKmh() * v.speedFactor(lc)).as("%s on class %d", name, lc)
                        .isLessThanOrEqualTo(b.landKmh(lc));
            }
        }
    }
}
