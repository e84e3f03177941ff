package org.robustroute.graph.alt;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import org.robustroute.graph.EdgeAttributes;
import org.robustroute.graph.EdgeKind;
import org.robustroute.graph.FastestWeighting;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphBuilder;
import org.robustroute.graph.NodeKind;
import org.robustroute.graph.TestGraphs;
import org.robustroute.graph.routing.AlgorithmKind;
import org.robustroute.graph.routing.EdgePath;
import org.robustroute.graph.routing.Router;
import org.robustroute.graph.routing.Snap;

/** Alternative routes on hand-drawn graphs whose admissible alternatives are known. Grid x = 71 m, y = 111 m. */
class AlternativeRoutesTest {

    /*
     *  0 ------ 1 ------ 2 ------ 3     top rail, 50 km/h; s = 0, t = 3
     *  |        :        :        |     outer rungs 50 km/h, inner rungs (:) 10 km/h
     *  4 ------ 5 ------ 6 ------ 7     bottom rail, 50 km/h
     * The only admissible alternative is the whole bottom rail (stretch 1.26); dropping down an inner rung costs
     * more than 1.4 times the best.
     */
    @ParameterizedTest
    @EnumSource(AlternativeParams.Ranking.class)
    void ladderGivesTheOtherRail(AlternativeParams.Ranking ranking) {
        TestGraphs.Grid grid = new TestGraphs.Grid();
        int[] top = {grid.node(0, 0), grid.node(4, 0), grid.node(8, 0), grid.node(12, 0)};
        int[] bottom = {grid.node(0, 1), grid.node(4, 1), grid.node(8, 1), grid.node(12, 1)};
        for (int i = 0; i < 3; i++) {
            grid.road(top[i], top[i + 1], 50).road(bottom[i], bottom[i + 1], 50);
        }
        for (int i = 0; i < 4; i++) {
            grid.road(top[i], bottom[i], i == 0 || i == 3 ? 50 : 10);
        }
        Graph g = grid.build();
        AlternativeSet set = new AlternativeRoutes(TestGraphs.fastest(g),
                AlternativeParams.defaults().withRanking(ranking)).find(top[0], top[3]);
        assertThat(set.routes()).hasSize(2);
        assertThat(set.routes().get(0).path().nodes()).containsExactly(top);
        assertThat(set.routes().get(1).path().nodes()).containsExactly(top[0], bottom[0], bottom[1], bottom[2],
                bottom[3], top[3]);
        Alternative alt = set.routes().get(1);
        assertThat(alt.stretch()).isCloseTo(alt.lengthM() / set.best().lengthM(), within(1e-9));
        assertThat(alt.stretch()).isBetween(1.2, 1.3);
        assertThat(alt.sharingWithBest()).isZero();
        assertThat(alt.locallyOptimal()).isTrue();
        assertThat(alt.timeS()).isCloseTo(alt.lengthM() / (50 / 3.6), within(1e-6));
    }

    /*
     *        1 ------------ 2          top road 50 km/h
     *       /                \
     *  s = 0                  3 = t
     *       \                /
     *        4 ------------ 5          bottom road 40 km/h, same shape: stretch 1.25
     */
    private static int[] parallel(TestGraphs.Grid grid) {
        int s = grid.node(0, 1);
        int a = grid.node(2, 0);
        int b = grid.node(12, 0);
        int t = grid.node(14, 1);
        int c = grid.node(2, 2);
        int d = grid.node(12, 2);
        grid.road(s, a, 50).road(a, b, 50).road(b, t, 50);
        grid.road(s, c, 40).road(c, d, 40).road(d, t, 40);
        return new int[]{s, a, b, t, c, d};
    }

    @Test
    void twoParallelRoadsAreBothOfferedWithinTheStretch() {
        TestGraphs.Grid grid = new TestGraphs.Grid();
        int[] n = parallel(grid);
        Graph g = grid.build();
        AlternativeSet set = new AlternativeRoutes(TestGraphs.fastest(g), AlternativeParams.defaults())
                .find(n[0], n[3]);
        assertThat(set.routes()).hasSize(2);
        assertThat(set.routes().get(0).path().nodes()).containsExactly(n[0], n[1], n[2], n[3]);
        assertThat(set.routes().get(1).path().nodes()).containsExactly(n[0], n[4], n[5], n[3]);
        assertThat(set.routes().get(1).stretch()).isCloseTo(1.25, within(1e-3));
    }

