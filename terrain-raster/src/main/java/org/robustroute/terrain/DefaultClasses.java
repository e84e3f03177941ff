package org.robustroute.terrain;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.robustroute.graph.BBox;
import org.robustroute.graph.DataException;
import org.robustroute.graph.LasClass;

/**
 * Gives a default land class to the parts of an area that no class raster covers: pixels without data, pixels of
 * class 1 (unclassified: what a class raster derived from OSM holds where no landcover polygon lies), and the
 * positions outside every class raster. The real rasters keep priority; behind them lies a uniform background
 * raster over the area, so the merge walks it like any other raster.
 */
public final class DefaultClasses {
    /** Pixel size of the uniform background raster, degrees; uniform, so its size only bounds the walk's steps. */
    private static final double BACKGROUND_PIXEL_DEG = 0.01;
    /** Lattice on which the uncovered share of the area is measured, points per side. */
    private static final int SHARE_LATTICE = 256;

    /** The class layer with the default applied, and the share of the area that got it. */
    public record Result(ClassSource classes, double defaultShare) {
    }

    private DefaultClasses() {
    }

    /**
     * @param classes    the class rasters; they are taken over (closed with the result, never separately)
     * @param code       the LAS class code for uncovered ground, a known class of terrain.yaml
     * @param area       the area to cover, degrees
     * @param params     grid settings (known classes, cache size)
     * @return the layer with the default applied and the uncovered share of the area (0..1), measured on a
     * 256 x 256 lattice of positions
     * @throws DataException when the code is not a known class
     */
    public static Result apply(ClassSource classes, int code, BBox area, TerrainParams params) {
        if (!params.isKnown(code) || code == LasClass.UNCLASSIFIED) {
            classes.close();
            throw new DataException(String.format(Locale.ROOT, "--default-class %d is not a known class of"
                    + " config/%s other than 1 (unclassified); use one of its known_classes, e.g. 3 for low"
                    + " vegetation", code, TerrainParams.FILE));
        }
        double share = uncoveredShare(classes, area);
        List<GridRaster> rasters = new ArrayList<>();
        for (GridRaster r : classes.rasters) {
            rasters.add(r.withDefault(LasClass.UNCLASSIFIED, code, params.cacheBytes()));
        }
        rasters.add(background(code, area));
        return new Result(new ClassSource(rasters), share);
    }

    private static double uncoveredShare(ClassSource classes, BBox area) {
        long uncovered = 0;
        int n = SHARE_LATTICE;
        for (int j = 0; j < n; j++) {
            double lat = area.minLat() + (j + 0.5) / n * (area.maxLat() - area.minLat());
            for (int i = 0; i < n; i++) {
                double lon = area.minLon() + (i + 0.5) / n * (area.maxLon() - area.minLon());
                int c = classes.classAt(lon, lat);
                if (c == ClassSource.NO_DATA || c == LasClass.UNCLASSIFIED) {
                    uncovered++;
                }
            }
        }
        return (double) uncovered / ((long) n * n);
    }

    private static GridRaster background(int code, BBox area) {
        double p = BACKGROUND_PIXEL_DEG;
        // one pixel of margin on every side, so that every grid position lies between pixel centres
        double west = Math.floor(area.minLon() / p) * p - p;
        double north = Math.ceil(area.maxLat() / p) * p + p;
        int w = (int) Math.ceil((area.maxLon() + p - west) / p) + 1;
        int h = (int) Math.ceil((north - area.minLat() + p) / p) + 1;
        byte[] codes = new byte[w * h];
        java.util.Arrays.fill(codes, (byte) code);
        double[] g2c = {west + p / 2, p, 0, north - p / 2, 0, -p};
        return new GridRaster("default class " + code, null, w, h, g2c, null, null, Double.NaN,
                new ArrayBlockReader(codes, w), 4L * w * h + 1024);
    }
}
