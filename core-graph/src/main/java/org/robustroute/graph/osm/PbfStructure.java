package org.robustroute.graph.osm;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import org.robustroute.graph.DataException;
import org.robustroute.graph.InputLimits;
import org.robustroute.graph.util.LongList;

/**
 * Walks the block frame of a PBF file (4-byte length, BlobHeader, blob) without decoding the blocks, so that a
 * file cut short is refused: osmosis stops quietly at a short final block and would yield a partial network. It
 * also reads each blob's claimed decompressed size ({@code raw_size}), which osmosis allocates as one array
 * before inflating: a damaged or hostile small file could otherwise claim gigabytes.
 */
final class PbfStructure {
    /** Largest BlobHeader the PBF specification allows, bytes. */
    private static final int MAX_HEADER_BYTES = 64 * 1024;
    /** Largest blob the PBF specification allows, bytes. */
    private static final int MAX_BLOB_BYTES = 32 * 1024 * 1024;
    private static final String AGAIN = "download or export it again";
    /** A blob without a (readable) raw_size field. */
    private static final long NO_SIZE = Long.MIN_VALUE;

    private PbfStructure() {
    }

    /**
     * @param file a file whose first bytes look like PBF
     * @return the byte offset of each block's frame, in file order
     * @throws DataException when a block is cut short or its frame is damaged
     */
    static long[] check(Path file) {
        LongList starts = new LongList();
        try (FileChannel ch = FileChannel.open(file, StandardOpenOption.READ)) {
            long size = ch.size();
            long pos = 0;
            int block = 0;
            ByteBuffer len = ByteBuffer.allocate(4);
            while (pos < size) {
                if (size - pos < 4) {
                    throw truncated(file, block, pos, size);
                }
                len.clear();
                readFully(ch, len, pos);
                int headerLen = len.getInt(0);
                if (headerLen <= 0 || headerLen > MAX_HEADER_BYTES) {
                    throw damaged(file, block, pos, "its header length " + headerLen + " is impossible");
                }
                if (pos + 4 + headerLen > size) {
                    throw truncated(file, block, pos, size);
                }
                ByteBuffer header = ByteBuffer.allocate(headerLen);
                readFully(ch, header, pos + 4);
                long dataSize = dataSize(header.array());
                if (dataSize < 0 || dataSize > MAX_BLOB_BYTES) {
                    throw damaged(file, block, pos, "its header gives no valid data size");
                }
                if (pos + 4 + headerLen + dataSize > size) {
                    throw truncated(file, block, pos, size);
                }
                checkRawSize(file, block, pos, rawSize(ch, pos + 4 + headerLen, dataSize));
                starts.add(pos);
                pos += 4 + headerLen + dataSize;
                block++;
            }
            return starts.toArray();
        } catch (IOException e) {
            throw new DataException("cannot read OSM file " + file + ": " + e.getMessage(), e);
        }
    }

    private static void checkRawSize(Path file, int block, long start, long rawSize) {
        if (rawSize == NO_SIZE) {
            return;
        }
        if (rawSize < 0) {
            throw damaged(file, block, start, "its blob claims a negative decompressed size (" + rawSize + " bytes)");
        }
        if (rawSize > InputLimits.PBF_BLOB_MB.bytes()) {
            throw InputLimits.PBF_BLOB_MB.exceeded("OSM file " + file + ": PBF block " + block + " at byte " + start
                    + " claims " + InputLimits.mib(rawSize) + " once decompressed");
        }
    }

    /**
     * Reads field 2 (raw_size, an int32) of the Blob message of {@code length} bytes at {@code start}, skipping the
     * data fields without reading them.
     *
     * @return the claimed size in bytes as osmosis' protobuf decoder sees it (an int32, so possibly negative), or
     *     {@link #NO_SIZE} when the blob gives none or its message is malformed (osmosis then refuses the block)
     */
    private static long rawSize(FileChannel ch, long start, long length) throws IOException {
        long end = start + length;
        long[] at = {start};
        long rawSize = NO_SIZE;
        while (at[0] < end) {
            long tag = varint(ch, at, end);
            if (at[0] < 0) {
                return NO_SIZE;
            }
            int wire = (int) (tag & 7);
            if (wire == 0) {
                long v = varint(ch, at, end);
                if (at[0] < 0) {
                    return NO_SIZE;
                }
                if (tag >>> 3 == 2) {
                    rawSize = (int) v;
                }
            } else if (wire == 2) {
                long n = varint(ch, at, end);
                if (at[0] < 0 || n < 0 || n > end - at[0]) {
                    return NO_SIZE;
                }
                at[0] += n;
            } else {
                return NO_SIZE;
            }
        }
        return rawSize;
    }

    /**
     * @return the varint at {@code at[0]}, which is advanced past it, or set to -1 when the varint runs past
     *     {@code end} or is longer than 10 bytes
     */
    private static long varint(FileChannel ch, long[] at, long end) throws IOException {
        ByteBuffer b = ByteBuffer.allocate((int) Math.min(10, end - at[0]));
        readFully(ch, b, at[0]);
        long v = 0;
        for (int i = 0; i < b.capacity(); i++) {
            int x = b.get(i) & 0xFF;
            v |= (long) (x & 0x7F) << (7 * i);
            if ((x & 0x80) == 0) {
                at[0] += i + 1;
                return v;
            }
        }
        at[0] = -1;
        return 0;
    }

    private static void readFully(FileChannel ch, ByteBuffer b, long pos) throws IOException {
        while (b.hasRemaining()) {
            if (ch.read(b, pos + b.position()) < 0) {
                throw new IOException("unexpected end of file");
            }
        }
    }

    /** @return field 3 (datasize) of a BlobHeader message, or -1 when the message is malformed */
    static long dataSize(byte[] h) {
        int[] at = {0};
        long dataSize = -1;
        while (at[0] < h.length) {
            long tag = varint(h, at);
            if (tag < 0) {
                return -1;
            }
            int field = (int) (tag >>> 3);
            int wire = (int) (tag & 7);
            if (wire == 0) {
                long v = varint(h, at);
                if (v < 0) {
                    return -1;
                }
                if (field == 3) {
                    dataSize = v;
                }
            } else if (wire == 2) {
                long n = varint(h, at);
                if (n < 0 || at[0] + n > h.length) {
                    return -1;
                }
                at[0] += (int) n;
            } else {
                return -1;
            }
        }
        return dataSize;
    }

    private static long varint(byte[] h, int[] at) {
        long v = 0;
        for (int shift = 0; shift < 64; shift += 7) {
            if (at[0] >= h.length) {
                return -1;
            }
            int b = h[at[0]++] & 0xFF;
            v |= (long) (b & 0x7F) << shift;
            if ((b & 0x80) == 0) {
                return v;
            }
        }
        return -1;
    }

    private static DataException truncated(Path file, int block, long start, long size) {
        return new DataException("OSM file " + file + " is cut short: PBF block " + block + " starting at byte "
                + start + " runs past the end of the file (" + size + " bytes); " + AGAIN + ".");
    }

    private static DataException damaged(Path file, int block, long start, String why) {
        return new DataException("OSM file " + file + " is damaged: PBF block " + block + " at byte " + start
                + ": " + why + "; " + AGAIN + ".");
    }
}
