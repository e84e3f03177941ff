package org.robustroute.app.gui.map;

import java.util.Locale;

/**
 * A geographic point.
 *
 * @param lat latitude, degrees WGS84
 * @param lon longitude, degrees WGS84
 */
public record LatLon(double lat, double lon) {

    /** @return "lat, lon" with six decimals (about 0.1 m), the form {@link #parse} reads */
    public String format() {
        return String.format(Locale.ROOT, "%.6f, %.6f", lat, lon);
    }

    /**
     * Parses "lat, lon" or "lat lon" in decimal degrees.
     *
     * @throws IllegalArgumentException with a message for the user naming the text and what is expected
     */
    public static LatLon parse(String text) {
        String t = text == null ? "" : text.trim();
        String[] p = t.split("[,;\\s]+");
        if (p.length != 2) {
            throw new IllegalArgumentException("'" + t + "' is not a coordinate: type latitude, longitude in "
                    + "decimal degrees, for example 49.9712, 11.5874");
        }
        double lat;
        double lon;
        try {
            lat = Double.parseDouble(p[0]);
            lon = Double.parseDouble(p[1]);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("'" + t + "' has a part that is not a number: type latitude, "
                    + "longitude in decimal degrees, for example 49.9712, 11.5874");
        }
        if (!(lat >= -90 && lat <= 90)) {
            throw new IllegalArgumentException("latitude " + p[0] + " is outside -90..90 degrees");
        }
        if (!(lon >= -180 && lon <= 180)) {
            throw new IllegalArgumentException("longitude " + p[1] + " is outside -180..180 degrees");
        }
        return new LatLon(lat, lon);
    }
}
