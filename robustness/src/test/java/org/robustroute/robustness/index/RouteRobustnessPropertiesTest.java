package org.robustroute.robustness.index;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Map;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import net.jqwik.api.constraints.FloatRange;
import net.jqwik.api.constraints.IntRange;
import org.robustroute.graph.Graph;
import org.robustroute.graph.RoadClass;
import org.robustroute.graph.RoadSpeeds;
import org.robustroute.graph.routing.EdgePath;
import org.robustroute.robustness.Conditions;
import org.robustroute.robustness.ConditionsWeighting;
import org.robustroute.robustness.TestConfig;

/** Properties of the route factors under the ground-unit rule (MODELS.md section 2). */
class RouteRobustnessPropertiesTest {
    private static final RoadSpeeds SPEEDS = new RoadSpeeds(Map.of(RoadClass.TERTIARY, 50.0), Map.of());
    private static final Conditions DRY = Conditions.load(TestConfig.source(), null, "dry-summer", null);

    private static double slope(Graph g) {
        ConditionsWeighting w = new ConditionsWeighting(g, SPEEDS, DRY);
        int[] edges = new int[g.edgeCount()];
        for (int e = 0; e < edges.length; e++) {
            edges[e] = e;
        }
        return RouteRobustness.evaluate(EdgePath.ofEdges(w, edges, 0), w).factor("slope").value();
    }

    @Property(tries = 60)
    void aLongerStretchOfTheSameGroundIsNeverSafer(@ForAll @DoubleRange(min = 5, max = 400) double length,
                                                   @ForAll @DoubleRange(min = 1, max = 400) double more,
                                                   @ForAll @FloatRange(min = 0.3f, max = 0.64f) float grade,
                                                   @ForAll @IntRange(min = 1, max = 4) int pieces) {
        // the same terrain and grade, cut into pieces, once and then longer
        double[] a = new double[pieces];
        double[] b = new double[pieces];
        float[] g = new float[pieces];
        boolean[] t = new boolean[pieces];
        for (int i = 0; i < pieces; i++) {
            a[i] = length / pieces;
            b[i] = (length + more) / pieces;
            g[i] = grade;
            t[i] = true;
        }
        double shorter = slope(RouteRobustnessTest.chain(a, g, t));
        double longer = slope(RouteRobustnessTest.chain(b, g, t));
        assertThat(longer).isLessThanOrEqualTo(shorter);
    }

    @Property(tries = 40)
    void splittingAnEdgeChangesNoFactor(@ForAll @DoubleRange(min = 5, max = 500) double l1,
                                        @ForAll @DoubleRange(min = 5, max = 500) double l2,
                                        @ForAll @FloatRange(min = 0, max = 0.64f) float g1,
                                        @ForAll @FloatRange(min = 0, max = 0.64f) float g2,
                                        @ForAll boolean secondIsRoad) {
        double[] len = {l1, l2};
        float[] gr = {g1, secondIsRoad ? 0 : g2};
        boolean[] t = {true, !secondIsRoad};
        double whole = -Math.log(slope(RouteRobustnessTest.chain(len, gr, t)));
        double split = -Math.log(slope(RouteRobustnessTest.split(len, gr, t)));
        assertThat(split).isCloseTo(whole, org.assertj.core.api.Assertions.within(1e-9 * Math.max(1, whole)));
    }
}