    @Test
    void parallelRoadBeyondTheStretchIsNotOffered() {
        TestGraphs.Grid grid = new TestGraphs.Grid();
        int[] n = parallel(grid);
        Graph g = grid.build();
        AlternativeSet set = new AlternativeRoutes(TestGraphs.fastest(g),
                AlternativeParams.defaults().withMaxStretch(1.2)).find(n[0], n[3]);
        assertThat(set.routes()).hasSize(1);
        assertThat(set.candidates()).isZero();
    }

    @Test
    void snappedEndsPartWayAlongEdgesGiveTheSameRoutesAsTheRouter() {
        TestGraphs.Grid grid = new TestGraphs.Grid();
        int[] n = parallel(grid);
        Graph g = grid.build();
        FastestWeighting w = TestGraphs.fastest(g);
        Snap from = new Snap(g.findEdge(n[0], n[1]), 0.3, 0, 0, 0, 0, 0);
        Snap to = new Snap(g.findEdge(n[3], n[2]), 0.6, 0, 0, 0, 0, 0);
        // the alternative costs 1.65 times the best: it drives back 30 % of the first edge and on 60 % of the last
        AlternativeSet set = new AlternativeRoutes(w, AlternativeParams.defaults().withMaxStretch(2)).find(from, to);
        EdgePath best = new Router(w, AlgorithmKind.DIJKSTRA).route(from, to);
        assertThat(set.best().weight()).isCloseTo(best.weight(), within(1e-9));
        assertThat(set.routes()).hasSize(2);
        EdgePath alt = set.routes().get(1).path();
        // the alternative drives back to s along the start edge, then takes the bottom road
        assertThat(alt.segments().get(0)).isEqualTo(new EdgePath.Segment(g.reverseEdge(from.edge()), 0.7, 1));
        assertThat(alt.nodes()).containsExactly(n[0], n[4], n[5], n[3]);
        EdgePath.Segment last = alt.segments().get(alt.segments().size() - 1);
        // and reaches the destination from t, over 60 % of the edge t -> 2
        assertThat(last).isEqualTo(new EdgePath.Segment(to.edge(), 0, 0.6));
    }

    /*
     *  0 ------- 1 ------- 2      s = 0, t = 2, 50 km/h
     *          /   \
     *         3 --- 4             a little loop hanging at 1
     * Every via node on the loop gives 0-1-3-1-2 or 0-1-4-1-2: node 1 twice. No alternative.
     */
    @Test
    void loopIsNotAnAlternative() {
        TestGraphs.Grid grid = new TestGraphs.Grid();
        int n0 = grid.node(0, 0);
        int n1 = grid.node(8, 0);
        int n2 = grid.node(16, 0);
        int n3 = grid.node(7, 1);
        int n4 = grid.node(9, 1);
        grid.road(n0, n1, 50).road(n1, n2, 50).road(n1, n3, 50).road(n3, n4, 50).road(n4, n1, 50);
        Graph g = grid.build();
        AlternativeSet set = new AlternativeRoutes(TestGraphs.fastest(g), AlternativeParams.defaults().withMaxShare(1))
                .find(n0, n2);
        assertThat(set.routes()).hasSize(1);
        assertThat(set.candidates()).isGreaterThan(0);
        assertThat(set.rejectedLoop()).isEqualTo(set.candidates());
    }

