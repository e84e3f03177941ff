package org.robustroute.graph.util;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.HexFormat;
import org.robustroute.graph.DataException;

/** SHA-256 of source files, recorded in a graph's metadata and compared to decide whether a cached graph is stale. */
public final class Checksums {
    private Checksums() {
    }

    /**
     * @param what what the file is, for the message, for example "OSM file"
     * @return the lower-case hex SHA-256 of the file's bytes
     * @throws DataException naming the file when it cannot be read
     */
    public static String sha256(Path file, String what) {
        try (InputStream in = Files.newInputStream(file)) {
            MessageDigest md = MessageDigest.getInstance("SHA-256");
            byte[] buf = new byte[1 << 16];
            for (int n; (n = in.read(buf)) > 0; ) {
                md.update(buf, 0, n);
            }
            return HexFormat.of().formatHex(md.digest());
        } catch (IOException e) {
            throw new DataException("cannot read " + what + " " + file + " for its checksum: " + e.getMessage(), e);
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException("SHA-256 is part of every Java runtime", e);
        }
    }
}
