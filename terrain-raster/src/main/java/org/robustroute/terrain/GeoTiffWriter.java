package org.robustroute.terrain;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.FileChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.zip.Deflater;
import org.robustroute.graph.util.AtomicFiles;

/**
 * Writes a single-band GeoTIFF (classic TIFF, little-endian) block by block, so rasters far larger than the heap
 * can be written: the pixel values come from a {@link PixelSource} one tile or strip at a time. Used for derived
 * class rasters, benchmarks and test fixtures. The file is written to a temporary name and moved into place.
 * <p>
 * Georeferencing: an EPSG code (geographic codes such as 4326 get a geographic model, all others a projected one)
 * plus the position of the upper-left corner of the upper-left pixel and the pixel size, in CRS units (degrees
 * for 4326: longitude first).
 */
public final class GeoTiffWriter {
    /** Sample type of the band. */
    public enum SampleType {
        UINT8(1, TiffInfo.SAMPLE_UINT), INT16(2, TiffInfo.SAMPLE_INT), FLOAT32(4, TiffInfo.SAMPLE_FLOAT);

        final int bytes;
        final int format;

        SampleType(int bytes, int format) {
            this.bytes = bytes;
            this.format = format;
        }
    }

    /** Supplies pixel values for a block, row-major. */
    @FunctionalInterface
    public interface PixelSource {
        /**
         * @param x0  first column
         * @param y0  first row
         * @param w   columns
         * @param h   rows
         * @param out values to fill, {@code out[(y - y0) * w + (x - x0)]}
         */
        void fill(int x0, int y0, int w, int h, double[] out);
    }

    private final int width;
    private final int height;
    private final SampleType type;
    private int epsg = 4326;
    private double west;
    private double north;
    private double pixelX = 1;
    private double pixelY = 1;
    private int tileSize;          // 0 = strips
    private int rowsPerStrip = 16;
    private boolean deflate = true;
    private int deflateLevel = 6;
    private int predictor = 1;
    private int predictorTag = -1;
    private double nodata = Double.NaN;
    private boolean georeferenced = true;

    /**
     * @param width  columns
     * @param height rows
     * @param type   sample type
     */
    public GeoTiffWriter(int width, int height, SampleType type) {
        if (width <= 0 || height <= 0) {
            throw new IllegalArgumentException("raster size must be positive: " + width + " x " + height);
        }
        this.width = width;
        this.height = height;
        this.type = type;
    }

    /**
     * @param epsgCode  EPSG code of the CRS
     * @param westX     x (easting or longitude) of the raster's left edge, CRS units
     * @param northY    y (northing or latitude) of the raster's top edge, CRS units
     * @param pixelSize pixel width and height, CRS units
     */
    public GeoTiffWriter georeference(int epsgCode, double westX, double northY, double pixelSize) {
        return georeference(epsgCode, westX, northY, pixelSize, pixelSize);
    }

    /** As {@link #georeference(int, double, double, double)} with separate pixel width and height. */
    public GeoTiffWriter georeference(int epsgCode, double westX, double northY, double pixelW, double pixelH) {
        this.epsg = epsgCode;
        this.west = westX;
        this.north = northY;
        this.pixelX = pixelW;
        this.pixelY = pixelH;
        this.georeferenced = true;
        return this;
    }

    /** Leaves out the GeoTIFF tags: the result is a plain TIFF. */
    public GeoTiffWriter withoutGeoreference() {
        this.georeferenced = false;
        return this;
    }

    /** @param size tile width and height in pixels (a multiple of 16), or 0 for strips */
    public GeoTiffWriter tiles(int size) {
        if (size < 0 || size % 16 != 0) {
            throw new IllegalArgumentException("tile size must be a multiple of 16: " + size);
        }
        this.tileSize = size;
        return this;
    }

    /** @param rows rows per strip when writing strips */
    public GeoTiffWriter rowsPerStrip(int rows) {
        this.rowsPerStrip = Math.max(1, rows);
        return this;
    }

    /** @param on true for Deflate (zlib) compression, false for none */
    public GeoTiffWriter deflate(boolean on) {
        this.deflate = on;
        return this;
    }

    /** @param level zlib level 1 (fast) .. 9 (small) */
    public GeoTiffWriter deflateLevel(int level) {
        if (level < 1 || level > 9) {
            throw new IllegalArgumentException("deflate level must be 1..9: " + level);
        }
        this.deflateLevel = level;
        return this;
    }

    /** @param p 1 none, 2 horizontal differencing (applied to the sample bits) */
    public GeoTiffWriter predictor(int p) {
        if (p != 1 && p != 2) {
            throw new IllegalArgumentException("predictor must be 1 or 2: " + p);
        }
        this.predictor = p;
        return this;
    }

    /** Writes this value into the Predictor tag without encoding the data for it (tests of refusal). */
    GeoTiffWriter predictorTagOnly(int p) {
        this.predictorTag = p;
        return this;
    }

