package org.robustroute.terrain;

import java.io.Closeable;

/** Reads rectangular windows of one raster band in its native sample values (no nodata handling). */
interface BlockReader extends Closeable {
    /** @return columns of the preferred read window (the file's tile or strip layout) */
    int blockWidth();

    /** @return rows of the preferred read window */
    int blockHeight();

    /**
     * Reads a window that lies inside the raster.
     *
     * @param out row-major values, {@code out[(row - y0) * w + (col - x0)]}
     */
    void read(int x0, int y0, int w, int h, float[] out);

    @Override
    default void close() {
    }
}
