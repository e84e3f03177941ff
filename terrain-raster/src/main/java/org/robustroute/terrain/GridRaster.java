package org.robustroute.terrain;

import java.nio.file.Path;
import java.util.Locale;
import org.opengis.referencing.operation.MathTransform;
import org.opengis.referencing.operation.TransformException;
import org.robustroute.graph.BBox;
import org.robustroute.graph.DataException;

/**
 * One georeferenced raster band read on demand: windows ("blocks") are decoded when a pixel in them is first
 * asked for and kept in a small least-recently-used cache, so memory stays bounded by the cache size however
 * large the raster is. Pixel coordinates are continuous with whole numbers at pixel centres: pixel (c, r) covers
 * [c - 0.5, c + 0.5) x [r - 0.5, r + 0.5).
 * <p>
 * Thread-safe: several threads may read at once, each through its own {@link Cursor} (the methods without one
 * share the raster's, under its lock); the cache is locked only to fetch a block other than the cursor's last, and
 * the block reader is only called under that lock. The block listener is called under it too.
 */
final class GridRaster implements AutoCloseable {
    final String name;
    final Path file;
    final int width;
    final int height;
    private final double[] g2c;     // x = g2c[0] + g2c[1]*col + g2c[2]*row ; y = g2c[3] + g2c[4]*col + g2c[5]*row
    private final double[] c2g;
    /** WGS84 (longitude, latitude) to the raster CRS; null when the raster is in longitude/latitude. */
    private final MathTransform fromWgs84;
    private final MathTransform toWgs84;
    private final double nodata;
    private final BlockReader reader;
    private final int bw;
    private final int bh;
    private final int blocksAcross;
    // block cache: decoded blocks by index, evicting the least recently used beyond maxBlocks
    private final float[][] blocks;
    private final long[] lastUse;
    private final int[] resident;
    private int residentCount;
    private final int maxBlocks;
    private long clock;
    private long pixelsDecoded;
    private BlockListener listener;

    /** Called once for every block the first time it is decoded (not again after eviction). */
    interface BlockListener {
        void decoded(GridRaster raster, float[] values, int count);
    }

    GridRaster(String name, Path file, int width, int height, double[] gridToCrs, MathTransform fromWgs84,
               MathTransform toWgs84, double nodata, BlockReader reader, long cacheBytes) {
        this.name = name;
        this.file = file;
        this.width = width;
        this.height = height;
        this.g2c = gridToCrs.clone();
        double det = g2c[1] * g2c[5] - g2c[2] * g2c[4];
        if (det == 0 || !Double.isFinite(det)) {
            throw new DataException(name + ": its grid-to-CRS transform is degenerate (pixel size 0)");
        }
        this.c2g = new double[]{
                (g2c[2] * g2c[3] - g2c[5] * g2c[0]) / det, g2c[5] / det, -g2c[2] / det,
                (g2c[4] * g2c[0] - g2c[1] * g2c[3]) / det, -g2c[4] / det, g2c[1] / det};
        this.fromWgs84 = fromWgs84 == null || fromWgs84.isIdentity() ? null : fromWgs84;
        this.toWgs84 = this.fromWgs84 == null ? null : toWgs84;
        this.nodata = nodata;
        this.reader = reader;
        this.bw = Math.min(width, Math.max(1, reader.blockWidth()));
        this.bh = Math.min(height, Math.max(1, reader.blockHeight()));
        this.blocksAcross = (width + bw - 1) / bw;
        long blockBytes = 4L * bw * bh;
        // at least two rows of blocks, so that a row-by-row sweep never thrashes
        int blocksDown = (height + bh - 1) / bh;
        long total = (long) blocksAcross * blocksDown;
        if (total > Integer.MAX_VALUE / 2) {
            throw new DataException(name + ": too many blocks (" + total + ")");
        }
        this.maxBlocks = (int) Math.min(total, Math.max(2L * blocksAcross + 2, cacheBytes / blockBytes));
        this.blocks = new float[(int) total][];
        this.lastUse = new long[(int) total];
        this.resident = new int[maxBlocks + 1];
    }

    /**
     * @return a view of the same file whose missing pixels (no data, or the code {@code replaced}) read as
     * {@code code}; it has its own block cache
     */
    GridRaster withDefault(int replaced, int code, long cacheBytes) {
        float nd = (float) nodata;
        boolean hasNodata = !Double.isNaN(nodata);
        BlockReader inner = reader;
        BlockReader filled = new BlockReader() {
            @Override
            public int blockWidth() {
                return inner.blockWidth();
            }

            @Override
            public int blockHeight() {
                return inner.blockHeight();
            }

            @Override
            public void read(int x0, int y0, int w, int h, float[] out) {
                inner.read(x0, y0, w, h, out);
                for (int i = 0; i < w * h; i++) {
                    float v = out[i];
                    if (Float.isNaN(v) || (hasNodata && v == nd) || v == replaced) {
                        out[i] = code;
                    }
                }
            }

            @Override
            public void close() {
                inner.close();
            }
        };
        return new GridRaster(name, file, width, height, g2c, fromWgs84, toWgs84, Double.NaN, filled, cacheBytes);
    }