    /** @param value the nodata value written to the GDAL_NODATA tag */
    public GeoTiffWriter nodata(double value) {
        this.nodata = value;
        return this;
    }

    /** Writes the raster from an array, row-major, {@code values[row * width + col]}. */
    public void write(Path out, double[] values) {
        if (values.length != (long) width * height) {
            throw new IllegalArgumentException("expected " + (long) width * height + " values, got "
                    + values.length);
        }
        write(out, (x0, y0, w, h, buf) -> {
            for (int y = 0; y < h; y++) {
                System.arraycopy(values, (y0 + y) * width + x0, buf, y * w, w);
            }
        });
    }

    /**
     * Writes the raster, asking the source for one block at a time, through {@link AtomicFiles}: the file is
     * replaced only once it is complete.
     *
     * @throws org.robustroute.graph.DataException naming the file when it cannot be written
     */
    public void write(Path out, PixelSource source) {
        AtomicFiles.writeChannel(out, "GeoTIFF file", ch -> writeTo(ch, source));
    }

    private void writeTo(FileChannel ch, PixelSource source) throws IOException {
        int bw = tileSize > 0 ? tileSize : width;
        int bh = tileSize > 0 ? tileSize : Math.min(rowsPerStrip, height);
        int across = (width + bw - 1) / bw;
        int down = (height + bh - 1) / bh;
        int blocks = across * down;
        long[] offsets = new long[blocks];
        long[] counts = new long[blocks];
        ByteBuffer header = ByteBuffer.allocate(8).order(ByteOrder.LITTLE_ENDIAN);
        header.put((byte) 'I').put((byte) 'I').putShort((short) 42).putInt(0);
        header.flip();
        ch.write(header, 0);
        long pos = 8;
        double[] buf = new double[bw * bh];
        ByteBuffer raw = ByteBuffer.allocate(bw * bh * type.bytes).order(ByteOrder.LITTLE_ENDIAN);
        byte[] packed = new byte[raw.capacity() + 1024];
        Deflater deflater = new Deflater(deflateLevel);
        for (int by = 0; by < down; by++) {
            for (int bx = 0; bx < across; bx++) {
                int x0 = bx * bw;
                int y0 = by * bh;
                // strips at the bottom are shorter; tiles are always full size (padding past the edge)
                int w = tileSize > 0 ? bw : width;
                int h = tileSize > 0 ? bh : Math.min(bh, height - y0);
                int fw = Math.min(w, width - x0);
                int fh = Math.min(h, height - y0);
                java.util.Arrays.fill(buf, 0, w * h, Double.isNaN(nodata) ? 0 : nodata);
                double[] part = fw == w ? buf : new double[fw * fh];
                source.fill(x0, y0, fw, fh, part);
                if (part != buf) {
                    for (int y = 0; y < fh; y++) {
                        System.arraycopy(part, y * fw, buf, y * w, fw);
                    }
                }
                raw.clear();
                encode(buf, w, h, raw);
                raw.flip();
                ByteBuffer data = raw;
                if (deflate) {
                    deflater.reset();
                    deflater.setInput(raw.array(), 0, raw.limit());
                    deflater.finish();
                    int n = 0;
                    while (!deflater.finished()) {
                        if (n == packed.length) {
                            packed = java.util.Arrays.copyOf(packed, packed.length * 2);
                        }
                        n += deflater.deflate(packed, n, packed.length - n);
                    }
                    data = ByteBuffer.wrap(packed, 0, n);
                }
                int b = by * across + bx;
                offsets[b] = pos;
                counts[b] = data.remaining();
                while (data.hasRemaining()) {
                    pos += ch.write(data, pos);
                }
            }
        }
        deflater.end();
        if (pos > 0xFFFF_FFF0L) {
            throw new IOException("raster too large for a classic TIFF (" + pos + " bytes of data)");
        }
        if ((pos & 1) == 1) {
            pos++;
        }
        long ifd = pos;
        ByteBuffer dir = directory(ifd, offsets, counts, bw, bh);
        ch.write(dir, ifd);
        ByteBuffer ptr = ByteBuffer.allocate(4).order(ByteOrder.LITTLE_ENDIAN).putInt((int) ifd);
        ptr.flip();
        ch.write(ptr, 4);
    }

    private void encode(double[] buf, int w, int h, ByteBuffer raw) {
        for (int y = 0; y < h; y++) {
            long prev = 0;
            for (int x = 0; x < w; x++) {
                double v = buf[y * w + x];
                long bits = switch (type) {
                    case UINT8 -> (long) Math.max(0, Math.min(255, Math.round(v)));
                    case INT16 -> (long) Math.max(Short.MIN_VALUE, Math.min(Short.MAX_VALUE, Math.round(v)));
                    case FLOAT32 -> Float.floatToRawIntBits((float) v);
                };
                long stored = predictor == 2 ? bits - prev : bits;
                prev = bits;
                switch (type) {
                    case UINT8 -> raw.put((byte) stored);
                    case INT16 -> raw.putShort((short) stored);
                    case FLOAT32 -> raw.putInt((int) stored);
                    default -> throw new IllegalStateException();
                }
            }
        }
    }

