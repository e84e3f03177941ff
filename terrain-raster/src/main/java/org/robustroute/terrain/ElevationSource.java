package org.robustroute.terrain;

import java.util.List;

/**
 * Elevation rasters (GeoTIFF or SRTM), heights in metres. Interpolates bilinearly between pixel centres; a
 * position without data (outside every raster, or next to a nodata pixel) has no elevation (NaN).
 */
public final class ElevationSource extends RasterLayer {
    private final double[] tmp = new double[2];

    ElevationSource(List<GridRaster> rasters) {
        super(rasters);
    }

    /**
     * @param lon longitude, degrees WGS84
     * @param lat latitude, degrees WGS84
     * @return the interpolated height, metres; NaN where there is no data
     */
    public synchronized double elevation(double lon, double lat) {
        int i = rasterAt(lon, lat, tmp);
        return i < 0 ? Double.NaN : rasters.get(i).bilinear(tmp[0], tmp[1]);
    }
}
