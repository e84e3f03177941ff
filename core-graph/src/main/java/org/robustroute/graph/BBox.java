package org.robustroute.graph;

/**
 * A longitude/latitude box in WGS84 degrees.
 *
 * @param minLon western edge, degrees
 * @param minLat southern edge, degrees
 * @param maxLon eastern edge, degrees
 * @param maxLat northern edge, degrees
 */
public record BBox(double minLon, double minLat, double maxLon, double maxLat) {

    /** An empty box that any {@link #extend} replaces. */
    public static BBox empty() {
        return new BBox(Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY,
                Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY);
    }

    /** @return true when the box holds no point */
    public boolean isEmpty() {
        return minLon > maxLon || minLat > maxLat;
    }

    /** @return the smallest box holding this box and the point */
    public BBox extend(double lat, double lon) {
        return new BBox(Math.min(minLon, lon), Math.min(minLat, lat), Math.max(maxLon, lon), Math.max(maxLat, lat));
    }

    /** @return true when the point lies inside or on the border */
    public boolean contains(double lat, double lon) {
        return lat >= minLat && lat <= maxLat && lon >= minLon && lon <= maxLon;
    }

    /** @return true when the two boxes share at least one point */
    public boolean intersects(BBox o) {
        return !(o.minLon > maxLon || o.maxLon < minLon || o.minLat > maxLat || o.maxLat < minLat);
    }

    /**
     * Parses {@code MINLON,MINLAT,MAXLON,MAXLAT}.
     *
     * @throws IllegalArgumentException naming the text when it is not four ordered numbers
     */
    public static BBox parse(String text) {
        String[] p = text.split(",");
        if (p.length != 4) {
            throw new IllegalArgumentException("bounding box '" + text
                    + "' must be MINLON,MINLAT,MAXLON,MAXLAT (four numbers, degrees)");
        }
        try {
            BBox b = new BBox(Double.parseDouble(p[0].trim()), Double.parseDouble(p[1].trim()),
                    Double.parseDouble(p[2].trim()), Double.parseDouble(p[3].trim()));
            // comparisons with NaN are false, so a NaN would pass the checks below and select an arbitrary part
            if (!(b.minLon() >= -180 && b.maxLon() <= 180 && b.minLat() >= -90 && b.maxLat() <= 90)) {
                throw new IllegalArgumentException("bounding box '" + text + "' must hold numbers with longitudes"
                        + " in -180 .. 180 and latitudes in -90 .. 90 (is the order MINLON,MINLAT,MAXLON,MAXLAT?)");
            }
            if (b.isEmpty()) {
                throw new IllegalArgumentException("bounding box '" + text + "' has min greater than max");
            }
            return b;
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("bounding box '" + text + "' has a value that is not a number");
        }
    }

    @Override
    public String toString() {
        return String.format(java.util.Locale.ROOT, "%.6f,%.6f,%.6f,%.6f", minLon, minLat, maxLon, maxLat);
    }
}