    /** One directory entry: either an inline value or extra bytes stored after the directory. */
    private record Entry(int tag, int type, long count, long inline, byte[] extra) {
        static Entry inline(int tag, int type, long value) {
            return new Entry(tag, type, 1, value, null);
        }
    }

    private ByteBuffer directory(long ifd, long[] offsets, long[] counts, int bw, int bh) {
        List<Entry> entries = new ArrayList<>();
        entries.add(Entry.inline(256, 4, width));
        entries.add(Entry.inline(257, 4, height));
        entries.add(Entry.inline(258, 3, type.bytes * 8L));
        entries.add(Entry.inline(259, 3, deflate ? 8 : 1));
        entries.add(Entry.inline(262, 3, 1));
        entries.add(Entry.inline(277, 3, 1));
        if (tileSize == 0) {
            entries.add(Entry.inline(278, 4, bh));
        }
        entries.add(Entry.inline(284, 3, 1));
        int p = predictorTag > 0 ? predictorTag : predictor;
        if (p != 1) {
            entries.add(Entry.inline(317, 3, p));
        }
        if (tileSize > 0) {
            entries.add(Entry.inline(322, 3, bw));
            entries.add(Entry.inline(323, 3, bh));
        }
        entries.add(Entry.inline(339, 3, type.format));
        int offTag = tileSize > 0 ? 324 : 273;
        int cntTag = tileSize > 0 ? 325 : 279;
        entries.add(offsets.length == 1 ? Entry.inline(offTag, 4, offsets[0])
                : new Entry(offTag, 4, offsets.length, 0, longsAsInts(offsets)));
        entries.add(counts.length == 1 ? Entry.inline(cntTag, 4, counts[0])
                : new Entry(cntTag, 4, counts.length, 0, longsAsInts(counts)));
        if (georeferenced) {
            entries.add(new Entry(33550, 12, 3, 0, doubles(pixelX, pixelY, 0)));
            entries.add(new Entry(33922, 12, 6, 0, doubles(0, 0, 0, west, north, 0)));
            boolean geographic = epsg == 4326 || epsg == 4258 || epsg == 4269;
            short[] keys = {1, 1, 0, 3,
                    1024, 0, 1, (short) (geographic ? 2 : 1),
                    1025, 0, 1, 1,
                    (short) (geographic ? 2048 : 3072), 0, 1, (short) epsg};
            ByteBuffer kb = ByteBuffer.allocate(keys.length * 2).order(ByteOrder.LITTLE_ENDIAN);
            for (short k : keys) {
                kb.putShort(k);
            }
            entries.add(new Entry(34735, 3, keys.length, 0, kb.array()));
        }
        if (!Double.isNaN(nodata)) {
            String text = (nodata == Math.rint(nodata) ? String.valueOf((long) nodata)
                    : String.format(Locale.ROOT, "%s", nodata)) + "\0";
            byte[] t = text.getBytes(StandardCharsets.US_ASCII);
            // always stored out of line (a padded copy) to keep the writer simple
            entries.add(new Entry(42113, 2, t.length, 0, java.util.Arrays.copyOf(t, Math.max(t.length, 5))));
        }
        entries.sort((a, b) -> Integer.compare(a.tag, b.tag));
        int dirSize = 2 + entries.size() * 12 + 4;
        int extraSize = 0;
        for (Entry e : entries) {
            if (e.extra != null) {
                extraSize += e.extra.length + (e.extra.length & 1);
            }
        }
        ByteBuffer out = ByteBuffer.allocate(dirSize + extraSize).order(ByteOrder.LITTLE_ENDIAN);
        out.putShort((short) entries.size());
        int extraWrite = dirSize;
        for (Entry e : entries) {
            out.putShort((short) e.tag).putShort((short) e.type).putInt((int) e.count);
            if (e.extra == null) {
                if (e.type == 3) {
                    out.putShort((short) e.inline).putShort((short) 0);
                } else {
                    out.putInt((int) e.inline);
                }
            } else {
                out.putInt((int) (ifd + extraWrite));
                out.put(extraWrite, e.extra);
                extraWrite += e.extra.length + (e.extra.length & 1);
            }
        }
        out.putInt(0);
        out.position(0);
        out.limit(dirSize + extraSize);
        return out;
    }

    private static byte[] doubles(double... v) {
        ByteBuffer b = ByteBuffer.allocate(v.length * 8).order(ByteOrder.LITTLE_ENDIAN);
        for (double d : v) {
            b.putDouble(d);
        }
        return b.array();
    }

    private static byte[] longsAsInts(long[] v) {
        ByteBuffer b = ByteBuffer.allocate(v.length * 4).order(ByteOrder.LITTLE_ENDIAN);
        for (long d : v) {
            b.putInt((int) d);
        }
        return b.array();
    }
}
