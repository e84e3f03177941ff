package org.robustroute.graph.osm;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * How many road rules an import read and applied: limits per tag, access tags, barriers and turn restrictions,
 * and how many it could not use and why. Recorded in the graph metadata under {@code rules.*} so {@code info}
 * shows them for a graph file. Not thread-safe: one import, one thread.
 */
public final class RuleCounts {
    /** Metadata key prefix. */
    public static final String PREFIX = "rules.";

    private final Map<String, Long> counts = new LinkedHashMap<>();

    /** Adds one to the counter. */
    public void add(String key) {
        counts.merge(key, 1L, Long::sum);
    }

    /** Adds n to the counter. */
    public void add(String key, long n) {
        counts.merge(key, n, Long::sum);
    }

    /** @return the counter, 0 when never added to */
    public long get(String key) {
        return counts.getOrDefault(key, 0L);
    }

    /** @return every counter in the order first counted */
    public Map<String, Long> all() {
        return new LinkedHashMap<>(counts);
    }

    /** @return the counters as metadata entries, keys prefixed with {@link #PREFIX} */
    public Map<String, String> metadata() {
        Map<String, String> m = new LinkedHashMap<>();
        counts.forEach((k, v) -> m.put(PREFIX + k, Long.toString(v)));
        return m;
    }

    /** @return summary lines from counters stored as graph metadata (empty when the graph has none) */
    public static List<String> lines(Map<String, String> metadata) {
        Map<String, Long> c = new LinkedHashMap<>();
        metadata.forEach((k, v) -> {
            if (k.startsWith(PREFIX)) {
                try {
                    c.put(k.substring(PREFIX.length()), Long.parseLong(v));
                } catch (NumberFormatException e) {
                    // a foreign entry: not a counter
                }
            }
        });
        List<String> out = new ArrayList<>();
        if (c.isEmpty()) {
            return out;
        }
        out.add(group("limits read", c, "limit."));
        out.add(group("limits not readable", c, "limit_unreadable."));
        out.add(group("access tags read", c, "access."));
        out.add(group("barriers", c, "barrier."));
        out.add(group("turn restrictions", c, "restriction."));
        out.add(group("not understood", c, "not_understood."));
        out.removeIf(s -> s.endsWith(": none"));
        return out;
    }

    private static String group(String title, Map<String, Long> c, String prefix) {
        StringBuilder sb = new StringBuilder(title).append(": ");
        boolean any = false;
        for (Map.Entry<String, Long> e : c.entrySet()) {
            if (e.getKey().startsWith(prefix)) {
                sb.append(any ? ", " : "").append(e.getKey().substring(prefix.length())).append(' ')
                        .append(e.getValue());
                any = true;
            }
        }
        return any ? sb.toString() : title + ": none";
    }
}
