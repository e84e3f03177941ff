package org.robustroute.terrain;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.zip.DataFormatException;
import java.util.zip.Inflater;
import org.robustroute.graph.DataException;

/**
 * Decodes the common GeoTIFF layouts directly: one band, uncompressed or Deflate, no predictor or (for integer
 * samples) horizontal differencing, 8/16/32-bit integers or 32-bit floats, tiles or strips. Apache SIS still
 * reads the georeferencing; this only replaces its pixel decoding for these layouts, which measured about
 * 4-5 Mpx/s through {@code GridCoverageResource.read} against several times that here. Everything else (LZW,
 * PackBits, several bands, BigTIFF offsets beyond 2^31 per block) stays with {@link SisBlockReader}.
 */
final class DirectTiffBlockReader implements BlockReader {
    private final TiffInfo info;
    private final FileChannel channel;
    private final int bytesPer;
    private final int blockW;
    private final int blockH;
    private final int unitW;        // tile width, or image width for strips
    private final int unitH;        // tile height, or rows per strip
    private final int unitsAcross;
    private final Inflater inflater = new Inflater();
    private byte[] packed = new byte[0];
    private final byte[] raw;
    private final float[] unit;

    private DirectTiffBlockReader(TiffInfo info, FileChannel channel) {
        this.info = info;
        this.channel = channel;
        this.bytesPer = info.bitsPerSample / 8;
        if (info.tiled) {
            unitW = info.tileWidth;
            unitH = info.tileHeight;
        } else {
            unitW = info.width;
            unitH = info.rowsPerStrip <= 0 ? info.height : Math.min(info.rowsPerStrip, info.height);
        }
        unitsAcross = (info.width + unitW - 1) / unitW;
        this.raw = new byte[unitW * unitH * bytesPer];
        this.unit = new float[unitW * unitH];
        if (info.tiled) {
            blockW = unitW;
            blockH = unitH;
        } else {
            // bands of whole strips of about a quarter megapixel
            int wanted = Math.max(1, (1 << 18) / info.width);
            blockW = info.width;
            blockH = Math.max(unitH, wanted / unitH * unitH);
        }
    }

    /** @return true when this reader decodes the file's layout */
    static boolean supports(TiffInfo t) {
        boolean compression = t.compression == 1 || t.compression == 8 || t.compression == 32946;
        boolean type = switch (t.sampleFormat) {
            case TiffInfo.SAMPLE_FLOAT -> t.bitsPerSample == 32 && t.predictor == 1;
            case TiffInfo.SAMPLE_UINT, TiffInfo.SAMPLE_INT ->
                    t.bitsPerSample == 8 || t.bitsPerSample == 16 || t.bitsPerSample == 32;
            default -> false;
        };
        long maxUnit = (long) (t.tiled ? t.tileWidth : t.width) * (t.tiled ? t.tileHeight
                : Math.max(1, Math.min(t.rowsPerStrip <= 0 ? t.height : t.rowsPerStrip, t.height)));
        boolean sizes = maxUnit * (t.bitsPerSample / 8) < (1 << 28);
        for (long c : t.byteCounts) {
            sizes &= c < Integer.MAX_VALUE;
        }
        return compression && type && sizes && t.samplesPerPixel == 1 && (t.predictor == 1 || t.predictor == 2);
    }

    static DirectTiffBlockReader open(Path file, TiffInfo info) {
        try {
            return new DirectTiffBlockReader(info, FileChannel.open(file, StandardOpenOption.READ));
        } catch (IOException e) {
            throw new DataException("cannot read raster file " + file + ": " + e.getMessage(), e);
        }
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
        int ux0 = x0 / unitW;
        int ux1 = (x0 + w - 1) / unitW;
        int uy0 = y0 / unitH;
        int uy1 = (y0 + h - 1) / unitH;
        for (int uy = uy0; uy <= uy1; uy++) {
            for (int ux = ux0; ux <= ux1; ux++) {
                int rows = decode(uy * unitsAcross + ux, uy);
                int ox = ux * unitW;
                int oy = uy * unitH;
                int cx0 = Math.max(x0, ox);
                int cx1 = Math.min(x0 + w, Math.min(ox + unitW, info.width));
                int cy0 = Math.max(y0, oy);
                int cy1 = Math.min(y0 + h, oy + rows);
                for (int y = cy0; y < cy1; y++) {
                    System.arraycopy(unit, (y - oy) * unitW + (cx0 - ox), out, (y - y0) * w + (cx0 - x0), cx1 - cx0);
                }
            }
        }
    }

    /** Decodes one tile or strip into {@link #unit}; returns its number of rows. */
    private int decode(int index, int unitRow) {
        int rows = info.tiled ? unitH : Math.min(unitH, info.height - unitRow * unitH);
        int need = unitW * rows * bytesPer;
        long off = info.offsets[index];
        int len = (int) info.byteCounts[index];
        try {
            if (info.compression == 1) {
                if (len < need) {
                    throw corrupt(index, "holds " + len + " bytes instead of " + need);
                }
                readFully(off, raw, need);
            } else {
                if (packed.length < len) {
                    packed = new byte[len];
                }
                readFully(off, packed, len);
                inflater.reset();
                inflater.setInput(packed, 0, len);
                int n = 0;
                while (n < need) {
                    int r = inflater.inflate(raw, n, need - n);
                    if (r == 0) {
                        throw corrupt(index, "decompresses to " + n + " bytes instead of " + need);
                    }
                    n += r;
                }
            }
        } catch (DataFormatException e) {
            throw corrupt(index, "is not valid Deflate data (" + e.getMessage() + ")");
        } catch (IOException e) {
            throw new DataException(info.file + ": cannot read " + (info.tiled ? "tile " : "strip ") + index + ": "
                    + e.getMessage(), e);
        }
        ByteBuffer b = ByteBuffer.wrap(raw, 0, need).order(info.order);
        boolean signed = info.sampleFormat == TiffInfo.SAMPLE_INT;
        boolean diff = info.predictor == 2;
        for (int y = 0; y < rows; y++) {
            int base = y * unitW;
            long prev = 0;
            for (int x = 0; x < unitW; x++) {
                int p = (base + x) * bytesPer;
                float v;
                if (info.sampleFormat == TiffInfo.SAMPLE_FLOAT) {
                    v = b.getFloat(p);
                } else {
                    long s = switch (bytesPer) {
                        case 1 -> b.get(p) & 0xFFL;
                        case 2 -> b.getShort(p) & 0xFFFFL;
                        default -> b.getInt(p) & 0xFFFFFFFFL;
                    };
                    if (diff) {
                        s = (s + prev) & (bytesPer == 4 ? 0xFFFFFFFFL : (1L << (8 * bytesPer)) - 1);
                        prev = s;
                    }
                    if (signed) {
                        int shift = 64 - 8 * bytesPer;
                        s = (s << shift) >> shift;
                    }
                    v = s;
                }
                unit[base + x] = v;
            }
        }
        return rows;
    }

    private DataException corrupt(int index, String what) {
        return new DataException(info.file + " is corrupt: " + (info.tiled ? "tile " : "strip ") + index + " " + what
                + ". Download or export the file again");
    }

    private void readFully(long pos, byte[] dst, int len) throws IOException {
        ByteBuffer bb = ByteBuffer.wrap(dst, 0, len);
        while (bb.hasRemaining()) {
            if (channel.read(bb, pos + bb.position()) < 0) {
                throw new IOException("unexpected end of file");
            }
        }
    }

    @Override
    public void close() {
        inflater.end();
        try {
            channel.close();
        } catch (IOException ignored) {
            // read-only channel
        }
    }
}
