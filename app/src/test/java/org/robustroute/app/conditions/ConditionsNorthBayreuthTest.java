package org.robustroute.app.conditions;

import org.robustroute.app.NeudrossenfeldGraph;
import org.robustroute.graph.routing.EdgePath;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.EdgeKind;
import org.robustroute.graph.Graph;
import org.robustroute.graph.RoadSpeeds;
import org.robustroute.graph.routing.AlgorithmKind;
import org.robustroute.graph.routing.EdgePath.Segment;
import org.robustroute.graph.routing.Router;
import org.robustroute.robustness.Conditions;
import org.robustroute.robustness.ConditionsWeighting;
import org.robustroute.robustness.index.Factor;
import org.robustroute.robustness.index.RobustnessIndex;
import org.robustroute.robustness.index.RouteRobustness;

/**
 * Weather changes routes on the real merged road + terrain graph of North Bayreuth (a 2.9 km x 3.3 km part
 * of the study area east of Neudrossenfeld, 20 m terrain grid from the SRTM DEM and the LAS class raster).
 */
class ConditionsNorthBayreuthTest {
    static final double[] FROM = NeudrossenfeldGraph.FROM;
    static final double[] TO = NeudrossenfeldGraph.TO;

    static Graph graph;
    static RoadSpeeds speeds;
    static ConfigSource config;

    @BeforeAll
    static void buildMergedGraph() {
        NeudrossenfeldGraph fixture = NeudrossenfeldGraph.get();
        graph = fixture.graph;
        speeds = fixture.speeds;
        config = fixture.config;
    }

    private static int nearestRoadNode(double[] ll) {
        return NeudrossenfeldGraph.get().nearestRoadNode(ll);
    }

    private static double offRoadMetres(EdgePath p) {
        double m = 0;
        for (Segment s : p.segments()) {
            if (graph.edgeKind(s.edge()) != EdgeKind.ROAD) {
                m += s.share() * graph.length(s.edge());
            }
        }
        return m;
    }

    @Test
    void dryRouteCutsAcrossFieldsThatAfterRainCloses() {
        ConditionsWeighting dry = new ConditionsWeighting(graph, speeds, Conditions.load(config, null, "dry-summer",
                null));
        ConditionsWeighting wet = new ConditionsWeighting(graph, speeds, Conditions.load(config, null, "after-rain",
                null));
        int s = nearestRoadNode(FROM);
        int t = nearestRoadNode(TO);
        EdgePath pDry = new Router(dry, AlgorithmKind.ASTAR).route(s, t);
        EdgePath pWet = new Router(wet, AlgorithmKind.ASTAR).route(s, t);
        assertThat(pDry).isNotNull();
        assertThat(pWet).isNotNull();

        // the dry route drives more than 500 m off-road; after rain every one of those edges is closed
        assertThat(offRoadMetres(pDry)).isGreaterThan(500);
        int closedByRain = 0;
        for (Segment seg : pDry.segments()) {
            if (graph.edgeKind(seg.edge()) != EdgeKind.ROAD) {
                assertThat(dry.weight(seg.edge())).isFinite();
                if (wet.weight(seg.edge()) == Double.POSITIVE_INFINITY) {
                    closedByRain++;
                }
            }
        }
        assertThat(closedByRain).isGreaterThan(0);
        // after rain the route keeps to the roads and takes longer
        assertThat(offRoadMetres(pWet)).isZero();
        assertThat(pWet.timeS()).isGreaterThan(pDry.timeS());

        // the same (dry) route scored under both weathers: the index falls, bearing is the reason, placed on an
        // off-road edge of the route inside the area
        RobustnessIndex iDry = RouteRobustness.evaluate(pDry, dry);
        RobustnessIndex iWet = RouteRobustness.evaluate(pDry, wet);
        assertThat(iDry.value()).isGreaterThan(0.9);
        // saturated black soil under the MMP: P = Phi(-10.7) per edge, practically 0
        assertThat(iWet.value()).isLessThan(iDry.value()).isLessThan(1e-20);
        Factor bearing = iWet.factor(ConditionsWeighting.BEARING);
        assertThat(iWet.weakest().name()).isEqualTo(ConditionsWeighting.BEARING);
        assertThat(bearing.value()).isLessThan(1e-20);
        assertThat(graph.edgeKind(bearing.edge())).isNotEqualTo(EdgeKind.ROAD);
        assertThat(NeudrossenfeldGraph.AREA.contains(bearing.lat(), bearing.lon())).isTrue();
        assertThat(bearing.reason()).contains("soil does not carry the vehicle").contains("black-soil");
        System.out.printf(java.util.Locale.ROOT, "dry: %.0f s, %.0f m off-road, %s%nafter rain: %.0f s%n"
                        + "dry route after rain: %s%n", pDry.timeS(), offRoadMetres(pDry), iDry.describe(),
                pWet.timeS(), iWet.describe());
        // the after-rain route is fully usable after rain
        assertThat(RouteRobustness.evaluate(pWet, wet).factor(ConditionsWeighting.BEARING).value())
                .isGreaterThan(0.9);
    }
}