    /*
     *  0 ------------------ 1 ------------------ 2     top, the best route; s = 0, t = 2
     *  |                                         |
     *  3 ---------------- 4 -- 5 --------------- 7     bottom road, a real alternative (stretch 1.19)
     *                      \  /
     *                       6                          a bump: via 6 the route leaves the bottom road at 4 and
     *                                                  comes back at 5, a back-and-forth detour
     * With sharing allowed up to 0.95 the bump route is loop-free and within the stretch, but the piece of cost
     * alpha * d around 6 is not a shortest path (4 - 5 cuts it): only the T-test rejects it.
     */
    @Test
    void backAndForthDetourIsRejectedByTheTTest() {
        TestGraphs.Grid grid = new TestGraphs.Grid();
        int n0 = grid.node(0, 0);
        int n1 = grid.node(8, 0);
        int n2 = grid.node(16, 0);
        int n3 = grid.node(0, 1);
        int n4 = grid.node(7, 1);
        int n5 = grid.node(9, 1);
        int n6 = grid.node(8, 2);
        int n7 = grid.node(16, 1);
        grid.road(n0, n1, 50).road(n1, n2, 50);
        grid.road(n0, n3, 50).road(n3, n4, 50).road(n4, n5, 50).road(n5, n7, 50).road(n7, n2, 50);
        grid.road(n4, n6, 50).road(n6, n5, 50);
        Graph g = grid.build();
        FastestWeighting w = TestGraphs.fastest(g);
        AlternativeParams loose = AlternativeParams.defaults().withMaxShare(0.95);

        AlternativeSet set = new AlternativeRoutes(w, loose).find(n0, n2);
        assertThat(set.routes()).hasSize(2);
        assertThat(set.routes().get(1).path().nodes()).containsExactly(n0, n3, n4, n5, n7, n2);
        assertThat(set.rejectedLocal()).isEqualTo(1);
        assertThat(set.localSearches()).isGreaterThan(0);

        AlternativeSet withoutTTest = new AlternativeRoutes(w, loose.withLocalOptimality(0)).find(n0, n2);
        assertThat(withoutTTest.routes()).hasSize(3);
        assertThat(withoutTTest.routes().get(2).viaNode()).isEqualTo(n6);
        assertThat(withoutTTest.routes().get(2).path().nodes()).containsExactly(n0, n3, n4, n6, n5, n7, n2);

        AlternativeSet flagged = new AlternativeRoutes(w, loose.withRequireLocalOptimality(false)).find(n0, n2);
        assertThat(flagged.routes()).hasSize(3);
        assertThat(flagged.routes().get(2).locallyOptimal()).isFalse();
        assertThat(flagged.routes().get(1).locallyOptimal()).isTrue();

        // at the default sharing limit the bump repeats 90 % of the bottom road and is rejected for that
        AlternativeSet defaults = new AlternativeRoutes(w, AlternativeParams.defaults()).find(n0, n2);
        assertThat(defaults.routes()).hasSize(2);
        assertThat(defaults.rejectedLocal()).isZero();
    }

    /*
     * Off-road: two tracks across one field from s to t, 8 m apart (terrain nodes a1 a2 and b1 b2), and a road
     * around the field. By node ids the tracks share nothing; by corridor they are one route, so the second
     * route offered is the road.
     *
     *   s ~~ a1 ~~ a2 ~~ t        ~~ terrain, 15 km/h
     *    ~~ b1 ~~ b2 ~~           (8 m south of a1 a2)
     *   |                |
     *   r1 ------------ r2        road, 50 km/h
     */
    @Test
    void offRoadTracksAFewMetresApartCountAsOneRoute() {
        GraphBuilder b = new GraphBuilder();
        double lat = 50.0;
        double lon = 11.5;
        double dLon = 0.0014;   // about 100 m
        double dLat8m = 8 / 111_195.0;
        int s = b.addNode(lat, lon, Float.NaN, NodeKind.ROAD);
        int a1 = b.addNode(lat, lon + dLon, Float.NaN, NodeKind.TERRAIN);
        int a2 = b.addNode(lat, lon + 2 * dLon, Float.NaN, NodeKind.TERRAIN);
        int b1 = b.addNode(lat - dLat8m, lon + dLon, Float.NaN, NodeKind.TERRAIN);
        int b2 = b.addNode(lat - dLat8m, lon + 2 * dLon, Float.NaN, NodeKind.TERRAIN);
        int t = b.addNode(lat, lon + 3 * dLon, Float.NaN, NodeKind.ROAD);
        int r1 = b.addNode(lat - 0.0006, lon, Float.NaN, NodeKind.ROAD);
        int r2 = b.addNode(lat - 0.0006, lon + 3 * dLon, Float.NaN, NodeKind.ROAD);
        EdgeAttributes a = new EdgeAttributes();
        int[][] terrain = {{s, a1}, {a1, a2}, {a2, t}, {s, b1}, {b1, b2}, {b2, t}};
        for (int[] e : terrain) {
            a.reset();
            a.kind = EdgeKind.TERRAIN;
            b.addEdge(e[0], e[1], a, null);
            b.addEdge(e[1], e[0], a, null);
        }
        int[][] road = {{s, r1}, {r1, r2}, {r2, t}};
        for (int[] e : road) {
            a.reset();
            a.roadClass = org.robustroute.graph.RoadClass.RESIDENTIAL;
            a.speedKmh = 50;
            b.addEdge(e[0], e[1], a, null);
            b.addEdge(e[1], e[0], a, null);
        }
        Graph g = b.build();
        // off-road at 35 km/h: the field crossing (300 m) takes 31 s, the road round it (434 m, 50 km/h) 31 s too
        FastestWeighting w = new FastestWeighting(g, TestGraphs.speeds(), 90, 35);
        AlternativeParams params = AlternativeParams.defaults().withMaxStretch(2);
        AlternativeSet set = new AlternativeRoutes(w, params).find(s, t);
        assertThat(set.routes()).hasSize(2);
        assertThat(set.best().path().nodes()).contains(a1, a2);
        assertThat(set.routes().get(1).path().nodes()).containsExactly(s, r1, r2, t);

        AlternativeSet byTinyCells = new AlternativeRoutes(w, params.withCorridorCellM(1)).find(s, t);
        assertThat(byTinyCells.routes()).hasSize(3);
        assertThat(byTinyCells.routes()).anySatisfy(r -> assertThat(r.path().nodes()).containsExactly(s, b1, b2, t));
    }

