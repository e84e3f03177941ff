package org.robustroute.terrain;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.FileChannel;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.Locale;
import org.robustroute.graph.DataException;
import org.robustroute.graph.InputLimits;

/**
 * The first image directory of a (Big)TIFF file, read directly from its bytes so that files the GeoTIFF library
 * would decode wrongly or fail on obscurely are refused up front with a message naming the file and the fix:
 * no georeferencing, float samples with a differencing predictor (Apache SIS 1.6 silently returns wrong
 * values for float + predictor 2 and cannot decode predictor 3), strips or tiles that lie beyond the end of the
 * file (a truncated download).
 */
final class TiffInfo {
    static final int SAMPLE_UINT = 1;
    static final int SAMPLE_INT = 2;
    static final int SAMPLE_FLOAT = 3;

    final Path file;
    final long fileSize;
    int width;
    int height;
    int bitsPerSample = 1;
    int samplesPerPixel = 1;
    int sampleFormat = SAMPLE_UINT;
    int compression = 1;
    int predictor = 1;
    boolean tiled;
    int tileWidth;
    int tileHeight;
    int rowsPerStrip;
    long[] offsets = new long[0];
    long[] byteCounts = new long[0];
    boolean hasTiepoint;
    boolean hasPixelScale;
    boolean hasTransformation;
    boolean hasGeoKeys;
    java.nio.ByteOrder order = java.nio.ByteOrder.LITTLE_ENDIAN;
    int planarConfig = 1;
    /** GDAL_NODATA tag value, NaN when absent. */
    double nodata = Double.NaN;

    private TiffInfo(Path file, long fileSize) {
        this.file = file;
        this.fileSize = fileSize;
    }

    /**
     * Reads and checks the header and first directory.
     *
     * @throws DataException naming the file when it is not a TIFF, is truncated, or has an unusable layout
     */
    static TiffInfo read(Path file) {
        try (FileChannel ch = FileChannel.open(file, StandardOpenOption.READ)) {
            TiffInfo t = new TiffInfo(file, ch.size());
            t.parse(ch);
            return t;
        } catch (IOException e) {
            throw new DataException("cannot read raster file " + file + ": " + e.getMessage(), e);
        }
    }

    /** @return true when the file starts like a classic or big TIFF */
    static boolean looksLikeTiff(byte[] head, int n) {
        if (n < 4) {
            return false;
        }
        boolean ii = head[0] == 'I' && head[1] == 'I' && (head[2] == 42 || head[2] == 43) && head[3] == 0;
        boolean mm = head[0] == 'M' && head[1] == 'M' && head[2] == 0 && (head[3] == 42 || head[3] == 43);
        return ii || mm;
    }

