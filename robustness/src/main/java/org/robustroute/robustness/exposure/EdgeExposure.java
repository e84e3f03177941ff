package org.robustroute.robustness.exposure;

import org.robustroute.graph.GeoMath;
import org.robustroute.graph.Graph;

/**
 * Exposure of every edge of a graph to a set of threats, computed once (MODELS.md section 8).
 * <p>
 * For point threats it stores the speed-free part of the hazard, {@code sum_i lambda_i * integral f_i ds}
 * (lambda per second, s in metres), so that the hazard at speed v is that divided by v and the success
 * probability is {@code exp(-hazard)}. The integral is taken over samples along the edge's polyline at most
 * {@code sampleStepM} apart; a sample counts for a threat only within range and in line of sight. For zones it
 * stores whether the edge touches a no-go zone and the extra seconds per second of penalty zones, weighted by
 * the share of the edge inside.
 */
public final class EdgeExposure {
    private final double[] hazardMetres;
    private final int[] worstThreat;
    private final boolean[] noGo;
    private final double[] penaltyRate;
    private final Threats threats;

    /**
     * @param vehicleWidthM   l_w for the radar aspect, metres
     * @param vehicleLengthM  l_l for the radar aspect, metres
     * @param targetHeightM   vehicle height for line of sight, metres
     * @param sight           line-of-sight checker over the terrain
     * @param sampleStepM     largest distance between samples, metres
     */
    public EdgeExposure(Graph g, Threats threats, double vehicleWidthM, double vehicleLengthM, double targetHeightM,
                        LineOfSight sight, double sampleStepM) {
        int m = g.edgeCount();
        this.threats = threats;
        hazardMetres = new double[m];
        worstThreat = new int[m];
        noGo = new boolean[m];
        penaltyRate = new double[m];
        java.util.Arrays.fill(worstThreat, -1);
        if (threats.isEmpty()) {
            return;
        }
        boolean[] done = new boolean[m];
        double[] perThreat = new double[threats.points().size()];
        for (int e = 0; e < m; e++) {
            if (!g.isEdge(e)) {
                // an id without an edge keeps the defaults; the weighting closes such ids itself
                continue;
            }
            int rev = g.reverseEdge(e);
            if (rev >= 0 && done[rev]) {
                // f depends on position and on cos^2 of the heading only: the same for both directions
                hazardMetres[e] = hazardMetres[rev];
                worstThreat[e] = worstThreat[rev];
                noGo[e] = noGo[rev];
                penaltyRate[e] = penaltyRate[rev];
                done[e] = true;
                continue;
            }
            compute(g, e, vehicleWidthM, vehicleLengthM, targetHeightM, sight, sampleStepM, perThreat);
            done[e] = true;
        }
    }

