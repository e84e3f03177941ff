package org.robustroute.app.report;

import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import org.robustroute.graph.DataException;

/**
 * Writes a report file through a temporary file in the target's directory, moved into place when complete, so a
 * failure never leaves a half-written report.
 */
final class ReportFiles {
    /** Writes the content to the stream; the stream is closed by the caller. */
    interface Body {
        void write(OutputStream out) throws IOException;
    }

    private ReportFiles() {
    }

    /**
     * @param what what the file is, for messages, for example "simulation report"
     * @throws DataException naming the file when it cannot be written
     */
    static void write(Path target, String what, Body body) {
        Path abs = target.toAbsolutePath();
        Path dir = abs.getParent();
        if (dir == null || !Files.isDirectory(dir)) {
            throw new DataException(what + " " + target + ": cannot write it, directory " + dir
                    + " does not exist; create it first or choose another output path");
        }
        if (Files.isDirectory(abs)) {
            throw new DataException(what + " " + target + ": cannot write it, a directory of that name exists");
        }
        Path tmp = null;
        try {
            tmp = Files.createTempFile(dir, "." + abs.getFileName() + ".", ".tmp");
            shareLikeTarget(tmp, abs);
            try (OutputStream out = new BufferedOutputStream(Files.newOutputStream(tmp))) {
                body.write(out);
            }
            try {
                Files.move(tmp, abs, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
            } catch (AtomicMoveNotSupportedException e) {
                Files.move(tmp, abs, StandardCopyOption.REPLACE_EXISTING);
            }
            tmp = null;
        } catch (IOException e) {
            throw new DataException(what + " " + target + ": cannot write it: " + e.getMessage(), e);
        } finally {
            if (tmp != null) {
                try {
                    Files.deleteIfExists(tmp);
                } catch (IOException ignored) {
                    // the write failure is what the user needs to see
                }
            }
        }
    }

    /**
     * Temporary files are created readable by the owner only; a report is an ordinary file, so it gets the
     * permissions of the file it replaces, or rw-r--r-- when new.
     */
    private static void shareLikeTarget(Path tmp, Path target) {
        try {
            java.util.Set<java.nio.file.attribute.PosixFilePermission> perms = Files.exists(target)
                    ? Files.getPosixFilePermissions(target)
                    : java.nio.file.attribute.PosixFilePermissions.fromString("rw-r--r--");
            Files.setPosixFilePermissions(tmp, perms);
        } catch (UnsupportedOperationException | IOException e) {
            // not a POSIX file system: keep what it gives
        }
    }
}
