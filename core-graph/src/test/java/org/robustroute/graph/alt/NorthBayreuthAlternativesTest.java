package org.robustroute.graph.alt;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.FastestWeighting;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Progress;
import org.robustroute.graph.index.LocationIndex;
import org.robustroute.graph.osm.OsmImporter;
import org.robustroute.graph.osm.RoadConfig;
import org.robustroute.graph.routing.RoutingConfig;
import org.robustroute.graph.routing.Snap;

/** Alternatives on the real North Bayreuth road graph (../shared/data, see PROVENANCE.md). */
class NorthBayreuthAlternativesTest {
    /** The four car bridges over the Roter Main (PROVENANCE.md). */
    static final Set<Long> CAR_BRIDGES = Set.of(14178466L, 14178463L, 25444767L, 14178505L);

    static Graph graph;
    static FastestWeighting fastest;
    static LocationIndex index;

    @BeforeAll
    static void importGraph() {
        String root = System.getProperty("robustroute.root");
        assertThat(root).as("system property robustroute.root (set by surefire)").isNotNull();
        Path pbf = Path.of(root).resolve("../shared/data/north-bayreuth.osm.pbf").normalize();
        assertThat(pbf).as("real data file %s (see PROVENANCE.md)", pbf).exists();
        graph = OsmImporter.importFile(pbf, RoadConfig.load(), Progress.NONE).graph();
        RoutingConfig rc = RoutingConfig.load(ConfigSource.defaults());
        fastest = new FastestWeighting(graph, RoadConfig.load(), rc.topSpeedKmh(), rc.offRoadSpeedKmh());
        index = new LocationIndex(graph);
    }

    /** @return the car bridges over the Roter Main the route drives over, in travel order */
    static List<Long> bridges(Alternative a) {
        Set<Long> out = new LinkedHashSet<>();
        for (int e : a.path().edges()) {
            if (CAR_BRIDGES.contains(graph.osmWayId(e))) {
                out.add(graph.osmWayId(e));
            }
        }
        return new ArrayList<>(out);
    }

    /*
     * From (50.030, 11.560) north-east of the Roter Main to (49.980, 11.490) south-west of it. The best route
     * crosses on bridge 14178463; through 14178466 (stretch 1.05) the route shares most of its length with the best
     * one, so sharing rejects it; 14178505 (stretch 1.13) gives a route sharing 12 % with the best.
     */
    @Test
    void alternativesFromNorthEastToSouthWestCrossTheRoterMainOnDifferentBridges() {
        Snap from = index.snap(50.030, 11.560);
        Snap to = index.snap(49.980, 11.490);
        AlternativeSet set = new AlternativeRoutes(fastest, AlternativeParams.defaults()).find(from, to);
        assertThat(set.routes()).hasSizeGreaterThanOrEqualTo(2);
        Set<Long> used = new LinkedHashSet<>();
        for (Alternative a : set.routes()) {
            List<Long> b = bridges(a);
            assertThat(b).as("route via %d crosses the river once, on a car bridge", a.viaNode()).hasSize(1);
            used.add(b.get(0));
            assertThat(a.stretch()).isLessThanOrEqualTo(1.4 + 1e-9);
            assertThat(a.locallyOptimal()).isTrue();
        }
        assertThat(bridges(set.routes().get(1))).as("the first alternative uses another bridge than the best")
                .doesNotContainAnyElementsOf(bridges(set.best()));
        assertThat(used).hasSizeGreaterThanOrEqualTo(2);
    }

    @Test
    void atGraphHopperLimitsTheAlternativeStillUsesAnotherBridge() {
        Snap from = index.snap(50.030, 11.560);
        Snap to = index.snap(49.980, 11.490);
        AlternativeSet set = new AlternativeRoutes(fastest, AlternativeParams.graphHopper()).find(from, to);
        assertThat(set.routes()).hasSizeGreaterThanOrEqualTo(2);
        assertThat(bridges(set.routes().get(1))).doesNotContainAnyElementsOf(bridges(set.best()));
    }
}
