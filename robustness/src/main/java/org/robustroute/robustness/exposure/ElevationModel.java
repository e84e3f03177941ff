package org.robustroute.robustness.exposure;

/**
 * Ground elevation at any position, for line of sight. Implementations may adapt a DEM raster or the elevations
 * stored on graph nodes.
 */
public interface ElevationModel {
    /** @return ground elevation, metres above the geoid; NaN where unknown */
    double elevation(double lat, double lon);
}
