package org.robustroute.app.cli;

import java.nio.file.Path;
import java.util.concurrent.Callable;
import java.util.concurrent.CountDownLatch;
import org.robustroute.app.gui.MainFrame;
import org.robustroute.app.gui.RobustRouteApp;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/** {@code robustroute gui [--graph FILE]}: the desktop application. */
@Command(name = "gui", mixinStandardHelpOptions = true,
        description = "Opens the desktop application, optionally on a graph file.")
public final class GuiCommand implements Callable<Integer> {
    @Option(names = "--graph", paramLabel = "FILE", description = "graph file (.rrg) to open")
    Path graph;

    @Override
    public Integer call() throws InterruptedException {
        openAndWait(graph);
        return 0;
    }

    /** Opens the application on the graph file (or none) and returns when its window is closed. */
    static void openAndWait(Path graph) throws InterruptedException {
        MainFrame frame = RobustRouteApp.open(graph);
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
