package org.robustroute.graph.util;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.channels.FileLock;
import java.nio.channels.OverlappingFileLockException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.Arrays;
import org.robustroute.graph.DataException;

/**
 * An exclusive lock on an output file, held while it is written: the hidden file {@code .NAME.lock} beside it,
 * locked by the operating system (so a writer killed with {@code kill -9} leaves no lock that blocks the next
 * one) and removed when the write ends. A second writer of the same output, in this or another process, is told
 * so instead of the last writer winning silently.
 */
final class OutputLock implements AutoCloseable {
    private static final int ATTEMPTS = 20;

    private final Path file;
    private final FileChannel channel;
    private final FileLock lock;

    private OutputLock(Path file, FileChannel channel, FileLock lock) {
        this.file = file;
        this.channel = channel;
        this.lock = lock;
    }

    /** @return the lock file of an output: {@code .NAME.lock} in its directory */
    static Path lockFile(Path target) {
        return target.resolveSibling("." + target.getFileName() + ".lock");
    }

    /**
     * @param target the output (its real path, links resolved)
     * @param what   what the output is, for messages
     * @throws DataException when another writer holds the lock
     */
    static OutputLock acquire(Path target, String what) {
        Path file = lockFile(target);
        byte[] token = (ProcessHandle.current().pid() + " " + System.nanoTime() + "\n")
                .getBytes(StandardCharsets.US_ASCII);
        for (int attempt = 0; attempt < ATTEMPTS; attempt++) {
            FileChannel ch = null;
            try {
                ch = FileChannel.open(file, StandardOpenOption.CREATE, StandardOpenOption.READ,
                        StandardOpenOption.WRITE);
                FileLock lock;
                try {
                    lock = ch.tryLock();
                } catch (OverlappingFileLockException e) {
                    lock = null; // held by another writer in this JVM
                }
                if (lock == null) {
                    ch.close();
                    throw busy(target, what, file);
                }
                // the previous holder removes the file before it lets go; if it did so after this open, the lock
                // is on a removed file: the token written through the channel does not show under the name then
                ch.truncate(0);
                ch.write(ByteBuffer.wrap(token), 0);
                if (Arrays.equals(readOrEmpty(file), token)) {
                    return new OutputLock(file, ch, lock);
                }
                ch.close();
            } catch (IOException e) {
                closeQuietly(ch);
                throw new DataException(what + " " + target + ": cannot create its lock file " + file + " ("
                        + e.getMessage() + "); check that the directory is writable", e);
            }
        }
        throw busy(target, what, file);
    }

    private static DataException busy(Path target, String what, Path file) {
        return new DataException(what + " " + target + " is being written by another RobustRoute command right now"
                + " (it holds " + file + "); wait for it to finish or choose another output path");
    }

    private static byte[] readOrEmpty(Path file) throws IOException {
        try {
            return Files.readAllBytes(file);
        } catch (NoSuchFileException e) {
            return new byte[0];
        }
    }

    private static void closeQuietly(FileChannel ch) {
        if (ch != null) {
            try {
                ch.close();
            } catch (IOException ignored) {
                // already failing
            }
        }
    }

    /** Removes the lock file, then lets go of the lock. */
    @Override
    public void close() {
        try {
            Files.deleteIfExists(file);
        } catch (IOException ignored) {
            // a leftover lock file is harmless: the next writer locks and removes it
        }
        try {
            lock.release();
        } catch (IOException ignored) {
            // closing the channel releases it as well
        }
        closeQuietly(channel);
    }
}
