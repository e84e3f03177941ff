package org.robustroute.graph.routing;

import java.util.Arrays;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import org.robustroute.graph.EdgeFlags;
import org.robustroute.graph.EdgeKind;
import org.robustroute.graph.Graph;
import org.robustroute.graph.LasClass;
import org.robustroute.graph.RoadClass;
import org.robustroute.graph.RoadSpeeds;

/**
 * The lower-bound metric the landmarks are computed on: every edge driven at the fastest speed any vehicle could
 * reach on it. A road edge at its legal speed, else its class's typical speed (roads.yaml), capped by the road
 * bound (no vehicle's top speed is higher); a ford at the road bound; terrain and link edges at the off-road bound
 * of their land class (no vehicle's off-road speed times its factor for that class, and no plain weighting's
 * off-road speed, is higher). A weighting that never makes an edge cheaper
 * than this may use the landmarks ({@link Landmarks#admits}, checked at query time); slope, soil, weather and
 * threats only slow a vehicle down or close edges, so one preparation serves every condition.
 * <p>
 * Immutable.
 */
public final class LowerBoundSpeeds {
    /** Relative margin below the exact bound, so that a weighting at exactly the bound speed passes the check. */
    private static final double MARGIN = 1e-9;

    private final double roadKmh;
    private final double offRoadKmh;
    private final double[] classKmh;
    /** Per LAS land class (0..255) the off-road bound, km/h. */
    private final double[] landKmh;

    /**
     * @param roadKmh    no vehicle is faster on a road, km/h
     * @param offRoadKmh no vehicle is faster on terrain and link edges, km/h
     * @param classKmh   per {@link RoadClass} ordinal the typical speed of ways without a legal speed, km/h
     *                   (NaN or 0: bounded by {@code roadKmh} only); null for none
     */
    public LowerBoundSpeeds(double roadKmh, double offRoadKmh, double[] classKmh) {
        this(roadKmh, offRoadKmh, classKmh, null);
    }

    /**
     * @param landKmh per LAS land class code the off-road bound of terrain and link edges crossing it, km/h, for
     *                the codes whose bound is below {@code offRoadKmh} (others and null: {@code offRoadKmh})
     */
    public LowerBoundSpeeds(double roadKmh, double offRoadKmh, double[] classKmh, Map<Integer, Double> landKmh) {
        if (!(roadKmh > 0) || !(offRoadKmh > 0) || !Double.isFinite(roadKmh) || !Double.isFinite(offRoadKmh)) {
            throw new IllegalArgumentException("lower-bound speeds must be positive, got road " + roadKmh
                    + " km/h, off-road " + offRoadKmh + " km/h");
        }
        this.roadKmh = roadKmh;
        this.offRoadKmh = offRoadKmh;
        this.classKmh = new double[RoadClass.values().length];
        for (int c = 0; c < this.classKmh.length; c++) {
            double v = classKmh == null || c >= classKmh.length ? Double.NaN : classKmh[c];
            this.classKmh[c] = v > 0 && v < roadKmh ? v : roadKmh;
        }
        this.landKmh = new double[256];
        Arrays.fill(this.landKmh, offRoadKmh);
        if (landKmh != null) {
            for (Map.Entry<Integer, Double> e : landKmh.entrySet()) {
                int code = e.getKey();
                double v = e.getValue();
                if (code < 0 || code > 255 || !(v > 0) || !Double.isFinite(v)) {
                    throw new IllegalArgumentException("off-road bound " + v + " km/h for land class " + code
                            + ": expected a positive speed for a class 0..255");
                }
                this.landKmh[code] = Math.min(offRoadKmh, v);
            }
        }
    }

    /** Road and off-road bounds only: every road at {@code roadKmh} unless its legal speed is lower. */
    public LowerBoundSpeeds(double roadKmh, double offRoadKmh) {
        this(roadKmh, offRoadKmh, null);
    }

    /** @return the bounds with each road class at its typical speed of {@code speeds} (roads.yaml) */
    public static LowerBoundSpeeds of(double roadKmh, double offRoadKmh, RoadSpeeds speeds) {
        return of(roadKmh, offRoadKmh, speeds, null);
    }

    /**
     * @return the bounds with each road class at its typical speed of {@code speeds} (roads.yaml) and the off-road
     * bound per land class where given
     */
    public static LowerBoundSpeeds of(double roadKmh, double offRoadKmh, RoadSpeeds speeds,
                                      Map<Integer, Double> landKmh) {
        double[] c = new double[RoadClass.values().length];
        for (RoadClass rc : RoadClass.values()) {
            c[rc.ordinal()] = speeds.speedKmh(rc);
        }
        return new LowerBoundSpeeds(roadKmh, offRoadKmh, c, landKmh);
    }