    private void parse(FileChannel ch) throws IOException {
        ByteBuffer head = read(ch, 0, 16, "the header");
        byte b0 = head.get(0);
        byte b1 = head.get(1);
        if (b0 == 'I' && b1 == 'I') {
            head.order(ByteOrder.LITTLE_ENDIAN);
        } else if (b0 == 'M' && b1 == 'M') {
            head.order(ByteOrder.BIG_ENDIAN);
        } else {
            throw new DataException(file + " is not a TIFF file (it does not start with II or MM); give a GeoTIFF"
                    + " raster (.tif) or an SRTM .hgt file");
        }
        ByteOrder order = head.order();
        this.order = order;
        int magic = head.getShort(2) & 0xFFFF;
        boolean big;
        long ifd;
        if (magic == 42) {
            big = false;
            ifd = head.getInt(4) & 0xFFFFFFFFL;
        } else if (magic == 43) {
            big = true;
            ifd = head.getLong(8);
        } else {
            throw new DataException(file + " is not a TIFF file (version " + magic + " instead of 42 or 43)");
        }
        if (ifd < 8 || ifd >= fileSize) {
            throw truncated("the first image directory at byte " + ifd);
        }
        ByteBuffer cnt = read(ch, ifd, big ? 8 : 2, "the image directory").order(order);
        long n = big ? cnt.getLong(0) : cnt.getShort(0) & 0xFFFF;
        int entrySize = big ? 20 : 12;
        if (n <= 0 || n > 10_000) {
            throw new DataException(file + " is corrupt: its image directory claims " + n + " entries");
        }
        ByteBuffer entries = read(ch, ifd + (big ? 8 : 2), (int) (n * entrySize), "the image directory")
                .order(order);
        for (int i = 0; i < n; i++) {
            int base = i * entrySize;
            int tag = entries.getShort(base) & 0xFFFF;
            int type = entries.getShort(base + 2) & 0xFFFF;
            long count = big ? entries.getLong(base + 4) : entries.getInt(base + 4) & 0xFFFFFFFFL;
            int valueAt = base + (big ? 12 : 8);
            checkExtent(entries, valueAt, tag, type, count, big);
            switch (tag) {
                case 256 -> width = (int) values(ch, entries, valueAt, type, count, big, order)[0];
                case 257 -> height = (int) values(ch, entries, valueAt, type, count, big, order)[0];
                case 258 -> bitsPerSample = (int) values(ch, entries, valueAt, type, count, big, order)[0];
                case 259 -> compression = (int) values(ch, entries, valueAt, type, count, big, order)[0];
                case 284 -> planarConfig = (int) values(ch, entries, valueAt, type, count, big, order)[0];
                case 277 -> samplesPerPixel = (int) values(ch, entries, valueAt, type, count, big, order)[0];
                case 278 -> rowsPerStrip = (int) Math.min(Integer.MAX_VALUE,
                        values(ch, entries, valueAt, type, count, big, order)[0]);
                case 273, 324 -> offsets = values(ch, entries, valueAt, type, count, big, order);
                case 279, 325 -> byteCounts = values(ch, entries, valueAt, type, count, big, order);
                case 317 -> predictor = (int) values(ch, entries, valueAt, type, count, big, order)[0];
                case 322 -> {
                    tiled = true;
                    tileWidth = (int) values(ch, entries, valueAt, type, count, big, order)[0];
                }
                case 323 -> tileHeight = (int) values(ch, entries, valueAt, type, count, big, order)[0];
                case 339 -> sampleFormat = (int) values(ch, entries, valueAt, type, count, big, order)[0];
                case 33550 -> hasPixelScale = true;
                case 33922 -> hasTiepoint = true;
                case 34264 -> hasTransformation = true;
                case 34735 -> hasGeoKeys = true;
                case 42113 -> nodata = parseNodata(ascii(ch, entries, valueAt, count, big, order));
                default -> {
                    // other tags are left to the GeoTIFF library
                }
            }
        }
        long next = big ? read(ch, ifd + 8 + n * entrySize, 8, "the image directory").order(order).getLong(0)
                : read(ch, ifd + 2 + n * entrySize, 4, "the image directory").order(order).getInt(0) & 0xFFFFFFFFL;
        checkFollowingDirectories(ch, next, big, order);
        check();
    }

    /**
     * The GeoTIFF library reads every tag of every image directory and allocates what a tag's count claims before
     * it reads the values: a damaged count would take gigabytes. So each entry's values must lie in the file.
     */
    private void checkExtent(ByteBuffer entries, int valueAt, int tag, int type, long count, boolean big) {
        long bytes = count * typeSize(type);
        if (count < 0 || count > 50_000_000L) {
            throw new DataException(file + " is corrupt: its directory entry for tag " + tag + " claims " + count
                    + " values");
        }
        if (bytes > (big ? 8 : 4)) {
            long off = big ? entries.getLong(valueAt) : entries.getInt(valueAt) & 0xFFFFFFFFL;
            if (off < 0 || off + bytes > fileSize) {
                throw truncated("the " + count + " values of tag " + tag + " (bytes " + off + " to " + (off + bytes)
                        + ")");
            }
        }
    }

    /** Checks the entries of the directories after the first (overviews, masks), which the library also reads. */
    private void checkFollowingDirectories(FileChannel ch, long next, boolean big, ByteOrder order)
            throws IOException {
        int entrySize = big ? 20 : 12;
        for (int d = 0; next != 0 && d < 64; d++) {
            if (next < 8 || next >= fileSize) {
                throw truncated("image directory " + (d + 2) + " at byte " + next);
            }
            ByteBuffer cnt = read(ch, next, big ? 8 : 2, "an image directory").order(order);
            long n = big ? cnt.getLong(0) : cnt.getShort(0) & 0xFFFF;
            if (n <= 0 || n > 10_000) {
                throw new DataException(file + " is corrupt: image directory " + (d + 2) + " claims " + n
                        + " entries");
            }
            long start = next + (big ? 8 : 2);
            ByteBuffer entries = read(ch, start, (int) (n * entrySize), "an image directory").order(order);
            for (int i = 0; i < n; i++) {
                int base = i * entrySize;
                long count = big ? entries.getLong(base + 4) : entries.getInt(base + 4) & 0xFFFFFFFFL;
                checkExtent(entries, base + (big ? 12 : 8), entries.getShort(base) & 0xFFFF,
                        entries.getShort(base + 2) & 0xFFFF, count, big);
            }
            next = big ? read(ch, start + n * entrySize, 8, "an image directory").order(order).getLong(0)
                    : read(ch, start + n * entrySize, 4, "an image directory").order(order).getInt(0) & 0xFFFFFFFFL;
        }
    }

