package org.robustroute.app.cli;

import java.nio.file.Path;
import java.util.concurrent.Callable;
import java.util.concurrent.CountDownLatch;
import org.robustroute.app.gui.MainFrame;
import org.robustroute.app.gui.RobustRouteApp;
import org.robustroute.app.gui.map.LatLon;
import org.robustroute.graph.ConfigSource;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/** {@code robustroute gui [--graph FILE]}: the desktop application. */
@Command(name = "gui", mixinStandardHelpOptions = true,
        description = "Opens the desktop application, optionally on a graph file.")
public final class GuiCommand implements Callable<Integer> {
    @Option(names = "--graph", paramLabel = "FILE", description = "graph file (.rrg) to open")
    Path graph;

    @Option(names = "--dem", paramLabel = "FILE", description = "elevation raster shown as hillshade")
    Path dem;

    @Option(names = "--classes", paramLabel = "FILE", description = "land-class raster (LAS codes) shown in colour")
    Path classes;

    @Mixin
    ConfigOption config;

    @Override
    public Integer call() throws InterruptedException {
        openAndWait(graph, dem, classes, config.source());
        return 0;
    }

    /**
     * Opens the application on the graph file (or none), also showing the rasters (either may be null) as map
     * layers, with the configuration of the source, and returns when its window is closed.
     */
    static void openAndWait(Path graph, Path dem, Path classes, ConfigSource config) throws InterruptedException {
        waitUntilClosed(RobustRouteApp.open(graph, dem, classes, config));
    }

    /** As {@link #openAndWait(Path, Path, Path, ConfigSource)}, with the routes from start to destination listed. */
    static void openAndWait(Path graph, Path dem, Path classes, ConfigSource config, LatLon start,
                            LatLon destination) throws InterruptedException {
        waitUntilClosed(RobustRouteApp.open(graph, dem, classes, config, start, destination));
    }

    private static void waitUntilClosed(MainFrame frame) throws InterruptedException {
        CountDownLatch closed = new CountDownLatch(1);
        frame.addWindowListener(new java.awt.event.WindowAdapter() {
            @Override
            public void windowClosed(java.awt.event.WindowEvent e) {
                closed.countDown();
            }
        });
        closed.await();
    }
}
