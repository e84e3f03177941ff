package org.robustroute.app.cli;

import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.robustroute.app.export.GeoJsonWriter;
import org.robustroute.graph.BBox;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.FastestWeighting;
import org.robustroute.graph.Graph;
import org.robustroute.graph.osm.RoadConfig;
import org.robustroute.graph.routing.RoutingConfig;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/** {@code robustroute export}: the graph's nodes and edges with every attribute, for QGIS and the like. */
@Command(name = "export", mixinStandardHelpOptions = true,
        description = "Write the graph (or the part inside --bbox) as GeoJSON with all node and edge attributes.")
public final class ExportCommand implements Callable<Integer> {
    @Mixin
    GraphOption graph;

    @Option(names = "--geojson", required = true, description = "GeoJSON file to write")
    Path geojson;

    @Option(names = "--bbox", description = "only this part: MINLON,MINLAT,MAXLON,MAXLAT (degrees)")
    String bbox;

    @Mixin
    ConfigOption config;

    @Override
    public Integer call() {
        new OutputCheck().input("--graph", graph.file()).output("--geojson", geojson).check();
        BBox box = bbox == null ? null : BBox.parse(bbox);
        Graph g = graph.load();
        ConfigSource cs = config.source();
        RoutingConfig rc = RoutingConfig.load(cs);
        FastestWeighting w = new FastestWeighting(g, RoadConfig.load(cs), rc.topSpeedKmh(), rc.offRoadSpeedKmh());
        ConsoleProgress progress = new ConsoleProgress(System.err);
        GeoJsonWriter.writeGraph(g, geojson, box, w, progress);
        progress.finishLine();
        System.out.println("wrote " + geojson);
        return 0;
    }
}
