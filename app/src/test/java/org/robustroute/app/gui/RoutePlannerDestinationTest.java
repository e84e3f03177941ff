package org.robustroute.app.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.robustroute.app.gui.map.LatLon;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Progress;
import org.robustroute.graph.index.LocationIndex;
import org.robustroute.graph.osm.OsmImporter;
import org.robustroute.graph.osm.RoadConfig;
import org.robustroute.graph.routing.AlgorithmKind;
import org.robustroute.graph.routing.EdgePath;
import org.robustroute.robustness.Conditions;
import org.robustroute.robustness.ConditionsWeighting;

/**
 * The desktop plans like {@code route}: destination-only streets (testdata/osm/rules-destination.osm) carry a
 * route that starts or ends on them, never through traffic, in Generate, checkpoint routes and the front.
 */
class RoutePlannerDestinationTest {
    private static final Path ROOT = Path.of(System.getProperty("robustroute.root", "."));
    private static final ConfigSource CONFIG = new ConfigSource(ROOT.resolve("config"));
    private static final Graph G = OsmImporter.importFile(ROOT.resolve("testdata/osm/rules-destination.osm"),
            RoadConfig.load(CONFIG), Progress.NONE).graph();
    private static final RoutePlanner PLANNER = new RoutePlanner(G, new LocationIndex(G),
            new ConditionsWeighting(G, RoadConfig.load(CONFIG), Conditions.load(CONFIG, "radar-truck", "dry-summer",
                    null)), AlgorithmKind.BIDIJKSTRA, 200);
    /** Node 1 (west end of the main road), node 4 (east end) and node 7 (end of destination street 43). */
    private static final LatLon WEST = new LatLon(50.0, 11.5);
    private static final LatLon EAST = new LatLon(50.0, 11.505);
    private static final LatLon END_OF_43 = new LatLon(49.999, 11.503);

    @Test
    void throughTrafficKeepsToTheMainRoadInGenerateAndCheckpointRoutes() {
        RoutePlanner.Generated g = PLANNER.generate(WEST, EAST, Progress.NONE);
        assertThat(ways(g.routes().get(0).path())).containsExactly(40L);
        assertThat(ways(PLANNER.route(List.of(WEST, EAST)))).containsExactly(40L);
        for (RoutePlanner.FrontRoute f : PLANNER.front(WEST, EAST)) {
            assertThat(ways(f.route().path())).as("front route %s", f.kind()).containsExactly(40L);
        }
    }

    @Test
    void aRouteEndingOnADestinationStreetUsesItAndItsSimulationKeepsOnlyThatZoneOpen() {
        EdgePath to7 = PLANNER.route(List.of(WEST, END_OF_43));
        assertThat(ways(to7)).containsExactly(40L, 41L, 43L);
        org.robustroute.graph.Weighting sim = PLANNER.forRoutes(List.of(to7));
        EdgePath east = PLANNER.route(List.of(WEST, EAST));
        assertThat(sim.weight(to7.edges()[to7.edges().length - 1])).as("street 43, the route's end").isFinite();
        assertThat(edgesOf(42).stream().mapToDouble(sim::weight).min().orElseThrow())
                .as("street 42 is destination-only and touches the zone of the route's end: open").isFinite();
        assertThat(PLANNER.forRoutes(List.of(east)).weight(edgesOf(43).get(0)))
                .as("for a through route street 43 stays closed to detours").isInfinite();
    }

    private static List<Integer> edgesOf(long way) {
        List<Integer> out = new java.util.ArrayList<>();
        for (int e = 0; e < G.edgeCount(); e++) {
            if (G.osmWayId(e) == way) {
                out.add(e);
            }
        }
        return out;
    }

    private static List<Long> ways(EdgePath p) {
        Set<Long> out = new LinkedHashSet<>();
        for (int e : p.edges()) {
            out.add(G.osmWayId(e));
        }
        return List.copyOf(out);
    }
}
