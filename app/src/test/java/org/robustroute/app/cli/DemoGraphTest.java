package org.robustroute.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.osm.RoadConfig;
import org.robustroute.graph.routing.LandmarkConfig;
import org.robustroute.graph.routing.Landmarks;
import org.robustroute.graph.routing.LowerBoundSpeeds;
import org.junit.jupiter.api.Test;

class DemoGraphTest {
    private static final ConfigSource CS = ConfigSource.defaults();
    private static final LowerBoundSpeeds PACKAGED = LandmarkConfig.load(CS).speeds();

    /** Two landmarks over three nodes; the distances do not matter to the comparison. */
    private static Landmarks two(LowerBoundSpeeds speeds) {
        return new Landmarks(new int[]{0, 2}, new int[3 * 2 * 2], speeds);
    }

    @Test
    void landmarksOfTheCountAndMetricAskedForAreKept() {
        assertThat(DemoGraph.landmarkMismatch(two(PACKAGED), new LandmarkConfig(2, PACKAGED))).isNull();
        assertThat(DemoGraph.landmarkMismatch(null, new LandmarkConfig(0, PACKAGED))).isNull();
    }

    @Test
    void anotherCountIsNamedWithBothCounts() {
        assertThat(DemoGraph.landmarkMismatch(two(PACKAGED), new LandmarkConfig(32, PACKAGED)))
                .isEqualTo("its graph has 2 landmarks, routing.yaml asks for 32");
        assertThat(DemoGraph.landmarkMismatch(null, new LandmarkConfig(8, PACKAGED)))
                .isEqualTo("its graph has 0 landmarks, routing.yaml asks for 8");
    }

    @Test
    void anotherLowerBoundMetricIsStale() {
        LowerBoundSpeeds slower = LowerBoundSpeeds.of(80, 30, RoadConfig.load(CS));
        assertThat(DemoGraph.landmarkMismatch(two(slower), new LandmarkConfig(2, PACKAGED)))
                .isEqualTo("its landmarks were computed on another lower-bound metric than routing.yaml's");
    }
}
