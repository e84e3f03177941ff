package org.robustroute.graph;

import com.code_intelligence.jazzer.junit.DictionaryEntries;
import com.code_intelligence.jazzer.junit.FuzzTest;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.util.zip.CRC32;
import org.junit.jupiter.api.Timeout;
import org.robustroute.graph.fuzz.FuzzChecks;

/**
 * Coverage-guided fuzzing of the graph file reader: any input gives a routable graph or a one-line refusal. Random
 * bytes almost never pass the header and section checksums, which would leave everything behind them untested;
 * so two of three inputs (by length) get their checksums, and one of those also its length field, recomputed
 * before reading, as a writer that produced consistent but wrong content would. {@code mvn test -Pfuzz
 * -Dfuzz.test=GraphFileFuzzTest} fuzzes.
 */
class GraphFileFuzzTest {
    /** Bytes of magic, format version, file length and header length at the start of every graph file. */
    private static final int FIXED_PREFIX = 24;

    @FuzzTest
    @Timeout(30)
    @DictionaryEntries({"RRGRAPH1", "\u0001\u0000\u0000\u0000", "nodeLat", "firstEdge", "edgeSource", "geomStart",
        "nameOffsets", "nameBytes", "inEdges", "edgeRule", "ruleStart", "ruleType", "turnNode", "turnBase",
        "landmarkNodes", "\u00ff\u00ff\u00ff\u00ff"})
    void graphFileGivesARoutableGraphOrARefusal(byte[] data) {
        byte[] b = switch (data.length % 3) {
            case 1 -> withValidChecksums(data, false);
            case 2 -> withValidChecksums(data, true);
            default -> data;
        };
        try {
            FuzzChecks.assertSaneGraph(GraphFile.read(FuzzChecks.file("fuzz.rrg", b)));
        } catch (DataException e) {
            FuzzChecks.assertRefusal(e);
        }
    }

    /** Recomputes what the layout lets it find: the file length field, the header CRC, each section's CRC. */
    static byte[] withValidChecksums(byte[] data, boolean fixLength) {
        byte[] b = data.clone();
        if (b.length < FIXED_PREFIX) {
            return b;
        }
        ByteBuffer bb = ByteBuffer.wrap(b).order(ByteOrder.LITTLE_ENDIAN);
        if (fixLength) {
            bb.putLong(12, b.length);
        }
        int headerLength = bb.getInt(20);
        if (headerLength < FIXED_PREFIX || headerLength > b.length - 4) {
            return b;
        }
        bb.putInt(headerLength, crc(b, 0, headerLength));
        long pos = headerLength + 4L;
        while (pos < b.length) {
            int nameLength = b[(int) pos] & 0xFF;
            long dataStart = pos + 1 + nameLength + 1 + 8;
            if (dataStart > b.length) {
                break;
            }
            int size = switch (b[(int) (pos + 1 + nameLength)]) {
                case 'B' -> 1;
                case 'I', 'F' -> 4;
                case 'J', 'D' -> 8;
                default -> 0;
            };
            long count = bb.getLong((int) (pos + 2 + nameLength));
            if (size == 0 || count < 0 || count > b.length || dataStart + count * size + 4 > b.length) {
                break;
            }
            int end = (int) (dataStart + count * size);
            bb.putInt(end, crc(b, (int) dataStart, end));
            pos = end + 4L;
        }
        return b;
    }

    private static int crc(byte[] b, int from, int to) {
        CRC32 c = new CRC32();
        c.update(b, from, to - from);
        return (int) c.getValue();
    }
}
