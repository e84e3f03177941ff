package org.robustroute.app.gui;

import java.awt.Component;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.function.Supplier;
import javax.imageio.ImageIO;
import org.robustroute.graph.util.AtomicFiles;
import org.robustroute.app.export.ExportRoute;
import org.robustroute.app.export.GeoJsonWriter;
import org.robustroute.app.export.GpxWriter;
import org.robustroute.app.report.SimulatedRoute;
import org.robustroute.app.report.SimulationGeoJson;
import org.robustroute.app.report.SimulationReport;
import org.robustroute.graph.DataException;
import org.robustroute.robustness.sim.RouteStatistics;
import org.robustroute.robustness.sim.SimulationRun;

/**
 * The six exports. What is written is captured on the event thread (the listed routes, the last simulation run,
 * the histogram picture); the file is written by a background task, so a slow disk never stalls the window.
 */
final class ExportService {
    /** What can be exported, with its file extension and menu text. */
    enum Kind {
        GEOJSON("geojson", "Routes as GeoJSON...", "exportGeoJson"),
        GPX("gpx", "Routes as GPX...", "exportGpx"),
        PENALTIES("geojson", "Penalties as GeoJSON...", "exportPenalties"),
        HISTOGRAM("png", "Histogram as PNG...", "exportHistogram"),
        REPORT("json", "Report as JSON...", "exportReport"),
        CSV("csv", "Report as CSV...", "exportCsv");

        final String extension;
        final String menuText;
        final String componentName;

        Kind(String extension, String menuText, String componentName) {
            this.extension = extension;
            this.menuText = menuText;
            this.componentName = componentName;
        }

        /** @return true for the exports that need a current simulation of every listed route */
        boolean needsSimulation() {
            return this == PENALTIES || this == REPORT || this == CSV;
        }
    }

    private final Component parent;
    private final PlanningModel model;
    private final TaskPanel tasks;
    private final HistogramPanel histogram;
    private final Supplier<SimulationRun> lastRun;
    private final Supplier<String> conditions;

    /**
     * @param lastRun    the last finished simulation run (null when none)
     * @param conditions the description of the conditions in force, for the report
     */
    ExportService(Component parent, PlanningModel model, TaskPanel tasks, HistogramPanel histogram,
                  Supplier<SimulationRun> lastRun, Supplier<String> conditions) {
        this.parent = parent;
        this.model = model;
        this.tasks = tasks;
        this.histogram = histogram;
        this.lastRun = lastRun;
        this.conditions = conditions;
    }

    /**
     * @return why the export cannot be written now, in words for the operator, or null when it can
     */
    String unavailable(Kind kind) {
        if (model.routes().isEmpty()) {
            return "There is nothing to export yet: generate routes first.";
        }
        if (kind == Kind.HISTOGRAM && (model.selectedRoute() == null || model.selectedRoute().simulation() == null)) {
            return "The histogram shows the selected route's simulation: select a simulated route first.";
        }
        if (kind.needsSimulation()) {
            try {
                simulatedRoutes();
            } catch (DataException e) {
                return "The " + (kind == Kind.PENALTIES ? "penalties need" : "report needs") + " a current "
                        + "simulation of every listed route: press Simulate all routes first.";
            }
        }
        return null;
    }

    /** Asks for the file (confirming an overwrite) and writes it (menu action); says first when it cannot. */
    void choose(Kind kind) {
        String why = unavailable(kind);
        if (why != null) {
            ErrorDialogs.advise(parent, "Export", why);
            return;
        }
        Path p = PlanController.chooseFile(parent, null, kind.extension,
                kind.extension.toUpperCase(Locale.ROOT), true);
        if (p != null) {
            try {
                write(kind, p);
            } catch (RuntimeException ex) {
                ErrorDialogs.show(parent, "Writing " + p.getFileName(), ex);
            }
        }
    }

