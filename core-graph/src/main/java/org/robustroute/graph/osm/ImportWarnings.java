package org.robustroute.graph.osm;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

/**
 * Counts the problems an import works around (a way that refers to a missing node, an unparsable maxspeed) and
 * keeps the first few messages for the report. Not thread-safe: one import, one thread.
 */
public final class ImportWarnings {
    /** Messages kept by default; the count goes on beyond it. */
    public static final int DEFAULT_KEPT = 20;

    private final int kept;
    private final List<String> first = new ArrayList<>();
    private long count;

    public ImportWarnings() {
        this(DEFAULT_KEPT);
    }

    /** @param kept how many messages to keep */
    public ImportWarnings(int kept) {
        this.kept = kept;
    }

    /** Counts a warning and keeps its message when fewer than the limit are kept. */
    public void warn(String message) {
        count++;
        if (first.size() < kept) {
            first.add(message);
        }
    }

    /** @return number of warnings so far */
    public long count() {
        return count;
    }

    /** @return the first messages, in order, unmodifiable */
    public List<String> first() {
        return Collections.unmodifiableList(first);
    }
}
