package org.robustroute.graph.osm;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.robustroute.graph.DataException;
import org.robustroute.graph.FileKind;

/**
 * The container formats of OSM data the importer reads, recognised by the file's first bytes (the name's
 * extension only breaks ties), so a renamed file is still read right and a file that is not OSM is refused
 * before a parser sees it.
 */
public enum OsmFormat {
    /** Plain OSM XML ({@code .osm}). */
    XML("OSM XML"),
    /** Gzip-compressed OSM XML ({@code .osm.gz}). */
    XML_GZIP("gzip-compressed OSM XML"),
    /** Bzip2-compressed OSM XML ({@code .osm.bz2}). */
    XML_BZIP2("bzip2-compressed OSM XML"),
    /** OSM protocol buffer binary ({@code .pbf}, {@code .osm.pbf}). */
    PBF("OSM PBF");

    private static final String WHAT_TO_DO = "give an OpenStreetMap extract as .osm, .osm.gz, .osm.bz2 or .pbf";
    private static final int HEAD_BYTES = 64;

    private final String description;

    OsmFormat(String description) {
        this.description = description;
    }

    /** @return a name for messages, for example "OSM PBF" */
    public String description() {
        return description;
    }

    /**
     * @param file the file to look at
     * @return its format
     * @throws DataException when the file is missing, empty, unreadable or not one of the formats
     */
    public static OsmFormat detect(Path file) {
        if (!Files.exists(file)) {
            throw new DataException("OSM file " + file + " does not exist; " + WHAT_TO_DO + ".");
        }
        if (!Files.isRegularFile(file)) {
            throw new DataException("OSM file " + file + " is not a regular file (a directory?); " + WHAT_TO_DO
                    + ".");
        }
        byte[] head = new byte[HEAD_BYTES];
        int n;
        try (InputStream in = Files.newInputStream(file)) {
            n = in.readNBytes(head, 0, head.length);
        } catch (IOException e) {
            throw new DataException("cannot read OSM file " + file + ": " + e.getMessage()
                    + "; check that it exists and is readable.", e);
        }
        if (n == 0) {
            throw new DataException("OSM file " + file + " is empty (0 bytes); it was probably not downloaded or"
                    + " copied completely. " + capitalised(WHAT_TO_DO) + ".");
        }
        OsmFormat f = fromMagic(head, n);
        if (f == null) {
            throw new DataException("OSM file " + file + " is not OpenStreetMap data: it starts with "
                    + describeStart(head, n) + ". " + capitalised(WHAT_TO_DO) + ".");
        }
        return f;
    }

    static OsmFormat fromMagic(byte[] b, int n) {
        if (n >= 2 && (b[0] & 0xFF) == 0x1F && (b[1] & 0xFF) == 0x8B) {
            return XML_GZIP;
        }
        if (n >= 3 && b[0] == 'B' && b[1] == 'Z' && b[2] == 'h') {
            return XML_BZIP2;
        }
        if (isPbf(b, n)) {
            return PBF;
        }
        int i = 0;
        if (n >= 3 && (b[0] & 0xFF) == 0xEF && (b[1] & 0xFF) == 0xBB && (b[2] & 0xFF) == 0xBF) {
            i = 3; // UTF-8 byte order mark
        }
        while (i < n && (b[i] == ' ' || b[i] == '\t' || b[i] == '\r' || b[i] == '\n')) {
            i++;
        }
        if (i < n && b[i] == '<') {
            return XML;
        }
        return null;
    }

    /**
     * A PBF file starts with a 4-byte big-endian BlobHeader length, then the BlobHeader whose field 1 (tag 0x0A)
     * is the string "OSMHeader" (or "OSMData").
     */
    private static boolean isPbf(byte[] b, int n) {
        if (n < 15) {
            return false;
        }
        long len = ((b[0] & 0xFFL) << 24) | ((b[1] & 0xFFL) << 16) | ((b[2] & 0xFFL) << 8) | (b[3] & 0xFFL);
        if (len <= 0 || len > 64 * 1024 || b[4] != 0x0A) {
            return false;
        }
        int strLen = b[5] & 0xFF;
        if (6 + strLen > n) {
            return false;
        }
        String type = new String(b, 6, strLen, StandardCharsets.US_ASCII);
        return type.equals("OSMHeader") || type.equals("OSMData");
    }

    private static String describeStart(byte[] b, int n) {
        if (n >= 4 && (b[0] & 0xFF) == 0x89 && b[1] == 'P' && b[2] == 'N' && b[3] == 'G') {
            return "the PNG signature (it is an image)";
        }
        if (n >= 2 && b[0] == 'P' && b[1] == 'K') {
            return "'PK' (it is a zip archive; unzip it and give the .osm or .pbf inside)";
        }
        if (n >= 4 && b[0] == '%' && b[1] == 'P' && b[2] == 'D' && b[3] == 'F') {
            return "'%PDF' (it is a PDF document)";
        }
        String kind = FileKind.of(b, n);
        if (kind != null && (kind.startsWith("a RobustRoute") || kind.startsWith("a TIFF"))) {
            return "the bytes of " + kind;
        }
        boolean text = true;
        for (int i = 0; i < n; i++) {
            int c = b[i] & 0xFF;
            if (c < 0x09 || (c > 0x0D && c < 0x20)) {
                text = false;
                break;
            }
        }
        if (text) {
            String s = new String(b, 0, Math.min(n, 40), StandardCharsets.UTF_8).replaceAll("\\s+", " ").trim();
            return "the text '" + s + "' (OSM XML starts with '<?xml' or '<osm')";
        }
        StringBuilder hex = new StringBuilder("the bytes");
        for (int i = 0; i < Math.min(n, 8); i++) {
            hex.append(String.format(" %02X", b[i] & 0xFF));
        }
        return hex.toString();
    }

    private static String capitalised(String s) {
        return Character.toUpperCase(s.charAt(0)) + s.substring(1);
    }
}
