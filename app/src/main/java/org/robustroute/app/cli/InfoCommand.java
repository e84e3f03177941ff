package org.robustroute.app.cli;

import java.util.concurrent.Callable;
import org.robustroute.graph.Graph;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;

/** {@code robustroute info}: what a graph file holds. */
@Command(name = "info", mixinStandardHelpOptions = true,
        description = "Print the counts, bounding box and build parameters of a graph file.")
public final class InfoCommand implements Callable<Integer> {
    @Mixin
    GraphOption graph;

    @Override
    public Integer call() {
        Graph g = graph.load();
        System.out.println("graph file: " + graph.file() + " (" + graph.file().toFile().length() + " bytes)");
        System.out.print(GraphInfo.describe(g));
        return 0;
    }
}
