package org.robustroute.graph.alt;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.FastestWeighting;
import org.robustroute.graph.Graph;
import org.robustroute.graph.TestGraphs;
import org.robustroute.graph.routing.AlgorithmKind;
import org.robustroute.graph.routing.EdgePath;
import org.robustroute.graph.routing.Router;
import org.robustroute.graph.routing.Snap;

/** Editing checkpoints recomputes only the legs that touch the edited point. */
class CheckpointRouteTest {
    Graph g;
    FastestWeighting w;
    Router router;
    List<Snap[]> searched;
    CheckpointRoute route;
    Random r;

    @BeforeEach
    void setUp() {
        g = TestGraphs.random(11, 120, 4);
        w = TestGraphs.fastest(g);
        router = new Router(w, AlgorithmKind.BIDIJKSTRA);
        searched = new ArrayList<>();
        r = new Random(5);
        route = new CheckpointRoute(w, (a, b) -> {
            searched.add(new Snap[]{a, b});
            return router.route(a, b);
        }, List.of(snap(), snap(), snap(), snap()));
    }

    Snap snap() {
        return new Snap(r.nextInt(g.edgeCount()), r.nextDouble(), 0, 0, 0, 0, 0);
    }

    /** The legs must be those a fresh route through the same points would compute. */
    void assertLegsAreFresh() {
        List<EdgePath> fresh = router.routeLegs(route.points());
        List<Snap> pts = route.points();
        assertThat(route.legs()).hasSize(pts.size() - 1);
        for (int i = 0; i < pts.size() - 1; i++) {
            EdgePath expected = router.route(pts.get(i), pts.get(i + 1));
            EdgePath leg = route.legs().get(i);
            if (expected == null) {
                assertThat(leg).isNull();
            } else {
                assertThat(leg.weight()).isCloseTo(expected.weight(), within(1e-9));
            }
        }
        if (fresh != null) {
            assertThat(route.route().weight()).isCloseTo(router.routeVia(pts).weight(), within(1e-6));
        } else {
            assertThat(route.route()).isNull();
        }
    }

    @Test
    void constructionSearchesEveryLegOnce() {
        assertThat(searched).hasSize(3);
        assertThat(route.legSearches()).isEqualTo(3);
        assertLegsAreFresh();
    }

    @Test
    void addingACheckpointSearchesOnlyItsTwoLegs() {
        Snap p = snap();
        EdgePath unaffected0 = route.legs().get(0);
        EdgePath unaffected2 = route.legs().get(2);
        searched.clear();
        route.add(2, p);
        assertThat(searched).hasSize(2);
        assertThat(searched.get(0)[1]).isSameAs(p);
        assertThat(searched.get(1)[0]).isSameAs(p);
        assertThat(route.legs().get(0)).isSameAs(unaffected0);
        assertThat(route.legs().get(3)).isSameAs(unaffected2);
        assertLegsAreFresh();
    }

    @Test
    void addingANewStartOrDestinationSearchesOneLeg() {
        searched.clear();
        route.add(0, snap());
        route.add(route.points().size(), snap());
        assertThat(searched).hasSize(2);
        assertThat(route.points()).hasSize(6);
        assertLegsAreFresh();
    }

    @Test
    void movingACheckpointSearchesOnlyTheLegsTouchingIt() {
        EdgePath unaffected = route.legs().get(2);
        searched.clear();
        route.move(1, snap());
        assertThat(searched).hasSize(2);
        assertThat(route.legs().get(2)).isSameAs(unaffected);
        assertLegsAreFresh();
        searched.clear();
        route.move(3, snap());
        assertThat(searched).hasSize(1);
        assertLegsAreFresh();
    }

    @Test
    void deletingACheckpointJoinsItsLegsWithOneSearch() {
        EdgePath unaffected = route.legs().get(2);
        searched.clear();
        route.remove(1);
        assertThat(searched).hasSize(1);
        assertThat(route.legs()).hasSize(2);
        assertThat(route.legs().get(1)).isSameAs(unaffected);
        assertLegsAreFresh();
        searched.clear();
        route.remove(0);
        assertThat(searched).isEmpty();
        assertLegsAreFresh();
        assertThatThrownBy(() -> route.remove(0)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("at least a start and a destination");
    }

    @Test
    void copyKeepsTheOldRouteWhileTheEditGoesOn() {
        CheckpointRoute saved = route.copy();
        List<Snap> before = List.copyOf(route.points());
        route.move(1, snap());
        route.add(1, snap());
        assertThat(saved.points()).containsExactlyElementsOf(before);
        assertThat(saved.legs()).hasSize(3);
        assertThat(route.points()).hasSize(5);
    }

    @Test
    void randomEditsKeepEveryLegFresh() {
        for (int i = 0; i < 60; i++) {
            int n = route.points().size();
            int op = r.nextInt(3);
            if (op == 0 || n <= 2) {
                route.add(r.nextInt(n + 1), snap());
            } else if (op == 1) {
                route.move(r.nextInt(n), snap());
            } else {
                route.remove(r.nextInt(n));
            }
            assertLegsAreFresh();
        }
    }

    @Test
    void badIndexesAndTooFewPointsAreRefused() {
        assertThatThrownBy(() -> route.move(4, snap())).isInstanceOf(IndexOutOfBoundsException.class)
                .hasMessageContaining("4");
        assertThatThrownBy(() -> route.add(-1, snap())).isInstanceOf(IndexOutOfBoundsException.class);
        assertThatThrownBy(() -> new CheckpointRoute(router, List.of(snap())))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("1 point");
    }
}
