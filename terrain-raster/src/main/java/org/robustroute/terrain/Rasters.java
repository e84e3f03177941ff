package org.robustroute.terrain;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.apache.sis.referencing.CRS;
import org.apache.sis.referencing.CommonCRS;
import org.apache.sis.referencing.operation.transform.MathTransforms;
import org.opengis.referencing.crs.CoordinateReferenceSystem;
import org.opengis.referencing.crs.SingleCRS;
import org.opengis.referencing.operation.Matrix;
import org.opengis.referencing.operation.MathTransform;
import org.opengis.util.FactoryException;
import org.robustroute.graph.DataException;

/**
 * Opens elevation and land-class rasters, picking the reader by file type: GeoTIFF ({@code .tif}, any CRS the file
 * declares, read through Apache SIS) or SRTM ({@code .hgt}, {@code .hgt.zip}). Bad files are refused with a
 * {@link DataException} naming the file and what to do.
 */
public final class Rasters {
    /** Default memory for decoded blocks per raster, bytes. */
    public static final long DEFAULT_CACHE_BYTES = 48L << 20;

    private Rasters() {
    }

    /** Opens elevation rasters (metres) with the default block cache. */
    public static ElevationSource openElevation(Path... files) {
        return openElevation(DEFAULT_CACHE_BYTES, files);
    }

    /**
     * @param cacheBytes memory for decoded blocks per raster, bytes
     * @param files      GeoTIFF or SRTM files
     */
    public static ElevationSource openElevation(long cacheBytes, Path... files) {
        return new ElevationSource(openAll(files, cacheBytes, false));
    }

    /** Opens land-class rasters (integer LAS codes) with the default block cache. */
    public static ClassSource openClasses(Path... files) {
        return openClasses(DEFAULT_CACHE_BYTES, files);
    }

    /**
     * @param cacheBytes memory for decoded blocks per raster, bytes
     * @param files      GeoTIFF files of integer class codes
     */
    public static ClassSource openClasses(long cacheBytes, Path... files) {
        return new ClassSource(openAll(files, cacheBytes, true));
    }

    /** Wraps a class grid made in memory in longitude/latitude (for classes derived from OSM). */
    static ClassSource classesInMemory(String name, byte[] codes, int width, int height, double west,
                                       double north, double pixelLon, double pixelLat) {
        double[] g2c = {west + pixelLon / 2, pixelLon, 0, north - pixelLat / 2, 0, -pixelLat};
        GridRaster r = new GridRaster(name, null, width, height, g2c, null, null, Double.NaN,
                new ArrayBlockReader(codes, width), DEFAULT_CACHE_BYTES);
        return new ClassSource(List.of(r));
    }

    private static List<GridRaster> openAll(Path[] files, long cacheBytes, boolean classes) {
        if (files == null || files.length == 0) {
            throw new DataException("no " + (classes ? "class" : "elevation") + " raster file given");
        }
        List<GridRaster> out = new ArrayList<>();
        try {
            for (Path f : files) {
                out.add(open(f, cacheBytes, classes));
            }
        } catch (RuntimeException e) {
            for (GridRaster r : out) {
                r.close();
            }
            throw e;
        }
        return out;
    }

    /**
     * Checks, without decoding it, that the file can be one of the rasters: it exists, and is a TIFF or an SRTM
     * tile (named after its corner). Commands call this before long work, so a wrong file is refused at once.
     *
     * @param classes true for a land-class raster (no SRTM tiles), false for elevation
     * @throws DataException naming the file, what it is instead and where it belongs
     */
    public static void check(Path file, boolean classes) {
        if (!Files.isRegularFile(file)) {
            throw new DataException("raster file " + file + " does not exist or is not a file");
        }
        String lower = file.getFileName().toString().toLowerCase(Locale.ROOT);
        if (lower.endsWith(".hgt") || lower.endsWith(".hgt.zip")) {
            if (classes) {
                throw new DataException(file + " is an SRTM elevation tile, not a land-class raster");
            }
            return;
        }
        byte[] head = new byte[4];
        int n;
        try (InputStream in = Files.newInputStream(file)) {
            n = in.readNBytes(head, 0, 4);
        } catch (IOException e) {
            throw new DataException("cannot read raster file " + file + ": " + e.getMessage(), e);
        }
        if (!TiffInfo.looksLikeTiff(head, n)) {
            String kind = org.robustroute.graph.FileKind.of(file);
            throw new DataException(file + " is neither a GeoTIFF nor an SRTM .hgt file" + (kind != null
                    ? ": it is " + kind : "; convert it to GeoTIFF, for example with `gdal_translate in out.tif`"));
        }
    }

    static GridRaster open(Path file, long cacheBytes, boolean classes) {
        check(file, classes);
        String lower = file.getFileName().toString().toLowerCase(Locale.ROOT);
        if (lower.endsWith(".hgt") || lower.endsWith(".hgt.zip")) {
            return openHgt(file, cacheBytes);
        }
        return openTiff(file, cacheBytes, classes);
    }

    private static GridRaster openHgt(Path file, long cacheBytes) {
        HgtBlockReader r = HgtBlockReader.open(file);
        double step = r.step();
        double[] g2c = {r.west, step, 0, r.south + 1, 0, -step};
        return new GridRaster(file.getFileName().toString(), file, r.size, r.size, g2c, null, null,
                HgtBlockReader.VOID, r, cacheBytes);
    }

