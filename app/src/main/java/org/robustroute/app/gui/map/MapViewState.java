package org.robustroute.app.gui.map;

import java.awt.geom.Point2D;
import org.robustroute.graph.BBox;

/**
 * The one immutable description of what the map view shows: spherical Web Mercator projection (EPSG:3857), the
 * projected point at the centre of the component, the scale and the component size. Every screen to map
 * conversion goes through an instance; a pan or zoom makes a new instance (JOSM's {@code MapViewState}).
 * <p>
 * Screen coordinates are pixels with the origin at the top-left corner, x to the right, y down. Projected
 * coordinates are Web Mercator metres (x east, y north).
 */
public final class MapViewState {
    /** Sphere radius of Web Mercator, metres. */
    public static final double MERCATOR_RADIUS_M = 6_378_137.0;
    /** Latitude limit of Web Mercator, degrees. */
    public static final double MAX_LAT = 85.05112878;
    /** Most zoomed in: projected metres per pixel. */
    public static final double MIN_SCALE = 0.05;
    /** Most zoomed out: projected metres per pixel (the whole world is about 156 km/px at 256 px). */
    public static final double MAX_SCALE = 20_000.0;

    private final double centerX;
    private final double centerY;
    private final double scale;
    private final int width;
    private final int height;

    private MapViewState(double centerX, double centerY, double scale, int width, int height) {
        this.centerX = centerX;
        this.centerY = centerY;
        this.scale = clampScale(scale);
        this.width = Math.max(1, width);
        this.height = Math.max(1, height);
    }

    /**
     * @param centerLat latitude at the centre of the view, degrees
     * @param centerLon longitude at the centre of the view, degrees
     * @param scale     projected metres per pixel, clamped to [{@link #MIN_SCALE}, {@link #MAX_SCALE}]
     * @param width     component width, pixels
     * @param height    component height, pixels
     */
    public static MapViewState of(double centerLat, double centerLon, double scale, int width, int height) {
        return new MapViewState(projectX(centerLon), projectY(centerLat), scale, width, height);
    }

    /** @return a view of the box with a margin of {@code marginPx} pixels on each side */
    public static MapViewState fit(BBox box, int width, int height, int marginPx) {
        return of(0, 0, 1, width, height).zoomTo(box, marginPx);
    }

    private static double clampScale(double s) {
        if (!(s > 0) || Double.isNaN(s)) {
            return MAX_SCALE;
        }
        return Math.max(MIN_SCALE, Math.min(MAX_SCALE, s));
    }

    /** @return projected x of a longitude, metres */
    public static double projectX(double lon) {
        return MERCATOR_RADIUS_M * Math.toRadians(lon);
    }

    /** @return projected y of a latitude (clamped to the Mercator limit), metres */
    public static double projectY(double lat) {
        double l = Math.toRadians(Math.max(-MAX_LAT, Math.min(MAX_LAT, lat)));
        return MERCATOR_RADIUS_M * Math.log(Math.tan(Math.PI / 4 + l / 2));
    }

    /** @return longitude of a projected x, degrees */
    public static double unprojectX(double x) {
        return Math.toDegrees(x / MERCATOR_RADIUS_M);
    }

    /** @return latitude of a projected y, degrees */
    public static double unprojectY(double y) {
        return Math.toDegrees(2 * Math.atan(Math.exp(y / MERCATOR_RADIUS_M)) - Math.PI / 2);
    }

    /** @return screen x of a longitude, pixels */
    public double screenX(double lon) {
        return (projectX(lon) - centerX) / scale + width / 2.0;
    }

    /** @return screen y of a latitude, pixels */
    public double screenY(double lat) {
        return (centerY - projectY(lat)) / scale + height / 2.0;
    }

    /** @return the screen point of a geographic point, pixels */
    public Point2D.Double toScreen(double lat, double lon) {
        return new Point2D.Double(screenX(lon), screenY(lat));
    }

    /** @return latitude under a screen point, degrees */
    public double latAt(double screenY) {
        return unprojectY(centerY - (screenY - height / 2.0) * scale);
    }

    /** @return longitude under a screen point, degrees */
    public double lonAt(double screenX) {
        return unprojectX(centerX + (screenX - width / 2.0) * scale);
    }

    /** @return the geographic point under a screen point */
    public LatLon toLatLon(double screenX, double screenY) {
        return new LatLon(latAt(screenY), lonAt(screenX));
    }

    /** @return projected metres per pixel */
    public double scale() {
        return scale;
    }

    /** @return ground metres per pixel at the centre latitude (Mercator scale factor removed) */
    public double groundMetresPerPixel() {
        return scale * Math.cos(Math.toRadians(center().lat()));
    }

    /** @return the geographic point at the centre of the view */
    public LatLon center() {
        return new LatLon(unprojectY(centerY), unprojectX(centerX));
    }

    public int width() {
        return width;
    }

    public int height() {
        return height;
    }

    /** @return the geographic box the component shows */
    public BBox visibleBox() {
        return new BBox(lonAt(0), latAt(height), lonAt(width), latAt(0));
    }

    /** @return the same map centre and scale in a component of another size */
    public MapViewState withSize(int w, int h) {
        return new MapViewState(centerX, centerY, scale, w, h);
    }

    /** @return the view moved so that the content slides by (dx, dy) pixels (a drag to the right gives dx > 0) */
    public MapViewState panBy(double dx, double dy) {
        return new MapViewState(centerX - dx * scale, centerY + dy * scale, scale, width, height);
    }

    /** @return the view centred on the point, same scale */
    public MapViewState centeredOn(double lat, double lon) {
        return new MapViewState(projectX(lon), projectY(lat), scale, width, height);
    }

    /**
     * Zooms keeping the map point under (sx, sy) in place.
     *
     * @param factor greater than 1 zooms in (fewer metres per pixel)
     */
    public MapViewState zoomAt(double factor, double sx, double sy) {
        double newScale = clampScale(scale / factor);
        double mx = centerX + (sx - width / 2.0) * scale;
        double my = centerY - (sy - height / 2.0) * scale;
        double cx = mx - (sx - width / 2.0) * newScale;
        double cy = my + (sy - height / 2.0) * newScale;
        return new MapViewState(cx, cy, newScale, width, height);
    }

    /** @return the view showing the whole box with a margin, as close as the zoom limits allow */
    public MapViewState zoomTo(BBox box, int marginPx) {
        if (box == null || box.isEmpty()) {
            return this;
        }
        double x0 = projectX(box.minLon());
        double x1 = projectX(box.maxLon());
        double y0 = projectY(box.minLat());
        double y1 = projectY(box.maxLat());
        double usableW = Math.max(1, width - 2.0 * marginPx);
        double usableH = Math.max(1, height - 2.0 * marginPx);
        double s = Math.max((x1 - x0) / usableW, (y1 - y0) / usableH);
        return new MapViewState((x0 + x1) / 2, (y0 + y1) / 2, s, width, height);
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof MapViewState m && m.centerX == centerX && m.centerY == centerY && m.scale == scale
                && m.width == width && m.height == height;
    }

    @Override
    public int hashCode() {
        return java.util.Objects.hash(centerX, centerY, scale, width, height);
    }

    @Override
    public String toString() {
        LatLon c = center();
        return String.format(java.util.Locale.ROOT, "MapViewState[%.6f,%.6f %.3f m/px %dx%d]", c.lat(), c.lon(),
                scale, width, height);
    }
}
