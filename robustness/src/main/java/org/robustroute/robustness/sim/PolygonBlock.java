package org.robustroute.robustness.sim;

import java.util.Arrays;
import org.robustroute.graph.BBox;

/**
 * A polygonal roadblock (a closed area such as a flooded field or a cordon): an edge is closed when any point of its
 * polyline lies inside the polygon or any of its segments crosses the polygon's boundary (the study's
 * line-polygon test, eq. 2.8-2.10, as n segment-segment tests).
 */
public final class PolygonBlock implements Roadblock {
    private final double[] lats;
    private final double[] lons;
    private final LocalPlane plane;
    private final double[] xs;
    private final double[] ys;
    private final BBox bounds;
    private final double refLat;
    private final double refLon;

    /**
     * @param lats vertex latitudes, degrees, at least 3; the ring closes by itself (repeating the first vertex is
     *             allowed)
     * @param lons vertex longitudes, degrees, same count
     */
    public PolygonBlock(double[] lats, double[] lons) {
        if (lats.length != lons.length) {
            throw new IllegalArgumentException("polygon block: " + lats.length + " latitudes but " + lons.length
                    + " longitudes");
        }
        int n = lats.length;
        if (n > 1 && lats[0] == lats[n - 1] && lons[0] == lons[n - 1]) {
            n--;
        }
        if (n < 3) {
            throw new IllegalArgumentException("polygon block needs at least 3 distinct vertices, got " + n);
        }
        this.lats = Arrays.copyOf(lats, n);
        this.lons = Arrays.copyOf(lons, n);
        BBox b = BBox.empty();
        double sLat = 0;
        double sLon = 0;
        for (int i = 0; i < n; i++) {
            b = b.extend(this.lats[i], this.lons[i]);
            sLat += this.lats[i];
            sLon += this.lons[i];
        }
        this.bounds = b;
        this.refLat = sLat / n;
        this.refLon = sLon / n;
        this.plane = new LocalPlane(refLat, refLon);
        this.xs = new double[n];
        this.ys = new double[n];
        for (int i = 0; i < n; i++) {
            xs[i] = plane.x(this.lons[i]);
            ys[i] = plane.y(this.lats[i]);
        }
    }

    /** @return the vertex latitudes, degrees (ring not repeated) */
    public double[] lats() {
        return lats.clone();
    }

    /** @return the vertex longitudes, degrees (ring not repeated) */
    public double[] lons() {
        return lons.clone();
    }

    @Override
    public BBox bounds() {
        double dLat = plane.latDegrees(0.01);
        double dLon = plane.lonDegrees(0.01);
        return new BBox(bounds.minLon() - dLon, bounds.minLat() - dLat, bounds.maxLon() + dLon,
                bounds.maxLat() + dLat);
    }

    @Override
    public boolean contains(double lat, double lon) {
        return LocalPlane.insidePolygon(xs, ys, plane.x(lon), plane.y(lat));
    }

    @Override
    public boolean crossesPolyline(double[] pLats, double[] pLons) {
        double ax = plane.x(pLons[0]);
        double ay = plane.y(pLats[0]);
        if (LocalPlane.insidePolygon(xs, ys, ax, ay)) {
            return true;
        }
        for (int i = 1; i < pLats.length; i++) {
            double bx = plane.x(pLons[i]);
            double by = plane.y(pLats[i]);
            for (int k = 0, j = xs.length - 1; k < xs.length; j = k++) {
                if (LocalPlane.segmentsIntersect(ax, ay, bx, by, xs[j], ys[j], xs[k], ys[k])) {
                    return true;
                }
            }
            ax = bx;
            ay = by;
        }
        // no vertex inside and no boundary crossing: the polyline lies wholly outside
        return false;
    }

    @Override
    public double refLat() {
        return refLat;
    }

    @Override
    public double refLon() {
        return refLon;
    }
}
