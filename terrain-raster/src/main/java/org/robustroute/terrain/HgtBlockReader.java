package org.robustroute.terrain;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.FileChannel;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.Locale;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.zip.ZipEntry;
import java.util.zip.ZipInputStream;
import org.robustroute.graph.DataException;

/**
 * Reads an SRTM {@code .hgt} tile (or the {@code .hgt} inside a {@code .hgt.zip}): a square grid of 1201 x 1201
 * (3 arc-seconds) or 3601 x 3601 (1 arc-second) big-endian int16 heights in metres, void value -32768, rows from
 * north to south. The file name gives the south-west corner, for example {@code N49E011} = 49 N, 11 E; posts lie
 * on whole degrees, so the first row is the northern edge latitude + 1 and the first column the western edge.
 * A zipped tile is unpacked to a temporary file so that windows can be read without holding the tile in memory.
 */
final class HgtBlockReader implements BlockReader {
    /** SRTM void value. */
    static final float VOID = -32768;
    /** Bytes of a 1 arc-second tile, the largest SRTM tile. */
    private static final long LARGEST_TILE_BYTES = 3601L * 3601 * 2;
    private static final Pattern NAME = Pattern.compile("([NS])(\\d{1,2})([EW])(\\d{1,3})",
            Pattern.CASE_INSENSITIVE);

    final int size;
    final double south;
    final double west;
    private final FileChannel channel;
    private final Path temp;

    private HgtBlockReader(int size, double south, double west, FileChannel channel, Path temp) {
        this.size = size;
        this.south = south;
        this.west = west;
        this.channel = channel;
        this.temp = temp;
    }

    /**
     * @throws DataException naming the file when its name does not give a tile corner or its size is not an
     *                       SRTM tile size
     */
    static HgtBlockReader open(Path file) {
        String name = file.getFileName().toString();
        Matcher m = NAME.matcher(name);
        if (!m.find() || m.start() != 0) {
            throw new DataException(file + ": an SRTM .hgt file must be named after its south-west corner, for"
                    + " example N49E011.hgt or N49E011.hgt.zip");
        }
        double lat = Integer.parseInt(m.group(2)) * (m.group(1).equalsIgnoreCase("S") ? -1 : 1);
        double lon = Integer.parseInt(m.group(4)) * (m.group(3).equalsIgnoreCase("W") ? -1 : 1);
        if (Math.abs(lat) > 90 || Math.abs(lon) > 180) {
            throw new DataException(file + ": tile corner " + lat + ", " + lon + " in its name is not on earth");
        }
        Path data = file;
        Path temp = null;
        try {
            if (name.toLowerCase(Locale.ROOT).endsWith(".zip")) {
                temp = unzip(file);
                data = temp;
            }
            long bytes = Files.size(data);
            int size;
            if (bytes == 1201L * 1201 * 2) {
                size = 1201;
            } else if (bytes == 3601L * 3601 * 2) {
                size = 3601;
            } else {
                if (temp != null) {
                    Files.deleteIfExists(temp);
                }
                throw new DataException(file + " holds " + bytes + " bytes of heights, but an SRTM tile has "
                        + (1201L * 1201 * 2) + " (3 arc-seconds) or " + (3601L * 3601 * 2)
                        + " (1 arc-second); the file is truncated or not an SRTM tile");
            }
            return new HgtBlockReader(size, lat, lon, FileChannel.open(data, StandardOpenOption.READ), temp);
        } catch (IOException e) {
            throw new DataException("cannot read SRTM file " + file + ": " + e.getMessage(), e);
        }
    }

    private static Path unzip(Path zip) throws IOException {
        try (InputStream in = Files.newInputStream(zip); ZipInputStream z = new ZipInputStream(in)) {
            ZipEntry e;
            while ((e = z.getNextEntry()) != null) {
                if (!e.isDirectory() && e.getName().toLowerCase(Locale.ROOT).endsWith(".hgt")) {
                    Path tmp = Files.createTempFile("robustroute-srtm-", ".hgt");
                    tmp.toFile().deleteOnExit();
                    // a small damaged or hostile archive may unpack to gigabytes: stop soon after the largest
                    // tile's size, which the size check then refuses
                    long total = 0;
                    try (java.io.OutputStream out = Files.newOutputStream(tmp)) {
                        byte[] buf = new byte[1 << 16];
                        for (int r; total <= LARGEST_TILE_BYTES && (r = z.read(buf)) > 0; total += r) {
                            out.write(buf, 0, r);
                        }
                    } catch (IOException | RuntimeException ex) {
                        Files.deleteIfExists(tmp);
                        throw ex;
                    }
                    if (total > LARGEST_TILE_BYTES) {
                        Files.deleteIfExists(tmp);
                        throw new DataException(zip + ": " + e.getName() + " unpacks to more than "
                                + LARGEST_TILE_BYTES + " bytes, the size of the largest SRTM tile (1 arc-second,"
                                + " 3601 x 3601 heights); the archive is damaged or holds no SRTM tile");
                    }
                    return tmp;
                }
            }
        } catch (java.util.zip.ZipException e) {
            throw new DataException(zip + " is not a readable zip archive (" + e.getMessage()
                    + "); download the tile again");
        } catch (IllegalArgumentException e) {
            // the JDK's zip reader refuses an entry name that is not valid UTF-8 so
            throw new DataException(zip + " is not a readable zip archive (an entry name is not valid text);"
                    + " download the tile again");
        }
        throw new DataException(zip + " contains no .hgt file");
    }

    /** @return degrees between neighbouring posts */
    double step() {
        return 1.0 / (size - 1);
    }

    @Override
    public int blockWidth() {
        return size;
    }

    @Override
    public int blockHeight() {
        return 64;
    }

    @Override
    public void read(int x0, int y0, int w, int h, float[] out) {
        ByteBuffer row = ByteBuffer.allocate(w * 2).order(ByteOrder.BIG_ENDIAN);
        try {
            for (int y = 0; y < h; y++) {
                row.clear();
                long pos = ((long) (y0 + y) * size + x0) * 2;
                while (row.hasRemaining()) {
                    if (channel.read(row, pos + row.position()) < 0) {
                        throw new DataException("SRTM file ended early at row " + (y0 + y));
                    }
                }
                for (int x = 0; x < w; x++) {
                    out[y * w + x] = row.getShort(x * 2);
                }
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    @Override
    public void close() {
        try {
            channel.close();
            if (temp != null) {
                Files.deleteIfExists(temp);
            }
        } catch (IOException ignored) {
            // closing a read-only channel or removing our own temporary file; nothing to report
        }
    }
}
