package org.robustroute.graph.util;

import java.io.BufferedOutputStream;
import java.io.FilterOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.channels.Channels;
import java.nio.channels.FileChannel;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.StandardOpenOption;
import java.nio.file.attribute.PosixFilePermission;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.Set;
import org.robustroute.graph.DataException;

/**
 * Writes a file through a temporary file in the same directory that is forced to disk and then moved into place
 * atomically, so readers never see a half-written file and a failed or cancelled write leaves the old file as it
 * was and no temporary file behind. Every output file of RobustRoute is written through here.
 * <p>
 * Around that: a symbolic link is kept and the file it names replaced; a device or FIFO is written to directly;
 * an exclusive lock ({@code .NAME.lock}, see {@link OutputLock}) tells a second concurrent writer of the same output
 * that it is busy; and temporary files an interrupted (killed) write of the same output left behind are removed.
 */
public final class AtomicFiles {
    private static final int BUFFER_BYTES = 1 << 16;

    /** Writes the content to the stream; closing the stream is allowed and only flushes. */
    @FunctionalInterface
    public interface StreamBody {
        void write(OutputStream out) throws IOException;
    }

    /** Writes the content to the channel, which is positioned at the start of an empty file. */
    @FunctionalInterface
    public interface ChannelBody {
        void write(FileChannel channel) throws IOException;
    }

    private AtomicFiles() {
    }

    /**
     * Writes the file through a buffered stream.
     *
     * @param what what the file is, for messages, for example "GeoJSON file"
     * @throws DataException naming the file when it cannot be written; nothing is left behind then
     */
    public static void write(Path target, String what, StreamBody body) {
        writeChannel(target, what, ch -> {
            OutputStream out = new BufferedOutputStream(Channels.newOutputStream(ch), BUFFER_BYTES);
            // writers such as Jackson's close the stream they are given; the channel must stay open for force
            body.write(new FilterOutputStream(out) {
                @Override
                public void write(byte[] b, int off, int len) throws IOException {
                    out.write(b, off, len);
                }

                @Override
                public void close() throws IOException {
                    flush();
                }
            });
            out.flush();
        });
    }

    /**
     * Writes the file through its channel (for direct buffers and large arrays).
     *
     * @param what what the file is, for messages, for example "graph file"
     * @throws DataException naming the file when it cannot be written; nothing is left behind then. Runtime
     *                       exceptions of the body (a cancellation) pass through, also leaving nothing behind
     */
    public static void writeChannel(Path target, String what, ChannelBody body) {
        Path abs = OutputPaths.resolve(target, what);
        if (OutputPaths.isSpecial(abs)) {
            writeDirectly(target, abs, what, body);
            return;
        }
        Path dir = abs.getParent();
        if (dir == null || !Files.isDirectory(dir)) {
            throw new DataException(what + " " + target + ": cannot write it, directory " + dir
                    + " does not exist; create it first or choose another output path");
        }
        if (Files.isDirectory(abs)) {
            throw new DataException(what + " " + target + ": cannot write it, a directory of that name exists");
        }
        try (OutputLock lock = OutputLock.acquire(abs, what)) {
            OutputPaths.removeStaleTemporaries(abs);
            writeThroughTemporary(target, abs, what, body);
        }
    }

    /** The write proper: a temporary file beside the (resolved) target, forced, then moved over it. */
    private static void writeThroughTemporary(Path target, Path abs, String what, ChannelBody body) {
        Path dir = abs.getParent();
        Path tmp;
        try {
            tmp = Files.createTempFile(dir, "." + abs.getFileName() + ".", ".tmp");
        } catch (IOException e) {
            throw new DataException(what + " " + target + ": cannot create a temporary file in " + dir + ": "
                    + e.getMessage(), e);
        }
        shareLikeTarget(tmp, abs);
        boolean moved = false;
        try {
            try (FileChannel ch = FileChannel.open(tmp, StandardOpenOption.WRITE,
                    StandardOpenOption.TRUNCATE_EXISTING)) {
                body.write(ch);
                ch.force(true);
            }
            try {
                Files.move(tmp, abs, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
            } catch (AtomicMoveNotSupportedException e) {
                Files.move(tmp, abs, StandardCopyOption.REPLACE_EXISTING);
            }
            moved = true;
        } catch (IOException e) {
            throw new DataException(what + " " + target + ": cannot write it: " + reason(e), e);
        } finally {
            if (!moved) {
                try {
                    Files.deleteIfExists(tmp);
                } catch (IOException ignored) {
                    // the original failure is what the user needs to see
                }
            }
        }
    }

    /**
     * A device or FIFO ({@code /dev/stdout}, a named pipe) is written to as it is: replacing it by a regular file
     * would break it, and there is no half-written file to protect.
     */
    private static void writeDirectly(Path target, Path abs, String what, ChannelBody body) {
        try (FileChannel ch = FileChannel.open(abs, StandardOpenOption.WRITE)) {
            body.write(ch);
        } catch (IOException e) {
            throw new DataException(what + " " + target + ": cannot write to it: " + reason(e), e);
        }
    }

    /** @return the operating system's reason without the exception class, for example "No space left on device" */
    private static String reason(IOException e) {
        return e.getMessage() != null ? e.getMessage() : e.getClass().getSimpleName();
    }

    /**
     * Temporary files are created readable by the owner only; give the new file the permissions of the file it
     * replaces, or rw-r--r-- like an ordinary new file, so other users can still read it.
     */
    private static void shareLikeTarget(Path tmp, Path target) {
        try {
            Set<PosixFilePermission> perms = Files.exists(target)
                    ? Files.getPosixFilePermissions(target)
                    : PosixFilePermissions.fromString("rw-r--r--");
            Files.setPosixFilePermissions(tmp, perms);
        } catch (UnsupportedOperationException | IOException e) {
            // not a POSIX file system (Windows): the default permissions are fine there
        }
    }
}
