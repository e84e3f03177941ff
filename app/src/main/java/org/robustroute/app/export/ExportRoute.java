package org.robustroute.app.export;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Objects;
import org.robustroute.graph.routing.EdgePath;

/**
 * A route to export, with what the user sees of it.
 *
 * @param path    the route
 * @param label   name shown to the user, for example "fastest"; may be null
 * @param colour  display colour as {@code #rrggbb}; may be null
 * @param figures further figures to write with the route (robustness index, penalties, ...), in order; values
 *                may be numbers, strings, booleans, null, lists, arrays of numbers or nested maps
 */
public record ExportRoute(EdgePath path, String label, String colour, Map<String, Object> figures) {
    public ExportRoute {
        Objects.requireNonNull(path, "path");
        figures = figures == null ? Map.of() : Collections.unmodifiableMap(new LinkedHashMap<>(figures));
    }

    /** @return a route with a label and no colour or figures */
    public static ExportRoute of(EdgePath path, String label) {
        return new ExportRoute(path, label, null, null);
    }
}
