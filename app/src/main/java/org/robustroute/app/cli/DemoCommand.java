package org.robustroute.app.cli;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.DigestInputStream;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.HexFormat;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.FastestWeighting;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphFile;
import org.robustroute.graph.RoadSpeeds;
import org.robustroute.graph.index.LocationIndex;
import org.robustroute.graph.osm.ImportResult;
import org.robustroute.graph.osm.OsmImporter;
import org.robustroute.graph.osm.RoadConfig;
import org.robustroute.graph.routing.Path.Segment;
import org.robustroute.graph.routing.Router;
import org.robustroute.graph.routing.RoutingConfig;
import org.robustroute.graph.routing.Snap;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/**
 * {@code robustroute demo}: builds (or reuses) the North Bayreuth graph and plans across the Roter Main, from a
 * start north-east of the river to a destination south-west of it, writing its results to an output folder.
 */
@Command(name = "demo", mixinStandardHelpOptions = true,
        description = "Plan across the Roter Main on the North Bayreuth data and write the results.")
public final class DemoCommand implements Callable<Integer> {
    /** Start north-east of the river (Bindlach area), degrees. */
    static final String START = "50.0300,11.5700";
    /** Destination south-west of the river (Heinersreuth area), degrees. */
    static final String DESTINATION = "49.9820,11.5000";

    @Option(names = "--data", description = "folder with the North Bayreuth files (default: $ROBUSTROUTE_DATA, "
            + "else ../shared/data beside the project)")
    Path data;

    @Option(names = "--out", defaultValue = "demo-output", description = "output folder (default: ${DEFAULT-VALUE})")
    Path out;

    @Option(names = "--config", description = "directory overriding the packaged config/ defaults")
    Path config;

    @Override
    public Integer call() throws IOException {
        Path dir = DataLocator.locate(data);
        Files.createDirectories(out);
        ConfigSource cs = config != null ? new ConfigSource(config) : ConfigSource.defaults();
        RoadSpeeds speeds = RoadConfig.load(cs);
        RoutingConfig rc = RoutingConfig.load(cs);
        ConsoleProgress progress = new ConsoleProgress(System.err);

        Path osm = dir.resolve(DataLocator.OSM);
        Path graphFile = out.resolve("north-bayreuth-roads.rrg");
        Graph g = reuseOrImport(osm, graphFile, speeds, progress);
        System.out.println("graph " + graphFile + ":");
        System.out.print(GraphInfo.describe(g));

        FastestWeighting w = new FastestWeighting(g, speeds, rc.topSpeedKmh(), rc.offRoadSpeedKmh());
        LocationIndex index = new LocationIndex(g);
        Snap from = RouteCommand.snap(index, w, "start", START, rc);
        Snap to = RouteCommand.snap(index, w, "destination", DESTINATION, rc);
        org.robustroute.graph.routing.Path p = new Router(w, rc.algorithm()).route(from, to);
        if (p == null) {
            throw new org.robustroute.graph.DataException("demo: no route across the Roter Main in " + graphFile
                    + "; delete the file to rebuild it");
        }
        System.out.printf(Locale.ROOT, "%nfastest route from %s (north-east of the Roter Main) to %s (south-west):"
                + " %s, %s%n", START, DESTINATION, CliSupport.formatLength(p.lengthM()),
                CliSupport.formatDuration(p.timeS()));
        System.out.print(RouteDescription.format(p));
        System.out.println("crosses the river on: " + bridges(p));
        Path geojson = out.resolve("routes.geojson");
        Path gpx = out.resolve("routes.gpx");
        RouteExports.write(List.of(p), List.of("fastest"), geojson, gpx);
        System.out.println("\nwrote " + geojson + ", " + gpx);
        return 0;
    }

    /** Names of the bridges the route takes, with their OSM way ids. */
    static String bridges(org.robustroute.graph.routing.Path p) {
        java.util.LinkedHashSet<String> names = new java.util.LinkedHashSet<>();
        for (Segment s : p.segments()) {
            if (p.graph().hasFlag(s.edge(), org.robustroute.graph.EdgeFlags.BRIDGE)) {
                String n = p.graph().name(s.edge());
                names.add((n != null ? n : p.graph().roadClass(s.edge()).osmValue()) + " (way "
                        + p.graph().osmWayId(s.edge()) + ")");
            }
        }
        return names.isEmpty() ? "no bridge" : String.join(", ", names);
    }

    /** Loads the graph file when it was built from the same OSM file, else imports and writes it. */
    static Graph reuseOrImport(Path osm, Path graphFile, RoadSpeeds speeds, ConsoleProgress progress) {
        String sha = sha256(osm);
        if (Files.isRegularFile(graphFile)) {
            try {
                Graph g = GraphFile.read(graphFile);
                if (sha.equals(g.metadata().get("source.osm.sha256"))) {
                    System.err.println("reusing " + graphFile + " (built from the same " + osm.getFileName() + ")");
                    return g;
                }
                System.err.println(graphFile + " was built from another OSM file; rebuilding");
            } catch (org.robustroute.graph.DataException e) {
                System.err.println("cannot reuse " + graphFile + " (" + e.getMessage() + "); rebuilding");
            }
        }
        ImportResult r = OsmImporter.importFile(osm, speeds, progress);
        GraphFile.write(r.graph(), graphFile, progress);
        progress.finishLine();
        System.err.println(r.report().summary());
        return r.graph();
    }

    static String sha256(Path file) {
        try (InputStream in = new DigestInputStream(Files.newInputStream(file), MessageDigest.getInstance("SHA-256"))) {
            in.transferTo(java.io.OutputStream.nullOutputStream());
            return HexFormat.of().formatHex(((DigestInputStream) in).getMessageDigest().digest());
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read " + file + ": " + e.getMessage(), e);
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException(e);
        }
    }
}
