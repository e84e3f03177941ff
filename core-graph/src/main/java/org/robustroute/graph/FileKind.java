package org.robustroute.graph;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * Recognises the kinds of file a user may give to the wrong option (a graph as a raster, an OSM extract as a
 * graph ...) from their first bytes, so that a refusal can say what the file is and where it belongs.
 */
public final class FileKind {
    /** Bytes looked at. */
    public static final int HEAD_BYTES = 16;

    private FileKind() {
    }

    /** @return what the file is and where it belongs (see {@link #of(byte[], int)}), or null */
    public static String of(Path file) {
        byte[] head = new byte[HEAD_BYTES];
        try (InputStream in = Files.newInputStream(file)) {
            return of(head, in.readNBytes(head, 0, head.length));
        } catch (IOException e) {
            return null;
        }
    }

    /**
     * @param n number of valid bytes in {@code head}
     * @return for example "a RobustRoute graph file (.rrg), which belongs to --graph", or null when the start
     *         is none of the kinds this program reads
     */
    public static String of(byte[] head, int n) {
        if (starts(head, n, "RRGRAPH")) {
            return "a RobustRoute graph file (.rrg), which belongs to --graph";
        }
        if (isPbf(head, n)) {
            return "an OSM PBF extract, which 'robustroute import --osm FILE --out GRAPH.rrg' turns into a graph";
        }
        if (starts(head, n, "II*\0") || starts(head, n, "MM\0*") || starts(head, n, "II+\0")
                || starts(head, n, "MM\0+")) {
            return "a TIFF raster, which belongs to --dem (elevation) or --classes (land classes)";
        }
        if (n >= 2 && (head[0] & 0xFF) == 0x1F && (head[1] & 0xFF) == 0x8B) {
            return "gzip-compressed data (an .osm.gz extract goes to 'robustroute import --osm')";
        }
        if (starts(head, n, "BZh")) {
            return "bzip2-compressed data (an .osm.bz2 extract goes to 'robustroute import --osm')";
        }
        if (starts(head, n, "PK")) {
            return "a zip archive (an SRTM .hgt.zip tile belongs to --dem)";
        }
        if (starts(head, n, "<?xml") || starts(head, n, "<osm")) {
            return "XML (an OSM XML extract goes to 'robustroute import --osm')";
        }
        if (starts(head, n, "{")) {
            return "JSON (threats as GeoJSON belong to --threats)";
        }
        return null;
    }

    private static boolean starts(byte[] head, int n, String prefix) {
        byte[] p = prefix.getBytes(StandardCharsets.ISO_8859_1);
        if (n < p.length) {
            return false;
        }
        for (int i = 0; i < p.length; i++) {
            if (head[i] != p[i]) {
                return false;
            }
        }
        return true;
    }

    /** A PBF file starts with a 4-byte BlobHeader length, then field 1 (0x0A) "OSMHeader". */
    private static boolean isPbf(byte[] b, int n) {
        return n >= 15 && b[0] == 0 && b[1] == 0 && b[4] == 0x0A && b[5] == 9
                && new String(b, 6, 9, StandardCharsets.US_ASCII).equals("OSMHeader");
    }
}