    private void check() {
        if (width <= 0 || height <= 0) {
            throw new DataException(file + " is corrupt: image size " + width + " x " + height);
        }
        long side = InputLimits.RASTER_SIDE_PIXELS.value();
        if (width > side || height > side) {
            throw InputLimits.RASTER_SIDE_PIXELS.exceeded(file + " is " + width + " x " + height + " pixels");
        }
        if (offsets.length == 0 || offsets.length != byteCounts.length) {
            throw new DataException(file + " is corrupt: it lists " + offsets.length + " data blocks and "
                    + byteCounts.length + " block sizes");
        }
        for (int i = 0; i < offsets.length; i++) {
            if (offsets[i] < 0 || byteCounts[i] < 0 || offsets[i] + byteCounts[i] > fileSize) {
                throw truncated((tiled ? "tile " : "strip ") + i + " (bytes " + offsets[i] + " to "
                        + (offsets[i] + byteCounts[i]) + ")");
            }
        }
        if (!(hasTiepoint && hasPixelScale) && !hasTransformation) {
            throw new DataException(file + " has no georeferencing: it is a plain TIFF without the GeoTIFF tags"
                    + " ModelTiepoint + ModelPixelScale or ModelTransformation, so its pixels cannot be placed on"
                    + " the map. Georeference it, for example with"
                    + " `gdal_translate -a_srs EPSG:4326 -a_ullr WEST NORTH EAST SOUTH in.tif out.tif`");
        }
        if (!hasGeoKeys) {
            throw new DataException(file + " has no coordinate reference system (GeoKeyDirectory tag missing);"
                    + " assign one, for example with `gdal_translate -a_srs EPSG:4326 in.tif out.tif`");
        }
        if (sampleFormat == SAMPLE_FLOAT && predictor == 2) {
            throw new DataException(file + " stores floating-point samples with the horizontal differencing"
                    + " predictor (TIFF Predictor=2), which the GeoTIFF reader decodes to wrong heights."
                    + " Rewrite it without a predictor: `gdal_translate -co PREDICTOR=1 in.tif out.tif`");
        }
        if (predictor == 3) {
            throw new DataException(file + " uses the floating-point predictor (TIFF Predictor=3), which the"
                    + " GeoTIFF reader cannot decode. Rewrite it without a predictor:"
                    + " `gdal_translate -co PREDICTOR=1 in.tif out.tif`");
        }
        if (predictor != 1 && predictor != 2) {
            throw new DataException(file + " uses an unknown TIFF predictor " + predictor
                    + "; rewrite it with `gdal_translate -co PREDICTOR=1 in.tif out.tif`");
        }
        if (samplesPerPixel < 1) {
            throw new DataException(file + " is corrupt: " + samplesPerPixel + " samples per pixel");
        }
        long blocksNeeded = tiled
                ? (long) ceilDiv(width, Math.max(1, tileWidth)) * ceilDiv(height, Math.max(1, tileHeight))
                : ceilDiv(height, rowsPerStrip <= 0 ? height : Math.min(rowsPerStrip, height));
        if (tiled && (tileWidth <= 0 || tileHeight <= 0)) {
            throw new DataException(file + " is corrupt: tile size " + tileWidth + " x " + tileHeight);
        }
        // one decoded tile or strip is held in memory at a time: its size is checked before it is allocated
        long unitPixels = tiled ? (long) tileWidth * tileHeight
                : (long) width * (rowsPerStrip <= 0 ? height : Math.min(rowsPerStrip, height));
        long unitBytes = unitPixels * Math.max(4, Math.max(1, bitsPerSample / 8) * (long) samplesPerPixel);
        if (unitBytes > InputLimits.TIFF_BLOCK_MB.bytes()) {
            throw InputLimits.TIFF_BLOCK_MB.exceeded(file + " has " + (tiled ? "tiles of " + tileWidth + " x "
                    + tileHeight : "strips of " + width + " x " + Math.min(rowsPerStrip <= 0 ? height : rowsPerStrip,
                    height)) + " pixels, " + InputLimits.mib(unitBytes) + " decoded");
        }
        if (offsets.length < blocksNeeded) {
            throw new DataException(file + " is corrupt or truncated: it needs " + blocksNeeded
                    + (tiled ? " tiles" : " strips") + " for " + width + " x " + height + " pixels but lists "
                    + offsets.length);
        }
    }

