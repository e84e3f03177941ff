package org.robustroute.app.cli;

import java.nio.file.Path;
import org.robustroute.graph.Graph;
import picocli.CommandLine.Option;

/** The required {@code --graph FILE.rrg} option of the commands that work on a graph file. */
public final class GraphOption {
    @Option(names = "--graph", required = true, paramLabel = "FILE", description = "graph file (.rrg); the merged "
            + "road + terrain graph of 'robustroute preprocess' for off-road routes")
    Path file;

    /** @return the graph file as given */
    public Path file() {
        return file;
    }

    /** @return the graph read from the file, with a one-line message when it is missing or damaged */
    public Graph load() {
        return CliSupport.loadGraph(file);
    }
}