    @Test
    void unreachableDestinationGivesNoRoute() {
        TestGraphs.Grid grid = new TestGraphs.Grid();
        int n0 = grid.node(0, 0);
        int n1 = grid.node(4, 0);
        grid.oneway(n1, n0, 50);
        Graph g = grid.build();
        AlternativeSet set = new AlternativeRoutes(TestGraphs.fastest(g), AlternativeParams.defaults()).find(n0, n1);
        assertThat(set.found()).isFalse();
        assertThat(set.best()).isNull();
    }

    @Test
    void invalidParametersAreRefusedWithTheValue() {
        AlternativeParams d = AlternativeParams.defaults();
        assertThatThrownBy(() -> d.withMaxStretch(0.9)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("max stretch").hasMessageContaining("0.9");
        assertThatThrownBy(() -> d.withMaxStretch(Double.NaN)).hasMessageContaining("NaN");
        assertThatThrownBy(() -> d.withMaxShare(1.5)).hasMessageContaining("max share").hasMessageContaining("1.5");
        assertThatThrownBy(() -> d.withLocalOptimality(-0.1)).hasMessageContaining("alpha");
        assertThatThrownBy(() -> d.withMaxRoutes(0)).hasMessageContaining("max routes");
        assertThatThrownBy(() -> d.withCorridorCellM(0)).hasMessageContaining("corridor");
        assertThatThrownBy(() -> d.withRanking(null)).hasMessageContaining("ranking");
        assertThat(d.maxStretch()).isEqualTo(1.4);
        assertThat(d.maxShare()).isEqualTo(0.6);
        assertThat(d.localOptimality()).isEqualTo(0.25);
        assertThat(d.maxRoutes()).isEqualTo(3);
        assertThat(AlternativeParams.graphHopper().maxStretch()).isEqualTo(1.25);
    }

    @Test
    void oneRouteAskedGivesOnlyTheBest() {
        TestGraphs.Grid grid = new TestGraphs.Grid();
        int[] n = parallel(grid);
        Graph g = grid.build();
        AlternativeSet set = new AlternativeRoutes(TestGraphs.fastest(g), AlternativeParams.defaults().withMaxRoutes(1))
                .find(n[0], n[3]);
        assertThat(set.routes()).hasSize(1);
        assertThat(set.alternativeCount()).isZero();
        // the best is the fast road over a-b, and the node where the two searches met lies on it
        assertThat(set.best().path().nodes()).containsExactly(n[0], n[1], n[2], n[3]);
        assertThat(set.best().stretch()).isEqualTo(1.0);
        assertThat(new int[]{n[0], n[1], n[2], n[3]}).contains(set.best().viaNode());
    }
}
