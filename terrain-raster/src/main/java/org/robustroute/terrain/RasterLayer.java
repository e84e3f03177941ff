package org.robustroute.terrain;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.robustroute.graph.BBox;

/**
 * One quantity (elevation or land class) given by one or more raster files, for example two neighbouring SRTM
 * tiles. A position is looked up in the first raster that covers it. Close it when done: it holds open files.
 */
public abstract class RasterLayer implements AutoCloseable {
    final List<GridRaster> rasters;

    RasterLayer(List<GridRaster> rasters) {
        if (rasters.isEmpty()) {
            throw new IllegalArgumentException("a raster layer needs at least one raster");
        }
        this.rasters = List.copyOf(rasters);
    }

    /** @return the files, in the order given; empty entries (null) for rasters made in memory */
    public List<Path> files() {
        List<Path> out = new ArrayList<>();
        for (GridRaster r : rasters) {
            out.add(r.file);
        }
        return out;
    }

    /** @return the names of the rasters, for messages and metadata */
    public List<String> names() {
        List<String> out = new ArrayList<>();
        for (GridRaster r : rasters) {
            out.add(r.name);
        }
        return out;
    }

    /** @return the longitude/latitude box covering every raster, degrees */
    public BBox extent() {
        BBox b = BBox.empty();
        for (GridRaster r : rasters) {
            BBox e = r.wgs84Extent();
            b = b.extend(e.minLat(), e.minLon()).extend(e.maxLat(), e.maxLon());
        }
        return b;
    }

    /** @return total pixels of all rasters */
    public long pixelCount() {
        long n = 0;
        for (GridRaster r : rasters) {
            n += (long) r.width * r.height;
        }
        return n;
    }

    /** @return pixels decoded so far by reads of this layer */
    public long pixelsDecoded() {
        long n = 0;
        for (GridRaster r : rasters) {
            n += r.pixelsDecoded();
        }
        return n;
    }

    /**
     * @return index of the first raster that covers the position between pixel centres, else of the first whose
     * pixels cover it at all (outer half-pixel rim), or -1; its pixel coordinates are left in {@code pixelOut}
     */
    int rasterAt(double lon, double lat, double[] pixelOut) {
        int rim = -1;
        double rimCol = 0;
        double rimRow = 0;
        for (int i = 0; i < rasters.size(); i++) {
            pixelOut[0] = lon;
            pixelOut[1] = lat;
            GridRaster r = rasters.get(i);
            r.toPixel(pixelOut, 1);
            if (r.containsInterior(pixelOut[0], pixelOut[1])) {
                return i;
            }
            if (rim < 0 && r.containsPixel(pixelOut[0], pixelOut[1])) {
                rim = i;
                rimCol = pixelOut[0];
                rimRow = pixelOut[1];
            }
        }
        pixelOut[0] = rimCol;
        pixelOut[1] = rimRow;
        return rim;
    }

    /** @return a description of the extent for messages */
    String describeExtent() {
        BBox e = extent();
        return String.format(Locale.ROOT, "lon %.5f..%.5f, lat %.5f..%.5f", e.minLon(), e.maxLon(), e.minLat(),
                e.maxLat());
    }

    @Override
    public void close() {
        for (GridRaster r : rasters) {
            r.close();
        }
    }
}