    private static GridRaster openTiff(Path file, long cacheBytes, boolean classes) {
        TiffInfo info = TiffInfo.read(file);
        if (classes && info.sampleFormat == TiffInfo.SAMPLE_FLOAT) {
            throw new DataException(file + " holds floating-point samples (" + info.sampleType() + "), but a class"
                    + " raster must hold integer LAS class codes (uint8)");
        }
        if (!classes && info.bitsPerSample > 32 && info.sampleFormat != TiffInfo.SAMPLE_FLOAT) {
            throw new DataException(file + " holds " + info.sampleType() + " samples; give int16, int32 or"
                    + " float32 heights");
        }
        SisBlockReader reader = SisBlockReader.open(file, info);
        // SIS reads the georeferencing; pixels of the common layouts are decoded directly (much faster)
        BlockReader pixels = reader;
        try {
            if (DirectTiffBlockReader.supports(info) && !Boolean.getBoolean("robustroute.sisPixels")) {
                pixels = DirectTiffBlockReader.open(file, info);
            }
            Matrix m = MathTransforms.getMatrix(reader.gridToCrs());
            if (m == null || m.getNumRow() != 3 || m.getNumCol() != 3) {
                throw new DataException(file + ": its grid-to-CRS transform is not a 2-D affine transform; warp it"
                        + " to a regular grid with `gdalwarp`");
            }
            double[] g2c = {m.getElement(0, 2), m.getElement(0, 0), m.getElement(0, 1),
                    m.getElement(1, 2), m.getElement(1, 0), m.getElement(1, 1)};
            CoordinateReferenceSystem crs = reader.crs();
            SingleCRS horizontal = CRS.getHorizontalComponent(crs);
            if (horizontal == null || crs.getCoordinateSystem().getDimension() != 2) {
                throw new DataException(file + ": its coordinate system " + crs.getName() + " is not a 2-D"
                        + " horizontal system");
            }
            checkOnEarth(file, crs, g2c, info.width, info.height);
            MathTransform fromWgs84 = CRS.findOperation(CommonCRS.WGS84.normalizedGeographic(), crs, null)
                    .getMathTransform();
            MathTransform toWgs84 = fromWgs84.inverse();
            if (pixels != reader) {
                reader.close();
            }
            return new GridRaster(file.getFileName().toString(), file, info.width, info.height, g2c, fromWgs84,
                    toWgs84, info.nodata, pixels, cacheBytes);
        } catch (FactoryException | org.opengis.referencing.operation.NoninvertibleTransformException e) {
            reader.close();
            pixels.close();
            throw new DataException(file + ": its coordinate system cannot be related to WGS 84 ("
                    + e.getMessage() + "); reproject it, for example with `gdalwarp -t_srs EPSG:4326`", e);
        } catch (RuntimeException e) {
            reader.close();
            pixels.close();
            throw e;
        }
    }

    /** Farthest a corner may lie from the CRS origin: 2.5 times the earth's circumference, m. */
    private static final double MAX_OFFSET_M = 1e8;
    /** Farthest a corner may lie from the CRS origin in a geographic CRS, degrees (two turns of longitude). */
    private static final double MAX_OFFSET_DEG = 720;

    /**
     * Refuses georeferencing that places the raster's corners off the earth (a damaged tiepoint or pixel scale):
     * worked out from the affine transform alone, because Apache SIS's projections are not meant for such
     * coordinates (its Transverse Mercator fails an internal assertion on an easting of 1e48 m).
     */
    private static void checkOnEarth(Path file, CoordinateReferenceSystem crs, double[] g2c, int w, int h) {
        double[] limits = new double[2];
        for (int axis = 0; axis < 2; axis++) {
            javax.measure.Unit<?> unit = crs.getCoordinateSystem().getAxis(axis).getUnit();
            if (org.apache.sis.measure.Units.isLinear(unit)) {
                limits[axis] = MAX_OFFSET_M / standard(unit);
            } else if (org.apache.sis.measure.Units.isAngular(unit)) {
                limits[axis] = Math.toRadians(MAX_OFFSET_DEG) / standard(unit);
            } else {
                limits[axis] = Double.POSITIVE_INFINITY;
            }
        }
        for (double[] px : new double[][] {{0, 0}, {w, 0}, {0, h}, {w, h}}) {
            double x = g2c[0] + g2c[1] * px[0] + g2c[2] * px[1];
            double y = g2c[3] + g2c[4] * px[0] + g2c[5] * px[1];
            if (!(Math.abs(x) <= limits[0]) || !(Math.abs(y) <= limits[1])) {
                throw new DataException(String.format(Locale.ROOT, "%s: its georeferencing places pixel corner"
                        + " (%.0f, %.0f) at %.6g, %.6g in %s, off the earth; the tiepoint or pixel scale is damaged."
                        + " Georeference it again, for example with"
                        + " `gdal_translate -a_srs EPSG:4326 -a_ullr WEST NORTH EAST SOUTH in.tif out.tif`",
                        file, px[0], px[1], x, y, crs.getName().getCode()));
            }
        }
    }

    @SuppressWarnings({"unchecked", "rawtypes"})
    private static double standard(javax.measure.Unit<?> unit) {
        return org.apache.sis.measure.Units.toStandardUnit((javax.measure.Unit) unit);
    }
}
