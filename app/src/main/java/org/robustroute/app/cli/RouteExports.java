package org.robustroute.app.cli;

import java.nio.file.Path;
import org.robustroute.graph.routing.EdgePath;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.robustroute.app.export.ExportRoute;
import org.robustroute.app.export.GeoJsonWriter;
import org.robustroute.app.export.GpxWriter;

/** Writes the routes of a command to the GeoJSON and GPX files the user asked for. */
final class RouteExports {
    /** Route colours in list order, as in the GUI. */
    static final String[] COLOURS = {"#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#17becf"};

    private RouteExports() {
    }

    /** @return the routes with labels, colours and their time and length as figures */
    static List<ExportRoute> of(List<EdgePath> paths, List<String> labels,
                                List<Map<String, Object>> extra) {
        List<ExportRoute> out = new ArrayList<>();
        for (int i = 0; i < paths.size(); i++) {
            Map<String, Object> figures = new LinkedHashMap<>();
            figures.put("time_s", paths.get(i).timeS());
            figures.put("length_m", paths.get(i).lengthM());
            if (extra != null && i < extra.size() && extra.get(i) != null) {
                figures.putAll(extra.get(i));
            }
            out.add(new ExportRoute(paths.get(i), labels.get(i), COLOURS[i % COLOURS.length], figures));
        }
        return out;
    }

    /** Writes whichever of the two files is not null. */
    static void write(List<EdgePath> paths, List<String> labels, Path geojson, Path gpx) {
        write(of(paths, labels, null), geojson, gpx);
    }

    static void write(List<ExportRoute> routes, Path geojson, Path gpx) {
        if (geojson != null) {
            GeoJsonWriter.writeRoutes(routes, geojson);
        }
        if (gpx != null) {
            GpxWriter.write(routes, "RobustRoute routes", gpx);
        }
    }
}
