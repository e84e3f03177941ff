package org.robustroute.graph;

import java.nio.ByteOrder;
import java.nio.IntBuffer;
import java.nio.MappedByteBuffer;
import java.util.concurrent.Future;
import java.util.concurrent.FutureTask;
import java.util.function.Function;
import java.util.zip.CRC32;

/**
 * A graph file section of ints mapped into memory instead of read: loading then touches none of its pages, and a
 * search reads only those it looks at. Its checksum and value range are checked on a background thread
 * ({@link #verify}); whoever uses the values waits for that check first.
 *
 * @param bytes       the section's elements, little-endian
 * @param expectedCrc the CRC32 the file gives for them
 */
record MappedInts(MappedByteBuffer bytes, int expectedCrc) {
    /** @return the elements as ints, from position 0 */
    IntBuffer ints() {
        return bytes.duplicate().order(ByteOrder.LITTLE_ENDIAN).asIntBuffer();
    }

    /**
     * Starts checking the section on a daemon thread: the CRC32 of its bytes, and that no value is negative.
     *
     * @param damaged makes the refusal for a message (file named, "rebuild it" added)
     * @return the check; it fails with that refusal
     */
    Future<?> verify(String section, Function<String, DataException> damaged) {
        FutureTask<Void> task = new FutureTask<>(() -> {
            CRC32 crc = new CRC32();
            crc.update(bytes.duplicate());
            if ((int) crc.getValue() != expectedCrc) {
                throw damaged.apply("section '" + section + "' fails its checksum");
            }
            IntBuffer v = ints();
            for (int i = 0, n = v.capacity(); i < n; i++) {
                if (v.get(i) < 0) {
                    throw damaged.apply("section '" + section + "' holds " + v.get(i) + " at index " + i
                            + ", not a distance");
                }
            }
            return null;
        });
        Thread t = new Thread(task, "graph-file-check");
        t.setDaemon(true);
        t.start();
        return task;
    }
}
