package org.robustroute.terrain;

/** Serves windows of a byte grid held in memory (a class grid derived from OSM). */
final class ArrayBlockReader implements BlockReader {
    private final byte[] values;
    private final int width;

    ArrayBlockReader(byte[] values, int width) {
        this.values = values;
        this.width = width;
    }

    @Override
    public int blockWidth() {
        return Math.min(width, 256);
    }

    @Override
    public int blockHeight() {
        return 256;
    }

    @Override
    public void read(int x0, int y0, int w, int h, float[] out) {
        for (int y = 0; y < h; y++) {
            int base = (y0 + y) * width + x0;
            for (int x = 0; x < w; x++) {
                out[y * w + x] = values[base + x] & 0xFF;
            }
        }
    }
}