    private static int ceilDiv(int a, int b) {
        return (a + b - 1) / b;
    }

    private DataException truncated(String what) {
        return new DataException(file + " is truncated or corrupt: " + what + " lies beyond the end of the file ("
                + fileSize + " bytes). Download or export the file again");
    }

    private ByteBuffer read(FileChannel ch, long pos, int len, String what) throws IOException {
        if (pos < 0 || pos + len > fileSize) {
            throw truncated(what + " (bytes " + pos + " to " + (pos + len) + ")");
        }
        ByteBuffer buf = ByteBuffer.allocate(len);
        while (buf.hasRemaining()) {
            int r = ch.read(buf, pos + buf.position());
            if (r < 0) {
                throw truncated(what);
            }
        }
        buf.flip();
        return buf;
    }

    private static int typeSize(int type) {
        return switch (type) {
            case 1, 2, 6, 7 -> 1;
            case 3, 8 -> 2;
            case 4, 9, 11, 13 -> 4;
            case 5, 10, 12, 16, 17, 18 -> 8;
            default -> 1;
        };
    }

    private long[] values(FileChannel ch, ByteBuffer entries, int valueAt, int type, long count, boolean big,
                          ByteOrder order) throws IOException {
        if (count <= 0 || count > 50_000_000L) {
            throw new DataException(file + " is corrupt: a directory entry claims " + count + " values");
        }
        int size = typeSize(type);
        long bytes = count * size;
        ByteBuffer src;
        int start;
        if (bytes <= (big ? 8 : 4)) {
            src = entries;
            start = valueAt;
        } else {
            long off = big ? entries.getLong(valueAt) : entries.getInt(valueAt) & 0xFFFFFFFFL;
            src = read(ch, off, (int) bytes, "a directory entry's values").order(order);
            start = 0;
        }
        long[] out = new long[(int) count];
        for (int i = 0; i < count; i++) {
            int p = start + i * size;
            out[i] = switch (type) {
                case 3 -> src.getShort(p) & 0xFFFF;
                case 8 -> src.getShort(p);
                case 4, 13 -> src.getInt(p) & 0xFFFFFFFFL;
                case 9 -> src.getInt(p);
                case 16, 17, 18 -> src.getLong(p);
                default -> src.get(p) & 0xFF;
            };
        }
        return out;
    }

    private String ascii(FileChannel ch, ByteBuffer entries, int valueAt, long count, boolean big, ByteOrder order)
            throws IOException {
        if (count <= 0 || count > 4096) {
            return "";
        }
        byte[] b = new byte[(int) count];
        if (count <= (big ? 8 : 4)) {
            for (int i = 0; i < count; i++) {
                b[i] = entries.get(valueAt + i);
            }
        } else {
            long off = big ? entries.getLong(valueAt) : entries.getInt(valueAt) & 0xFFFFFFFFL;
            read(ch, off, (int) count, "the GDAL_NODATA tag").get(b);
        }
        return new String(b, java.nio.charset.StandardCharsets.US_ASCII).replace("\0", "").trim();
    }

    private double parseNodata(String text) {
        if (text.isEmpty()) {
            return Double.NaN;
        }
        try {
            return Double.parseDouble(text);
        } catch (NumberFormatException e) {
            // an unreadable optional tag is a warning, not a refusal: reading goes on without nodata
            java.util.logging.Logger.getLogger(TiffInfo.class.getName()).warning(
                    file + ": GDAL_NODATA value '" + text + "' is not a number; ignored");
            return Double.NaN;
        }
    }

    /** @return a short description of the sample type, for messages */
    String sampleType() {
        String kind = switch (sampleFormat) {
            case SAMPLE_INT -> "int";
            case SAMPLE_FLOAT -> "float";
            default -> "uint";
        };
        return kind + bitsPerSample;
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT, "%s %dx%d %s %s", file.getFileName(), width, height, sampleType(),
                tiled ? "tiles " + tileWidth + "x" + tileHeight : "strips of " + rowsPerStrip);
    }
}