    void setBlockListener(BlockListener l) {
        this.listener = l;
    }

    private final java.util.BitSet seen = new java.util.BitSet();

    /** @return the value at the pixel, NaN outside the raster or where the raster has no data */
    float value(int col, int row) {
        synchronized (this) {
            return value(own, col, row);
        }
    }

    /**
     * A reader's place in the block cache: the block it read last. Each thread that reads a raster at once with
     * others has its own; the block cache behind them is shared and locked only to fetch another block.
     */
    static final class Cursor {
        private int key = -1;
        private float[] block;
    }

    /** The cursor of {@link #value(int, int)} and the other methods without one; guarded by this. */
    private final Cursor own = new Cursor();

    /** As {@link #value(int, int)} through the caller's cursor; thread-safe with a cursor per thread. */
    float value(Cursor cur, int col, int row) {
        if (col < 0 || row < 0 || col >= width || row >= height) {
            return Float.NaN;
        }
        int bx = col / bw;
        int by = row / bh;
        int key = by * blocksAcross + bx;
        float[] b;
        if (key == cur.key) {
            b = cur.block;
        } else {
            b = block(bx, by, key);
            cur.key = key;
            cur.block = b;
        }
        int x0 = bx * bw;
        int w = Math.min(bw, width - x0);
        return b[(row - by * bh) * w + (col - x0)];
    }

    /** @return the decoded block, read into the cache when it is not there; a block's values never change */
    private synchronized float[] block(int bx, int by, int key) {
        float[] b = blocks[key];
        if (b == null) {
            b = load(bx, by, key);
        }
        lastUse[key] = ++clock;
        return b;
    }

    private float[] load(int bx, int by, int key) {
        int x0 = bx * bw;
        int y0 = by * bh;
        int w = Math.min(bw, width - x0);
        int h = Math.min(bh, height - y0);
        float[] b = new float[w * h];
        reader.read(x0, y0, w, h, b);
        if (!Double.isNaN(nodata)) {
            float nd = (float) nodata;
            for (int i = 0; i < b.length; i++) {
                if (b[i] == nd) {
                    b[i] = Float.NaN;
                }
            }
        }
        pixelsDecoded += b.length;
        if (!seen.get(key)) {
            seen.set(key);
            if (listener != null) {
                listener.decoded(this, b, b.length);
            }
        }
        if (residentCount == maxBlocks) {
            evictOldest();
        }
        blocks[key] = b;
        resident[residentCount++] = key;
        return b;
    }

    private void evictOldest() {
        int oldest = 0;
        for (int i = 1; i < residentCount; i++) {
            if (lastUse[resident[i]] < lastUse[resident[oldest]]) {
                oldest = i;
            }
        }
        int key = resident[oldest];
        blocks[key] = null;
        resident[oldest] = resident[--residentCount];
    }

    /** @return the value at the pixel holding the continuous pixel coordinate */
    float valueAt(double col, double row) {
        return value((int) Math.floor(col + 0.5), (int) Math.floor(row + 0.5));
    }

    /** As {@link #valueAt(double, double)} through the caller's cursor. */
    float valueAt(Cursor cur, double col, double row) {
        return value(cur, (int) Math.floor(col + 0.5), (int) Math.floor(row + 0.5));
    }

    /** @return bilinear interpolation between the four surrounding pixel centres, NaN when one has no data */
    double bilinear(double col, double row) {
        synchronized (this) {
            return bilinear(own, col, row);
        }
    }

    /** As {@link #bilinear(double, double)} through the caller's cursor; thread-safe with a cursor per thread. */
    double bilinear(Cursor cur, double col, double row) {
        int c0 = (int) Math.floor(col);
        int r0 = (int) Math.floor(row);
        double fx = col - c0;
        double fy = row - r0;
        // on the raster's outer half-pixel rim, clamp to the edge pixels
        if (c0 < 0 && col >= -0.5) {
            c0 = 0;
            fx = 0;
        } else if (c0 == width - 1 && col <= width - 0.5) {
            c0 = width - 2;
            fx = 1;
        }
        if (r0 < 0 && row >= -0.5) {
            r0 = 0;
            fy = 0;
        } else if (r0 == height - 1 && row <= height - 0.5) {
            r0 = height - 2;
            fy = 1;
        }
        float v00 = value(cur, c0, r0);
        float v10 = value(cur, c0 + 1, r0);
        float v01 = value(cur, c0, r0 + 1);
        float v11 = value(cur, c0 + 1, r0 + 1);
        double top = v00 + (v10 - v00) * fx;
        double bottom = v01 + (v11 - v01) * fx;
        return top + (bottom - top) * fy;
    }