    /** @return no vehicle is faster on a road, km/h */
    public double roadKmh() {
        return roadKmh;
    }

    /** @return no vehicle is faster off-road, km/h */
    public double offRoadKmh() {
        return offRoadKmh;
    }

    /** @return per road class ordinal the bound of ways without a legal speed, km/h */
    public double[] classKmh() {
        return classKmh.clone();
    }

    /**
     * @return the edge's lower bound in whole milliseconds, rounded down and one millisecond less (0 at least):
     * the millisecond of slack keeps the landmark heuristic consistent in floating point
     */
    public int boundMs(Graph g, int edge) {
        double kmh;
        if (g.edgeKind(edge) != EdgeKind.ROAD) {
            int lc = g.landClass(edge);
            // off-road ground of no class is driven as unclassified; water counts at the water bound too
            kmh = landKmh[lc == LasClass.NONE ? LasClass.UNCLASSIFIED : lc];
            if (g.hasFlag(edge, EdgeFlags.WATER)) {
                kmh = Math.max(kmh, landKmh[LasClass.WATER]);
            }
        } else if (!g.hasFlag(edge, EdgeFlags.WATER)) {
            float legal = g.speedKmh(edge);
            kmh = Float.isNaN(legal) ? classKmh[g.roadClass(edge).ordinal()] : Math.min(roadKmh, legal);
            if (!(kmh > 0)) {
                kmh = roadKmh;      // not drivable: any bound holds for an edge no weighting opens
            }
        } else {
            kmh = Math.max(roadKmh, offRoadKmh);     // a ford: driven as road or as water, whichever is faster
        }
        double ms = g.length(edge) / (kmh / 3.6) * 1000 * (1 - MARGIN);
        long floor = (long) Math.floor(ms) - 1;
        return (int) Math.max(0, Math.min(Integer.MAX_VALUE / 4, floor));
    }

    /** @return the off-road bound of a LAS land class, km/h */
    public double landKmh(int landClass) {
        return landKmh[landClass];
    }

    /** @return the land classes whose off-road bound is below the general one, as {@code code:kmh,...} */
    public String landKmhText() {
        StringBuilder sb = new StringBuilder();
        for (int c = 0; c < landKmh.length; c++) {
            if (landKmh[c] != offRoadKmh) {
                sb.append(sb.length() == 0 ? "" : ",").append(c).append(':').append(landKmh[c]);
            }
        }
        return sb.toString();
    }

    /** @return the land-class bounds of {@link #landKmhText}; null when the text is malformed */
    public static Map<Integer, Double> parseLandKmh(String text) {
        if (text == null) {
            return null;
        }
        Map<Integer, Double> out = new TreeMap<>();
        if (text.isEmpty()) {
            return out;
        }
        try {
            for (String f : text.split(",")) {
                String[] kv = f.split(":");
                if (kv.length != 2) {
                    return null;
                }
                out.put(Integer.parseInt(kv[0].trim()), Double.parseDouble(kv[1].trim()));
            }
        } catch (NumberFormatException e) {
            return null;
        }
        return out;
    }

    /** @return the class bounds as comma-separated km/h per road class ordinal, for the graph file */
    public String classKmhText() {
        StringBuilder sb = new StringBuilder();
        for (double v : classKmh) {
            sb.append(sb.length() == 0 ? "" : ",").append(v);
        }
        return sb.toString();
    }

    /** @return the class bounds of {@link #classKmhText}; null when the text is malformed */
    public static double[] parseClassKmh(String text) {
        if (text == null) {
            return null;
        }
        String[] f = text.split(",");
        double[] out = new double[f.length];
        try {
            for (int i = 0; i < f.length; i++) {
                out[i] = Double.parseDouble(f[i].trim());
            }
        } catch (NumberFormatException e) {
            return null;
        }
        return out;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof LowerBoundSpeeds b && b.roadKmh == roadKmh && b.offRoadKmh == offRoadKmh
                && Arrays.equals(b.classKmh, classKmh) && Arrays.equals(b.landKmh, landKmh);
    }

    @Override
    public int hashCode() {
        return Double.hashCode(roadKmh) * 31 + Double.hashCode(offRoadKmh) + Arrays.hashCode(classKmh);
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT, "roads <= %.0f km/h (by class %s), off-road <= %.0f km/h (by land class"
                + " %s)", roadKmh, classKmhText(), offRoadKmh, landKmhText());
    }
}