    private void compute(Graph g, int e, double lw, double ll, double targetH, LineOfSight sight, double step,
                         double[] perThreat) {
        java.util.Arrays.fill(perThreat, 0);
        double len = g.length(e);
        double sLat = g.lat(g.source(e));
        double sLon = g.lon(g.source(e));
        boolean anyPoint = false;
        for (int t = 0; t < perThreat.length; t++) {
            PointThreat p = threats.points().get(t);
            perThreat[t] = GeoMath.haversine(p.lat(), p.lon(), sLat, sLon) - len <= p.rangeM() ? 0 : -1;
            anyPoint |= perThreat[t] == 0;
        }
        boolean[] zoneNear = new boolean[threats.zones().size()];
        boolean anyZone = false;
        double eMinLat = Double.MAX_VALUE;
        double eMinLon = Double.MAX_VALUE;
        double eMaxLat = -Double.MAX_VALUE;
        double eMaxLon = -Double.MAX_VALUE;
        int n = g.pointCount(e);
        for (int i = 0; i < n; i++) {
            eMinLat = Math.min(eMinLat, g.pointLat(e, i));
            eMaxLat = Math.max(eMaxLat, g.pointLat(e, i));
            eMinLon = Math.min(eMinLon, g.pointLon(e, i));
            eMaxLon = Math.max(eMaxLon, g.pointLon(e, i));
        }
        for (int z = 0; z < zoneNear.length; z++) {
            double[] b = threats.zones().get(z).bounds();
            zoneNear[z] = !(eMaxLat < b[0] || eMaxLon < b[1] || eMinLat > b[2] || eMinLon > b[3]);
            anyZone |= zoneNear[z];
        }
        if (!anyPoint && !anyZone) {
            return;
        }
        double mLat = GeoMath.metresPerDegreeLat();
        double mLon = GeoMath.metresPerDegreeLon(sLat);
        double total = 0;
        double penalty = 0;
        for (int i = 1; i < n; i++) {
            double la0 = g.pointLat(e, i - 1);
            double lo0 = g.pointLon(e, i - 1);
            double la1 = g.pointLat(e, i);
            double lo1 = g.pointLon(e, i);
            double seg = GeoMath.haversine(la0, lo0, la1, lo1);
            total += seg;
            for (int z = 0; z < zoneNear.length; z++) {
                if (zoneNear[z] && threats.zones().get(z).mode() == ThreatZone.Mode.NO_GO
                        && threats.zones().get(z).touches(la0, lo0, la1, lo1)) {
                    noGo[e] = true;
                }
            }
            if (seg <= 0) {
                continue;
            }
            int k = Math.max(1, (int) Math.ceil(seg / step));
            double ds = seg / k;
            double hx = (lo1 - lo0) * mLon;
            double hy = (la1 - la0) * mLat;
            double hn = Math.hypot(hx, hy);
            for (int j = 0; j < k; j++) {
                double f = (j + 0.5) / k;
                double la = la0 + f * (la1 - la0);
                double lo = lo0 + f * (lo1 - lo0);
                for (int z = 0; z < zoneNear.length; z++) {
                    ThreatZone zone = threats.zones().get(z);
                    if (zoneNear[z] && zone.mode() == ThreatZone.Mode.PENALTY && zone.contains(la, lo)) {
                        penalty += zone.penaltySPerS() * ds;
                    }
                }
                for (int t = 0; t < perThreat.length; t++) {
                    if (perThreat[t] < 0) {
                        continue;
                    }
                    PointThreat p = threats.points().get(t);
                    double r = GeoMath.haversine(p.lat(), p.lon(), la, lo);
                    if (r > p.rangeM()) {
                        continue;
                    }
                    double aspect = 1;
                    if (p.kind() == ThreatKind.RADAR) {
                        double px = (lo - p.lon()) * mLon;
                        double py = (la - p.lat()) * mLat;
                        double pn = Math.hypot(px, py);
                        double cos = pn > 0 && hn > 0 ? (hx * px + hy * py) / (hn * pn) : 1;
                        aspect = ThreatKind.aspectFactor(cos, lw, ll);
                    }
                    double rate = p.kind().rate(r, p.rangeM(), aspect);
                    if (rate > 0 && sight.visible(p.lat(), p.lon(), p.heightM(), la, lo, targetH)) {
                        perThreat[t] += p.ratePerMin() / 60 * rate * ds;
                    }
                }
            }
        }
        double sum = 0;
        double worst = 0;
        for (int t = 0; t < perThreat.length; t++) {
            if (perThreat[t] > 0) {
                sum += perThreat[t];
                if (perThreat[t] > worst) {
                    worst = perThreat[t];
                    worstThreat[e] = t;
                }
            }
        }
        // the polyline's spherical length differs from the stored geodesic one by well under 1 %; rescale so the
        // integral belongs to the stored length
        double scale = total > 0 ? len / total : 1;
        hazardMetres[e] = sum * scale;
        penaltyRate[e] = total > 0 ? penalty / total : 0;
    }

    /**
     * @return {@code sum lambda_i * integral f_i ds} over the edge, metres per second; the hazard at speed v (m/s)
     * is this divided by v
     */
    public double hazardMetres(int edge) {
        return hazardMetres[edge];
    }

    /** @return the point threat adding most to the edge's hazard, or null */
    public PointThreat worstThreat(int edge) {
        return worstThreat[edge] < 0 ? null : threats.points().get(worstThreat[edge]);
    }

    /** @return true when the edge touches a no-go zone */
    public boolean noGo(int edge) {
        return noGo[edge];
    }

    /** @return extra seconds per second of travel from penalty zones, averaged over the edge's length */
    public double penaltyRate(int edge) {
        return penaltyRate[edge];
    }
}
