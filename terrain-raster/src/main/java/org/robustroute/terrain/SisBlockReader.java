package org.robustroute.terrain;

import java.awt.Rectangle;
import java.awt.image.Raster;
import java.awt.image.RenderedImage;
import java.nio.file.Path;
import org.apache.sis.coverage.grid.GridCoverage;
import org.apache.sis.coverage.grid.GridExtent;
import org.apache.sis.coverage.grid.GridGeometry;
import org.apache.sis.coverage.grid.PixelInCell;
import org.apache.sis.storage.Aggregate;
import org.apache.sis.storage.DataStore;
import org.apache.sis.storage.DataStoreException;
import org.apache.sis.storage.DataStores;
import org.apache.sis.storage.GridCoverageResource;
import org.apache.sis.storage.Resource;
import org.opengis.referencing.crs.CoordinateReferenceSystem;
import org.opengis.referencing.operation.MathTransform;
import org.robustroute.graph.DataException;

/**
 * Reads windows of a GeoTIFF through Apache SIS. Each {@link #read} asks the store for just that sub-grid, so it
 * decodes only the tiles or strips covering the window and keeps nothing afterwards.
 */
final class SisBlockReader implements BlockReader {
    private final Path file;
    private final DataStore store;
    private final GridCoverageResource resource;
    private final GridGeometry grid;
    private final MathTransform gridToCrs;
    private final int blockW;
    private final int blockH;

    private SisBlockReader(Path file, DataStore store, GridCoverageResource resource, int blockW, int blockH) {
        this.file = file;
        this.store = store;
        this.resource = resource;
        try {
            this.grid = resource.getGridGeometry();
        } catch (DataStoreException e) {
            throw new DataException(file + ": cannot read the grid geometry: " + e.getMessage(), e);
        }
        if (!grid.isDefined(GridGeometry.GRID_TO_CRS | GridGeometry.CRS | GridGeometry.EXTENT)) {
            throw new DataException(file + " has no usable georeferencing (grid-to-CRS transform or CRS missing);"
                    + " assign one, for example with `gdal_translate -a_srs EPSG:4326 in.tif out.tif`");
        }
        this.gridToCrs = grid.getGridToCRS(PixelInCell.CELL_CENTER);
        this.blockW = blockW;
        this.blockH = blockH;
    }

    /** Opens the first grid coverage of the file; the header must have been checked by {@link TiffInfo}. */
    static SisBlockReader open(Path file, TiffInfo info) {
        DataStore ds;
        try {
            ds = DataStores.open(file);
        } catch (DataStoreException | RuntimeException e) {
            throw new DataException(file + " cannot be opened as a GeoTIFF: " + e.getMessage(), e);
        }
        try {
            GridCoverageResource r = firstCoverage(ds);
            if (r == null) {
                throw new DataException(file + " holds no raster image");
            }
            // read windows that follow the file layout: whole tiles, or bands of whole strips
            int bw;
            int bh;
            if (info.tiled) {
                bw = Math.max(info.tileWidth, 256 / info.tileWidth * info.tileWidth);
                bh = Math.max(info.tileHeight, 256 / info.tileHeight * info.tileHeight);
            } else {
                bw = info.width;
                int rps = info.rowsPerStrip <= 0 ? info.height : Math.min(info.rowsPerStrip, info.height);
                int wanted = Math.max(1, 1 << 20 / Math.max(1, info.width)); // about a megapixel per window
                bh = Math.max(rps, wanted / rps * rps);
            }
            return new SisBlockReader(file, ds, r, bw, bh);
        } catch (DataException e) {
            closeQuietly(ds);
            throw e;
        } catch (DataStoreException | RuntimeException e) {
            // SIS reports a damaged directory while it lists the images, wrapped in its BackingStoreException
            closeQuietly(ds);
            throw new DataException(file + " cannot be read as a GeoTIFF: " + reason(e) + "; export it again, for"
                    + " example with `gdal_translate in.tif out.tif`", e);
        }
    }

    /** @return the message of the exception, or of what SIS wrapped in it */
    private static String reason(Exception e) {
        Throwable t = e instanceof org.apache.sis.util.collection.BackingStoreException && e.getCause() != null
                ? e.getCause() : e;
        String m = t.getMessage() == null ? t.getClass().getSimpleName() : t.getMessage().strip();
        return m.endsWith(".") ? m.substring(0, m.length() - 1) : m;
    }

    private static GridCoverageResource firstCoverage(Resource r) throws DataStoreException {
        if (r instanceof GridCoverageResource g) {
            return g;
        }
        if (r instanceof Aggregate a) {
            for (Resource c : a.components()) {
                GridCoverageResource g = firstCoverage(c);
                if (g != null) {
                    return g;
                }
            }
        }
        return null;
    }

    private static void closeQuietly(DataStore ds) {
        try {
            ds.close();
        } catch (DataStoreException ignored) {
            // already failing with a clearer message
        }
    }

    GridGeometry grid() {
        return grid;
    }

    MathTransform gridToCrs() {
        return gridToCrs;
    }

    CoordinateReferenceSystem crs() {
        return grid.getCoordinateReferenceSystem();
    }

    @Override
    public int blockWidth() {
        return blockW;
    }

    @Override
    public int blockHeight() {
        return blockH;
    }

    @Override
    public void read(int x0, int y0, int w, int h, float[] out) {
        GridExtent sub = new GridExtent(null, new long[]{x0, y0}, new long[]{x0 + w - 1L, y0 + h - 1L}, true);
        GridGeometry domain = new GridGeometry(sub, PixelInCell.CELL_CENTER, gridToCrs, crs());
        try (StallWatchdog watchdog = StallWatchdog.watch()) {
            read(domain, x0, y0, w, h, out, watchdog);
        }
    }

    private void read(GridGeometry domain, int x0, int y0, int w, int h, float[] out, StallWatchdog watchdog) {
        try {
            GridCoverage cov = resource.read(domain, 0).forConvertedValues(false);
            GridExtent got = cov.getGridGeometry().getExtent();
            RenderedImage img = cov.render(null);
            // the coverage may start before the request (whole tiles); map grid to image coordinates
            int ix = (int) (x0 - got.getLow(0)) + img.getMinX();
            int iy = (int) (y0 - got.getLow(1)) + img.getMinY();
            Raster ras = img.getData(new Rectangle(ix, iy, w, h));
            ras.getSamples(ix, iy, w, h, 0, out);
        } catch (DataStoreException | RuntimeException e) {
            String pixels = x0 + ".." + (x0 + w - 1) + " x " + y0 + ".." + (y0 + h - 1);
            if (watchdog.stalled()) {
                throw new DataException(file + " is corrupt: decoding pixels " + pixels + " stalled (a strip or tile"
                        + " holds less data than the image needs once decompressed). Download or export the file"
                        + " again, for example with `gdal_translate in.tif out.tif`", e);
            }
            throw new DataException(file + ": cannot decode pixels " + pixels + " (" + e.getMessage() + "); the file"
                    + " may be corrupt", e);
        }
    }

    @Override
    public void close() {
        closeQuietly(store);
    }
}
