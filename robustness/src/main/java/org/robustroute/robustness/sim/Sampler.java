package org.robustroute.robustness.sim;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;

/** Places sample points along a route: equidistant, or random and seeded (Monte Carlo). */
final class Sampler {
    /** More points than this on one route is a mistake (a spacing in km taken for metres), not a simulation. */
    static final int MAX_POINTS = 1_000_000;

    private Sampler() {
    }

    /**
     * One point in the middle of every {@code spacingM} stretch of the route (the last stretch may be shorter), so
     * the stretches cover the route exactly once.
     */
    static List<SamplePoint> equidistant(RouteContext ctx, double spacingM) {
        double length = ctx.lengthM;
        double count = Math.ceil(length / spacingM - 1e-9);
        if (count > MAX_POINTS) {
            throw new IllegalArgumentException(String.format(java.util.Locale.ROOT,
                    "a spacing of %s m gives %.0f sample points on a %.0f m route, more than %d; use a larger spacing",
                    spacingM, count, length, MAX_POINTS));
        }
        int n = Math.max(1, (int) count);
        List<SamplePoint> out = new ArrayList<>(n);
        for (int k = 0; k < n; k++) {
            double from = k * spacingM;
            double to = Math.min(length, (k + 1) * spacingM);
            double along = (from + to) / 2;
            double[] p = ctx.pointAt(along);
            out.add(new SamplePoint(k, p[0], p[1], along, from, to, to - from));
        }
        return out;
    }

    /**
     * {@code count} points uniformly distributed over the route's length, from a seeded generator (the same seed
     * gives the same points), sorted along the route; each stands for the stretch up to halfway to its neighbours.
     */
    static List<SamplePoint> random(RouteContext ctx, int count, long seed) {
        double length = ctx.lengthM;
        if (count > MAX_POINTS) {
            throw new IllegalArgumentException(count + " random sample points per route are more than " + MAX_POINTS
                    + "; use fewer");
        }
        SplittableRandom rnd = new SplittableRandom(seed);
        double[] along = new double[count];
        for (int i = 0; i < count; i++) {
            along[i] = rnd.nextDouble() * length;
        }
        Arrays.sort(along);
        List<SamplePoint> out = new ArrayList<>(count);
        for (int k = 0; k < count; k++) {
            double from = k == 0 ? 0 : (along[k - 1] + along[k]) / 2;
            double to = k == count - 1 ? length : (along[k] + along[k + 1]) / 2;
            double[] p = ctx.pointAt(along[k]);
            out.add(new SamplePoint(k, p[0], p[1], along[k], from, to, length / count));
        }
        return out;
    }
}
