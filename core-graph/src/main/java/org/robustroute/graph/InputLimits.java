package org.robustroute.graph;

import java.util.Locale;

/**
 * Limits on what one input may make a reader allocate, checked before the memory is taken, so that a damaged or
 * hostile small file is refused instead of exhausting the heap. Each limit is a system property of the same name
 * (for the launcher: {@code ROBUSTROUTE_JAVA_OPTS="-Xmx6g -Drobustroute.limit.NAME=N"}); the refusal names it.
 */
public enum InputLimits {
    /** Largest threat GeoJSON file, MiB. */
    GEOJSON_MB("robustroute.limit.geojsonMb", 256),
    /** Largest benchmark pairs file, MiB. */
    PAIRS_FILE_MB("robustroute.limit.pairsFileMb", 64),
    /** Largest width or height of a raster, pixels. */
    RASTER_SIDE_PIXELS("robustroute.limit.rasterSidePixels", 1_000_000),
    /** Largest decoded TIFF tile or strip, MiB. */
    TIFF_BLOCK_MB("robustroute.limit.tiffBlockMb", 256),
    /** Most nodes of one OSM way (the OSM API allows 2000). */
    OSM_WAY_NODES("robustroute.limit.osmWayNodes", 100_000),
    /** Largest decompressed size a PBF blob may claim, MiB (the PBF specification allows less than 32). */
    PBF_BLOB_MB("robustroute.limit.pbfBlobMb", 32);

    private final String property;
    private final long dflt;

    InputLimits(String property, long dflt) {
        this.property = property;
        this.dflt = dflt;
    }

    /** @return the limit: the system property when it is a positive whole number, else the default */
    public long value() {
        String v = System.getProperty(property);
        if (v != null) {
            try {
                long n = Long.parseLong(v.trim());
                if (n > 0) {
                    return n;
                }
            } catch (NumberFormatException ignored) {
                // an unusable override falls back to the default, which the message then names
            }
        }
        return dflt;
    }

    /** @return the limit in bytes, for the limits given in MiB */
    public long bytes() {
        return value() << 20;
    }

    /** @return the size for messages, for example {@code 3.2 MiB} */
    public static String mib(long bytes) {
        return String.format(Locale.ROOT, "%.1f MiB", bytes / 1048576.0);
    }

    /**
     * @param what for example "threat file x.geojson has 300 MiB"
     * @return the refusal: what exceeds the limit, the limit, and how to raise it
     */
    public DataException exceeded(String what) {
        return new DataException(String.format(Locale.ROOT, "%s, more than the limit of %d%s; if the file is"
                + " right, raise the limit with -D%s=N (for the robustroute launcher in ROBUSTROUTE_JAVA_OPTS)",
                what, value(), property.endsWith("Mb") ? " MiB" : "", property));
    }
}
