package org.robustroute.graph;

import net.sf.geographiclib.Geodesic;
import net.sf.geographiclib.GeodesicMask;

/** Distances on the WGS84 ellipsoid. */
public final class GeoMath {
    /** Mean earth radius, metres (IUGG). */
    public static final double MEAN_RADIUS_M = 6_371_008.8;
    /**
     * Factor that makes the spherical distance a safe lower bound of the ellipsoidal geodesic: the two differ
     * by less than 0.6 % anywhere on earth.
     */
    private static final double LOWER_BOUND_FACTOR = 0.993;

    private GeoMath() {
    }

    /** @return the geodesic distance between two points on WGS84, metres (GeographicLib, exact) */
    public static double distance(double lat1, double lon1, double lat2, double lon2) {
        return Geodesic.WGS84.Inverse(lat1, lon1, lat2, lon2, GeodesicMask.DISTANCE).s12;
    }

    /** @return a cheap lower bound of {@link #distance}, metres, for A* heuristics */
    public static double distanceLowerBound(double lat1, double lon1, double lat2, double lon2) {
        return LOWER_BOUND_FACTOR * haversine(lat1, lon1, lat2, lon2);
    }

    /** @return the great-circle distance on a sphere of mean radius, metres */
    public static double haversine(double lat1, double lon1, double lat2, double lon2) {
        double p1 = Math.toRadians(lat1);
        double p2 = Math.toRadians(lat2);
        double dp = p2 - p1;
        double dl = Math.toRadians(lon2 - lon1);
        double a = Math.sin(dp / 2) * Math.sin(dp / 2) + Math.cos(p1) * Math.cos(p2) * Math.sin(dl / 2) * Math.sin(dl / 2);
        return 2 * MEAN_RADIUS_M * Math.asin(Math.min(1, Math.sqrt(a)));
    }

    /** @return metres per degree of longitude at the given latitude (spherical, for local projections) */
    public static double metresPerDegreeLon(double lat) {
        return Math.toRadians(1) * MEAN_RADIUS_M * Math.cos(Math.toRadians(lat));
    }

    /** @return metres per degree of latitude (spherical, for local projections) */
    public static double metresPerDegreeLat() {
        return Math.toRadians(1) * MEAN_RADIUS_M;
    }
}
