package org.robustroute.robustness.exposure;

import org.robustroute.graph.GeoMath;

/**
 * Line of sight over the terrain: the straight sight line from an observer (its height above the ground) to a
 * target (its height above the ground) is blocked when the ground rises above it anywhere in between.
 */
public final class LineOfSight {
    private final ElevationModel dem;
    private final double stepM;

    /**
     * @param dem   ground elevations; null means no terrain (everything in range is visible)
     * @param stepM distance between terrain checks, metres
     */
    public LineOfSight(ElevationModel dem, double stepM) {
        this.dem = dem;
        this.stepM = stepM;
    }

    /**
     * @param observerHeightM observer height above its ground, metres
     * @param targetHeightM   target height above its ground, metres
     * @return true when the terrain does not block the view (unknown ground never blocks)
     */
    public boolean visible(double lat1, double lon1, double observerHeightM, double lat2, double lon2,
                           double targetHeightM) {
        if (dem == null) {
            return true;
        }
        double g1 = dem.elevation(lat1, lon1);
        double g2 = dem.elevation(lat2, lon2);
        if (Double.isNaN(g1) || Double.isNaN(g2)) {
            return true;
        }
        double z1 = g1 + observerHeightM;
        double z2 = g2 + targetHeightM;
        double dist = GeoMath.haversine(lat1, lon1, lat2, lon2);
        int n = (int) Math.ceil(dist / stepM);
        for (int i = 1; i < n; i++) {
            double t = (double) i / n;
            double ground = dem.elevation(lat1 + t * (lat2 - lat1), lon1 + t * (lon2 - lon1));
            if (!Double.isNaN(ground) && ground > z1 + t * (z2 - z1)) {
                return false;
            }
        }
        return true;
    }
}