    /**
     * Captures what the export needs and writes it to the file in the background. Call on the event thread.
     *
     * @throws DataException at once when the export has nothing current to write (no simulation of the routes)
     */
    BackgroundTask<Path> write(Kind kind, Path file) {
        ThrowingWriter w = switch (kind) {
            case GEOJSON -> {
                List<ExportRoute> routes = exportRoutes();
                yield () -> GeoJsonWriter.writeRoutes(routes, file);
            }
            case GPX -> {
                List<ExportRoute> routes = exportRoutes();
                String name = "RobustRoute " + model.graphName();
                yield () -> GpxWriter.write(routes, name, file);
            }
            case HISTOGRAM -> {
                BufferedImage img = histogram.image(800, 500);
                yield () -> writePng(img, file);
            }
            case REPORT -> {
                List<SimulatedRoute> routes = simulatedRoutes();
                Map<String, String> about = new LinkedHashMap<>();
                about.put("graph", String.valueOf(model.graphName()));
                about.put("conditions", conditions.get());
                about.put("start", model.start() == null ? "" : model.start().format());
                about.put("destination", model.destination() == null ? "" : model.destination().format());
                SimulationRun run = lastRun.get();
                yield () -> SimulationReport.write(file, about, routes, run);
            }
            case PENALTIES -> {
                List<SimulatedRoute> routes = simulatedRoutes();
                SimulationRun run = lastRun.get();
                yield () -> SimulationGeoJson.write(file, routes, run);
            }
            case CSV -> {
                simulatedRoutes();
                List<PlannedRoute> routes = model.routes();
                yield () -> SimulationCsv.write(routes, file);
            }
        };
        return BackgroundTask.start("Writing " + file.getFileName(), p -> {
            w.write();
            return file;
        }, f -> tasks.message("Wrote " + f), null, parent, tasks);
    }

    @FunctionalInterface
    private interface ThrowingWriter {
        void write() throws Exception;
    }

    private static void writePng(BufferedImage img, Path file) {
        AtomicFiles.write(file, "histogram picture", out -> {
            if (!ImageIO.write(img, "png", out)) {
                throw new java.io.IOException("no PNG writer in this Java runtime");
            }
        });
    }

    private List<ExportRoute> exportRoutes() {
        List<ExportRoute> out = new ArrayList<>();
        for (PlannedRoute r : model.routes()) {
            Map<String, Object> figures = new LinkedHashMap<>();
            if (r.robustness() != null) {
                figures.put("robustness_index", r.robustness().index());
                r.robustness().factors().forEach((k, v) -> figures.put("factor_" + k, v));
            }
            if (r.simulation() != null && r.simulation().source() != null) {
                RouteStatistics st = r.simulation().source().statistics();
                figures.put("penalty_mean_s", st.mean());
                figures.put("penalty_p50_s", st.p50());
                figures.put("penalty_p90_s", st.p90());
                figures.put("cut_share", st.cutShare());
                figures.put("simulation_stale", r.stale());
            }
            out.add(new ExportRoute(r.path(), r.label(),
                    String.format(Locale.ROOT, "#%06x", r.colour().getRGB() & 0xFFFFFF), figures));
        }
        return out;
    }

    /** @return the report writers' view of the listed routes, checked to belong to the last simulation run */
    private List<SimulatedRoute> simulatedRoutes() {
        List<PlannedRoute> routes = model.routes();
        SimulationRun run = lastRun.get();
        boolean current = run != null && run.routes().size() == routes.size();
        for (int i = 0; current && i < routes.size(); i++) {
            SimulationView v = routes.get(i).simulation();
            current = v != null && !routes.get(i).stale() && v.source() == run.routes().get(i);
        }
        if (!current) {
            throw new DataException("the listed routes have no current simulation: press "
                    + "Simulate all routes first");
        }
        List<SimulatedRoute> out = new ArrayList<>();
        for (PlannedRoute r : routes) {
            out.add(new SimulatedRoute(r.label(), r.simulation().source(),
                    r.robustness() == null ? null : r.robustness().source()));
        }
        return out;
    }
}
