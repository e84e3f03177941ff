package org.robustroute.app.cli;

import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.robustroute.graph.Graph;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/** {@code robustroute info}: what a graph file holds. */
@Command(name = "info", mixinStandardHelpOptions = true,
        description = "Print the counts, bounding box and build parameters of a graph file.")
public final class InfoCommand implements Callable<Integer> {
    @Option(names = "--graph", required = true, description = "graph file (.rrg)")
    Path graph;

    @Override
    public Integer call() {
        Graph g = CliSupport.loadGraph(graph);
        System.out.println("graph file: " + graph + " (" + graph.toFile().length() + " bytes)");
        System.out.print(GraphInfo.describe(g));
        return 0;
    }
}
