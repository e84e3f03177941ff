package org.robustroute.app.export;

import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.channels.Channels;
import java.nio.channels.FileChannel;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.StandardOpenOption;
import org.robustroute.graph.DataException;

/**
 * Writes a file through a temporary file in the same directory that is forced to disk and then moved into place
 * atomically, so readers never see a half-written file and a failed write leaves the old file as it was.
 */
public final class AtomicFileWriter {
    private static final int BUFFER_BYTES = 1 << 16;

    /** Writes the content to the stream; closing it is allowed and only flushes. */
    public interface Body {
        void write(OutputStream out) throws IOException;
    }

    private AtomicFileWriter() {
    }

    /**
     * @param what what the file is, for messages, for example "GeoJSON file"
     * @throws DataException naming the file when it cannot be written; nothing is left behind then
     */
    public static void write(Path target, String what, Body body) {
        Path abs = target.toAbsolutePath();
        Path dir = abs.getParent();
        if (dir == null || !Files.isDirectory(dir)) {
            throw new DataException(what + " " + target + ": cannot write it, directory " + dir
                    + " does not exist; create it first or choose another output path");
        }
        if (Files.isDirectory(abs)) {
            throw new DataException(what + " " + target + ": cannot write it, a directory of that name exists");
        }
        Path tmp;
        try {
            tmp = Files.createTempFile(dir, "." + abs.getFileName() + ".", ".tmp");
        } catch (IOException e) {
            throw new DataException(what + " " + target + ": cannot create a temporary file in " + dir + ": " + e, e);
        }
        shareLikeTarget(tmp, abs);
        boolean moved = false;
        try {
            try (FileChannel ch = FileChannel.open(tmp, StandardOpenOption.WRITE,
                    StandardOpenOption.TRUNCATE_EXISTING)) {
                OutputStream out = new BufferedOutputStream(Channels.newOutputStream(ch), BUFFER_BYTES);
                // writers such as Jackson's close the stream they are given; the channel must stay open for force
                body.write(new java.io.FilterOutputStream(out) {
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
                ch.force(true);
            }
            try {
                Files.move(tmp, abs, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
            } catch (AtomicMoveNotSupportedException e) {
                Files.move(tmp, abs, StandardCopyOption.REPLACE_EXISTING);
            }
            moved = true;
        } catch (IOException e) {
            throw new DataException(what + " " + target + ": cannot write it: " + e, e);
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
     * Temporary files are created readable by the owner only; give the new file the permissions of the file it
     * replaces, or rw-r--r-- like an ordinary new file, so other users can still read it.
     */
    private static void shareLikeTarget(Path tmp, Path target) {
        try {
            java.util.Set<java.nio.file.attribute.PosixFilePermission> perms = Files.exists(target)
                    ? Files.getPosixFilePermissions(target)
                    : java.nio.file.attribute.PosixFilePermissions.fromString("rw-r--r--");
            Files.setPosixFilePermissions(tmp, perms);
        } catch (UnsupportedOperationException | IOException e) {
            // not a POSIX file system (Windows): the default permissions are fine there
        }
    }
}
