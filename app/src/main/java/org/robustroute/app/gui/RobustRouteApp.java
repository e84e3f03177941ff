package org.robustroute.app.gui;

import com.formdev.flatlaf.FlatLightLaf;
import java.awt.GraphicsEnvironment;
import java.lang.reflect.InvocationTargetException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.atomic.AtomicReference;
import javax.swing.SwingUtilities;
import org.robustroute.app.gui.map.LatLon;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.graph.index.LocationIndex;

/** Starts the desktop application. */
public final class RobustRouteApp {
    private RobustRouteApp() {
    }

    /**
     * Opens the main window (FlatLaf look and feel, default configuration) and, when a file is given, loads it in
     * the background. Returns once the window is showing; the caller's thread is not blocked by the loading.
     *
     * @param graphFile a {@code .rrg} graph file, or null for an empty window
     * @return the window
     * @throws DataException when there is no display or the file does not exist
     */
    public static MainFrame open(Path graphFile) {
        return open(graphFile, ConfigSource.defaults());
    }

    /**
     * As {@link #open(Path)}, also showing the rasters as hillshade and land-class layers.
     *
     * @param dem     elevation raster, or null
     * @param classes land-class raster (LAS codes), or null
     */
    public static MainFrame open(Path graphFile, Path dem, Path classes) {
        return open(graphFile, dem, classes, ConfigSource.defaults());
    }

    /** As {@link #open(Path, Path, Path)} with the configuration from the given source. */
    public static MainFrame open(Path graphFile, Path dem, Path classes, ConfigSource config) {
        for (Path p : new Path[]{dem, classes}) {
            if (p != null && !Files.isRegularFile(p)) {
                throw new DataException("raster " + p + " does not exist: check the path");
            }
        }
        MainFrame f = open(graphFile, config);
        SwingUtilities.invokeLater(() -> f.showRasters(dem, classes));
        return f;
    }

    /**
     * As {@link #open(Path, Path, Path, ConfigSource)}, then, once the graph shows, places the start and the
     * destination and generates the routes between them (the demo's routes).
     */
    public static MainFrame open(Path graphFile, Path dem, Path classes, ConfigSource config, LatLon start,
                                 LatLon destination) {
        MainFrame f = open(graphFile, dem, classes, config);
        Runnable plan = () -> {
            f.model().setStart(start);
            f.model().setDestination(destination);
            f.planningPanel().generate();
        };
        try {
            SwingUtilities.invokeAndWait(() -> {
                if (f.model().graph() != null) {
                    plan.run();
                    return;
                }
                f.model().addListener(new java.util.function.Consumer<PlanningModel.Change>() {
                    private boolean done;

                    @Override
                    public void accept(PlanningModel.Change c) {
                        if (!done && c == PlanningModel.Change.GRAPH) {
                            done = true;
                            SwingUtilities.invokeLater(plan);  // after the other listeners saw the new graph
                        }
                    }
                });
            });
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted while opening the window", e);
        } catch (InvocationTargetException e) {
            throw new IllegalStateException("could not plan the routes: " + e.getCause(), e.getCause());
        }
        return f;
    }

    /** As {@link #open(Path)} with the configuration from the given source. */
    public static MainFrame open(Path graphFile, ConfigSource config) {
        if (GraphicsEnvironment.isHeadless()) {
            throw new DataException("no display: the desktop application needs a graphical session "
                    + "(set DISPLAY, or run it under xvfb-run)");
        }
        if (graphFile != null && !Files.isRegularFile(graphFile)) {
            throw new DataException("graph file " + graphFile + " does not exist: build one with "
                    + "'robustroute import' or pick another file");
        }
        AtomicReference<MainFrame> frame = new AtomicReference<>();
        try {
            SwingUtilities.invokeAndWait(() -> {
                installLookAndFeel();
                MainFrame f = new MainFrame(config, LocationIndex::new, RecentFiles.forUser());
                f.setLocationRelativeTo(null);
                f.setVisible(true);
                if (graphFile != null) {
                    f.openGraph(graphFile);
                }
                frame.set(f);
            });
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted while opening the window", e);
        } catch (InvocationTargetException e) {
            Throwable c = e.getCause();
            if (c instanceof RuntimeException r) {
                throw r;
            }
            throw new IllegalStateException("could not open the window: " + c, c);
        }
        return frame.get();
    }

    /** Installs FlatLaf once. Call on the event thread. */
    public static void installLookAndFeel() {
        if (!(javax.swing.UIManager.getLookAndFeel() instanceof FlatLightLaf)) {
            FlatLightLaf.setup();
        }
    }
}
