package org.robustroute.robustness.sim;

import org.robustroute.graph.BBox;

/**
 * A circular roadblock: an edge is closed when its polyline comes within the radius of the centre (exact
 * point-to-segment distance in a local metric projection; the study's line-circle test, eq. 2.6-2.7, extended to
 * segments of finite length).
 *
 * @param lat     centre latitude, degrees
 * @param lon     centre longitude, degrees
 * @param radiusM radius, metres
 */
public record CircleBlock(double lat, double lon, double radiusM) implements Roadblock {

    public CircleBlock {
        if (!(radiusM >= 0) || Double.isInfinite(radiusM)) {
            throw new IllegalArgumentException("roadblock radius must be a finite number >= 0 m, got " + radiusM);
        }
    }

    @Override
    public BBox bounds() {
        LocalPlane p = new LocalPlane(lat, lon);
        // a little slack so that the bounding-box prefilter never drops an edge the exact test would keep
        double dLat = p.latDegrees(radiusM * 1.01 + 0.01);
        double dLon = p.lonDegrees(radiusM * 1.01 + 0.01);
        return new BBox(lon - dLon, lat - dLat, lon + dLon, lat + dLat);
    }

    @Override
    public boolean contains(double la, double lo) {
        LocalPlane p = new LocalPlane(lat, lon);
        double x = p.x(lo);
        double y = p.y(la);
        return x * x + y * y <= radiusM * radiusM;
    }

    @Override
    public boolean crossesPolyline(double[] lats, double[] lons) {
        LocalPlane p = new LocalPlane(lat, lon);
        double r2 = radiusM * radiusM;
        double px = p.x(lons[0]);
        double py = p.y(lats[0]);
        if (lats.length == 1) {
            return px * px + py * py <= r2;
        }
        for (int i = 1; i < lats.length; i++) {
            double qx = p.x(lons[i]);
            double qy = p.y(lats[i]);
            if (LocalPlane.distanceSqToOrigin(px, py, qx, qy) <= r2) {
                return true;
            }
            px = qx;
            py = qy;
        }
        return false;
    }

    @Override
    public double refLat() {
        return lat;
    }

    @Override
    public double refLon() {
        return lon;
    }
}
