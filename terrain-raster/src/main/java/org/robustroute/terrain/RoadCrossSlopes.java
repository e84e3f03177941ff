package org.robustroute.terrain;

import org.robustroute.graph.EdgeFlags;
import org.robustroute.graph.GeoMath;
import org.robustroute.graph.Graph;

/**
 * Cross-slope of road edges from the DEM (MODELS.md section 3), where the DEM is fine enough to show the road: its
 * largest pixel side at most {@code road_cross_slope_max_dem_pixel_m}. Along the road's geometry, every
 * half pixel and at every shape point, the heights one pixel to the left and to the right of the centre line give
 * the central difference {@code |z_left - z_right| / (2 pixel)}; the edge keeps the largest. Bridges and tunnels
 * are skipped: the DEM there is the valley or the hill, not the deck. Where the DEM is coarser, or has no data
 * aside, the cross-slope stays unknown (NaN), which the weighting reads as level.
 */
final class RoadCrossSlopes {
    private static final int STRUCTURE = EdgeFlags.BRIDGE | EdgeFlags.TUNNEL;

    private final Graph roads;
    private final ElevationSource dem;
    private final boolean shown;
    private final double pixelM;

    /**
     * @param maxPixelM the largest DEM pixel side, metres, at which the DEM shows a road's cross-slope
     */
    RoadCrossSlopes(Graph roads, ElevationSource dem, double maxPixelM) {
        this.roads = roads;
        this.dem = dem;
        this.shown = dem != null && SegmentValidator.maxPixelM(dem) <= maxPixelM;
        this.pixelM = dem == null ? Double.NaN : SegmentValidator.maxPixelM(dem);
    }

    /** @return whether the DEM is fine enough for road cross-slopes */
    boolean shown() {
        return shown;
    }

    /** @return the largest absolute cross-slope along the road edge (rise over run), NaN when not read */
    float crossSlope(int e) {
        if (!shown || (roads.flags(e) & STRUCTURE) != 0) {
            return Float.NaN;
        }
        double max = -1;
        for (int i = 1; i < roads.pointCount(e); i++) {
            double la0 = roads.pointLat(e, i - 1);
            double lo0 = roads.pointLon(e, i - 1);
            double la1 = roads.pointLat(e, i);
            double lo1 = roads.pointLon(e, i);
            double len = GeoMath.distance(la0, lo0, la1, lo1);
            if (len <= 0) {
                continue;
            }
            double kx = GeoMath.metresPerDegreeLon((la0 + la1) / 2);
            double ky = GeoMath.metresPerDegreeLat();
            // unit direction in metres, and the offset of one pixel to its left in degrees
            double ux = (lo1 - lo0) * kx / len;
            double uy = (la1 - la0) * ky / len;
            double offLon = -uy * pixelM / kx;
            double offLat = ux * pixelM / ky;
            int n = Math.max(1, (int) Math.ceil(len / (pixelM / 2)));
            for (int k = (i == 1 ? 0 : 1); k <= n; k++) {
                double t = (double) k / n;
                double lo = lo0 + (lo1 - lo0) * t;
                double la = la0 + (la1 - la0) * t;
                double zl = dem.elevation(lo + offLon, la + offLat);
                double zr = dem.elevation(lo - offLon, la - offLat);
                if (!Double.isNaN(zl) && !Double.isNaN(zr)) {
                    max = Math.max(max, Math.abs(zl - zr) / (2 * pixelM));
                }
            }
        }
        return max < 0 ? Float.NaN : (float) max;
    }
}
