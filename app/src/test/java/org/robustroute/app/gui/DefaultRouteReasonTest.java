package org.robustroute.app.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Color;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.robustroute.app.gui.map.LatLon;
import org.robustroute.robustness.index.Factor;
import org.robustroute.robustness.index.RobustEnoughRoute;
import org.robustroute.robustness.index.RobustnessIndex;

/** The words Generate shows for the default route, from the rule's choice (RobustEnoughRoute). */
class DefaultRouteReasonTest {
    private static RobustEnoughRoute.Candidate candidate(double bearing) {
        return new RobustEnoughRoute.Candidate(null, RobustnessIndex.combine(List.of(
                Factor.withoutPlace("slope", 1, ""), Factor.withoutPlace("bearing", bearing, ""))));
    }

    private static List<PlannedRoute> routes(int n) {
        List<PlannedRoute> out = new java.util.ArrayList<>();
        for (int i = 0; i < n; i++) {
            out.add(new PlannedRoute(RouteColours.label(i), Color.BLUE, List.of(new LatLon(50, 11),
                    new LatLon(50.01, 11.01)), null, null, null, false));
        }
        return out;
    }

    @Test
    void theFastestRouteReachingTheTargetIsNamedAsTheFastest() {
        RobustEnoughRoute.Candidate fast = candidate(0.95);
        var choice = new RobustEnoughRoute.Choice(fast, true, 0.9, List.of(fast, candidate(1)));
        assertThat(new RoutePlanner.Generated(routes(3), 0, choice).defaultReason())
                .isEqualTo("Default route A: the fastest route, and its success probability 0.950 reaches the "
                        + "target 0.90.");
    }

    @Test
    void aSlowerRouteIsTheFastestWithEnoughSuccess() {
        RobustEnoughRoute.Candidate fast = candidate(0.5);
        RobustEnoughRoute.Candidate safe = candidate(0.93);
        var choice = new RobustEnoughRoute.Choice(safe, true, 0.9, List.of(fast, safe));
        assertThat(new RoutePlanner.Generated(routes(4), 3, choice).defaultReason()).isEqualTo(
                "Default route D: the fastest route with success probability \u2265 0.90 (0.930); the faster "
                        + "routes are less likely to arrive.");
    }

    @Test
    void withoutARouteReachingTheTargetTheMostRobustIsNamed() {
        RobustEnoughRoute.Candidate fast = candidate(0.2);
        RobustEnoughRoute.Candidate best = candidate(0.48);
        var choice = new RobustEnoughRoute.Choice(best, false, 0.9, List.of(fast, best));
        assertThat(new RoutePlanner.Generated(routes(2), 1, choice).defaultReason())
                .isEqualTo("Default route B: no route reaches the target success probability 0.90, so the most "
                        + "robust is shown (0.480).");
    }

    @Test
    void plainFastestRoutingHasNoDefaultReason() {
        assertThat(new RoutePlanner.Generated(routes(1), -1, null).defaultReason()).isNull();
    }
}
