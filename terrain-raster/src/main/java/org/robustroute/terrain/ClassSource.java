package org.robustroute.terrain;

import java.util.List;

/** Land-class rasters holding LAS 1.4 class codes (uint8), looked up by nearest pixel. */
public final class ClassSource extends RasterLayer {
    /** Returned where no raster has data. */
    public static final int NO_DATA = -1;
    private final double[] tmp = new double[2];

    ClassSource(List<GridRaster> rasters) {
        super(rasters);
    }

    /**
     * @param lon longitude, degrees WGS84
     * @param lat latitude, degrees WGS84
     * @return the class code of the pixel holding the position, or {@link #NO_DATA}
     */
    public synchronized int classAt(double lon, double lat) {
        int i = rasterAt(lon, lat, tmp);
        if (i < 0) {
            return NO_DATA;
        }
        float v = rasters.get(i).valueAt(tmp[0], tmp[1]);
        return Float.isNaN(v) ? NO_DATA : (int) v;
    }
}