    /**
     * @return true when the coordinate lies between pixel centres, so bilinear interpolation has all four
     * neighbours (on the outer half-pixel rim another raster may interpolate better)
     */
    boolean containsInterior(double col, double row) {
        return col >= 0 && row >= 0 && col <= width - 1 && row <= height - 1;
    }

    /** @return true when the continuous pixel coordinate lies on the raster */
    boolean containsPixel(double col, double row) {
        return col >= -0.5 && row >= -0.5 && col < width - 0.5 && row < height - 0.5;
    }

    /**
     * Converts WGS84 positions to continuous pixel coordinates, in place.
     *
     * @param xy interleaved longitude, latitude (degrees); replaced by column, row
     * @param n  number of points
     */
    void toPixel(double[] xy, int n) {
        if (fromWgs84 != null) {
            try {
                fromWgs84.transform(xy, 0, xy, 0, n);
            } catch (TransformException e) {
                throw new DataException(name + ": a position of the area cannot be transformed to the raster's"
                        + " coordinate system (" + e.getMessage() + ")", e);
            }
        }
        for (int i = 0; i < n; i++) {
            double x = xy[2 * i];
            double y = xy[2 * i + 1];
            xy[2 * i] = c2g[0] + c2g[1] * x + c2g[2] * y;
            xy[2 * i + 1] = c2g[3] + c2g[4] * x + c2g[5] * y;
        }
    }

    /** @return the raster's footprint as a longitude/latitude box (outer pixel edges, densified), degrees */
    BBox wgs84Extent() {
        int steps = 16;
        double[] pts = new double[8 * steps];
        int k = 0;
        for (int i = 0; i < steps; i++) {
            double t = (double) i / steps;
            double[][] edge = {{-0.5 + t * width, -0.5}, {width - 0.5, -0.5 + t * height},
                    {width - 0.5 - t * width, height - 0.5}, {-0.5, height - 0.5 - t * height}};
            for (double[] p : edge) {
                pts[k++] = g2c[0] + g2c[1] * p[0] + g2c[2] * p[1];
                pts[k++] = g2c[3] + g2c[4] * p[0] + g2c[5] * p[1];
            }
        }
        if (toWgs84 != null) {
            try {
                toWgs84.transform(pts, 0, pts, 0, 4 * steps);
            } catch (TransformException e) {
                throw new DataException(name + ": its corners cannot be transformed to longitude/latitude ("
                        + e.getMessage() + ")", e);
            }
        }
        BBox b = BBox.empty();
        for (int i = 0; i < 4 * steps; i++) {
            b = b.extend(pts[2 * i + 1], pts[2 * i]);
        }
        return b;
    }

    /** @return approximate pixel size on the ground at the raster centre, metres (x, y) */
    double[] pixelSizeMetres() {
        double[] p = {width / 2.0, height / 2.0, width / 2.0 + 1, height / 2.0, width / 2.0, height / 2.0 + 1};
        for (int i = 0; i < 3; i++) {
            double x = p[2 * i];
            double y = p[2 * i + 1];
            p[2 * i] = g2c[0] + g2c[1] * x + g2c[2] * y;
            p[2 * i + 1] = g2c[3] + g2c[4] * x + g2c[5] * y;
        }
        if (toWgs84 != null) {
            try {
                toWgs84.transform(p, 0, p, 0, 3);
            } catch (TransformException e) {
                return new double[]{Double.NaN, Double.NaN};
            }
        }
        return new double[]{
                org.robustroute.graph.GeoMath.distance(p[1], p[0], p[3], p[2]),
                org.robustroute.graph.GeoMath.distance(p[1], p[0], p[5], p[4])};
    }

    /** @return pixels decoded so far (each decode of a block counts, re-reads after eviction too) */
    synchronized long pixelsDecoded() {
        return pixelsDecoded;
    }

    /** Drops every cached block (the raster stays open). */
    synchronized void clearCache() {
        for (int i = 0; i < residentCount; i++) {
            blocks[resident[i]] = null;
        }
        residentCount = 0;
        own.key = -1;
        own.block = null;
    }

    @Override
    public void close() {
        clearCache();
        reader.close();
    }

    @Override
    public String toString() {
        BBox e = wgs84Extent();
        return String.format(Locale.ROOT, "%s (%d x %d px, lon %.5f..%.5f, lat %.5f..%.5f)", name, width, height,
                e.minLon(), e.maxLon(), e.minLat(), e.maxLat());
    }
}
