package org.robustroute.app.cli;

import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.GraphFile;
import org.robustroute.graph.osm.OsmImporter;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/** {@code robustroute import}: OSM roads into a graph file. */
@Command(name = "import", mixinStandardHelpOptions = true,
        description = "Build the road graph from an OSM file (.osm, .osm.gz, .osm.bz2, .pbf) and write a .rrg file.")
public final class ImportCommand implements Callable<Integer> {
    @Option(names = "--osm", required = true, description = "OSM input file")
    Path osm;

    @Option(names = "--out", required = true, description = "graph file to write (.rrg)")
    Path out;

    @Mixin
    ConfigOption config;

    @Override
    public Integer call() {
        new OutputCheck().input("--osm", osm).output("--out", out).check();
        ConsoleProgress progress = new ConsoleProgress(System.err);
        ConfigSource cs = config.source();
        org.robustroute.graph.osm.ImportResult result = OsmImporter.importFile(osm, cs, progress);
        GraphFile.write(result.graph(), out, progress);
        progress.finishLine();
        System.out.println(result.report().summary());
        System.out.println("wrote " + out);
        return 0;
    }
}
