package org.robustroute.app.conditions;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.robustroute.app.NeudrossenfeldGraph;
import org.robustroute.graph.GeoMath;
import org.robustroute.graph.Graph;
import org.robustroute.graph.NodeKind;
import org.robustroute.graph.Progress;
import org.robustroute.graph.osm.OsmImporter;
import org.robustroute.graph.routing.AlgorithmKind;
import org.robustroute.graph.routing.EdgePath;
import org.robustroute.graph.routing.Router;
import org.robustroute.robustness.Conditions;
import org.robustroute.robustness.ConditionsWeighting;
import org.robustroute.robustness.Weather;
import org.robustroute.robustness.index.Factor;
import org.robustroute.robustness.index.RobustnessIndex;
import org.robustroute.robustness.index.RouteRobustness;
import org.robustroute.terrain.TerrainParams;
import org.robustroute.terrain.TerrainPreprocessor;

/**
 * A route's factors do not depend on the terrain grid (MODELS.md section 2): the same origin and destination on
 * the real merged graph of North Bayreuth at 20 m and at 10 m spacing give every factor within 2 % in -ln P.
 */
class GridInvarianceNorthBayreuthTest {
    static Graph coarse;
    static Graph fine;

    @BeforeAll
    static void buildBothGrids() {
        NeudrossenfeldGraph f = NeudrossenfeldGraph.get();
        coarse = f.graph;
        assertThat(TerrainParams.load(f.config).spacingM()).isEqualTo(20);
        Graph roads = OsmImporter.importFile(NeudrossenfeldGraph.DATA.resolve("north-bayreuth.osm.pbf"), f.speeds,
                Progress.NONE).graph();
        TerrainParams params = TerrainParams.load(f.config).withBbox(NeudrossenfeldGraph.AREA).withSpacing(10);
        fine = TerrainPreprocessor.run(roads, NeudrossenfeldGraph.DATA.resolve("north-bayreuth.osm.pbf"),
                List.of(NeudrossenfeldGraph.DATA.resolve("north-bayreuth_srtm3_dem.tif")),
                List.of(NeudrossenfeldGraph.DATA.resolve("north-bayreuth_landclass_las.tif")), params, Double.NaN,
                f.config, Progress.NONE).graph();
    }

    private static int nearestRoadNode(Graph g, double[] ll) {
        int best = -1;
        double bestD = Double.MAX_VALUE;
        for (int n = 0; n < g.nodeCount(); n++) {
            if (g.isNode(n) && g.nodeKind(n) == NodeKind.ROAD) {
                double d = GeoMath.haversine(ll[0], ll[1], g.lat(n), g.lon(n));
                if (d < bestD) {
                    bestD = d;
                    best = n;
                }
            }
        }
        return best;
    }

    private static RobustnessIndex score(Graph g, Conditions c) {
        ConditionsWeighting w = new ConditionsWeighting(g, NeudrossenfeldGraph.get().speeds, c);
        EdgePath p = new Router(w, AlgorithmKind.ASTAR).route(nearestRoadNode(g, NeudrossenfeldGraph.FROM),
                nearestRoadNode(g, NeudrossenfeldGraph.TO));
        assertThat(p).isNotNull();
        return RouteRobustness.evaluate(p, w);
    }

    private static void assertInvariant(Conditions c) {
        RobustnessIndex a = score(coarse, c);
        RobustnessIndex b = score(fine, c);
        for (Factor f : a.factors()) {
            double ra = -Math.log(f.value());
            double rb = -Math.log(b.factor(f.name()).value());
            System.out.printf(Locale.ROOT, "%s %-8s -ln P 20 m %.6f, 10 m %.6f (P %.4f, %.4f)%n", c.weather().name(),
                    f.name(), ra, rb, f.value(), b.factor(f.name()).value());
            assertThat(rb).as("%s %s", c.weather().name(), f.name()).isCloseTo(ra,
                    org.assertj.core.api.Assertions.within(0.02 * Math.max(ra, rb) + 1e-6));
        }
    }

    @Test
    void drySummerFactorsAgreeAt20And10Metres() {
        assertInvariant(Conditions.load(NeudrossenfeldGraph.get().config, null, "dry-summer", null));
    }

    @Test
    void dampGroundFactorsAgreeAt20And10Metres() {
        // 26 % moisture without rain: the fields carry with P about 0.93 per unit, so the bearing factor is uncertain
        Conditions c = Conditions.load(NeudrossenfeldGraph.get().config, null, "dry-summer", null);
        assertInvariant(c.withWeather(new Weather("damp", 26, 0, 12, 0, 0, null)));
    }
}
