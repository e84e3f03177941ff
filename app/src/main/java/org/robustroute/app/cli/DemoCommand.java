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
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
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
import org.robustroute.graph.Weighting;
import org.robustroute.graph.alt.Alternative;
import org.robustroute.graph.alt.AlternativeParams;
import org.robustroute.graph.alt.AlternativeRoutes;
import org.robustroute.graph.alt.AlternativeSet;
import org.robustroute.robustness.sim.EdgeLocator;
import org.robustroute.robustness.sim.RoadblockSimulator;
import org.robustroute.robustness.sim.RouteStatistics;
import org.robustroute.robustness.sim.SimulationConfig;
import org.robustroute.robustness.sim.SimulationRun;
import org.robustroute.robustness.sim.SimulationSettings;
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

    @Option(names = "--gui", description = "open the desktop application on the demo graph when done")
    boolean gui;

    @Override
    public Integer call() throws IOException, InterruptedException {
        Path dir = DataLocator.locate(data);
        Files.createDirectories(out);
        ConfigSource cs = config != null ? new ConfigSource(config) : ConfigSource.defaults();
        RoadSpeeds speeds = RoadConfig.load(cs);
        RoutingConfig rc = RoutingConfig.load(cs);
        ConsoleProgress progress = new ConsoleProgress(System.err);

        Path graphFile = out.resolve("north-bayreuth.rrg");
        Graph g = DemoGraph.loadOrBuild(dir, graphFile, speeds, cs, progress);
        System.out.println("graph " + graphFile + ":");
        System.out.print(GraphInfo.describe(g));

        Weighting w = new FastestWeighting(g, speeds, rc.topSpeedKmh(), rc.offRoadSpeedKmh());
        LocationIndex index = new LocationIndex(g);
        Snap from = RouteCommand.snap(index, w, "start", START, rc);
        Snap to = RouteCommand.snap(index, w, "destination", DESTINATION, rc);

        AlternativeSet set = new AlternativeRoutes(w, AlternativeParams.defaults()).find(from, to);
        if (!set.found()) {
            throw new org.robustroute.graph.DataException("demo: no route across the Roter Main in " + graphFile
                    + "; delete the file to rebuild it");
        }
        System.out.printf(Locale.ROOT, "%nroutes from %s (north-east of the Roter Main) to %s (south-west), %s:%n",
                START, DESTINATION, w.name());
        List<org.robustroute.graph.routing.Path> paths = new ArrayList<>();
        List<String> labels = new ArrayList<>();
        for (int i = 0; i < set.routes().size(); i++) {
            Alternative alt = set.routes().get(i);
            String label = i == 0 ? "fastest" : "alternative " + i;
            System.out.printf(Locale.ROOT, "%n%s: %s, %s, stretch %.3f, sharing with fastest %.0f %%%n", label,
                    CliSupport.formatLength(alt.lengthM()), CliSupport.formatDuration(alt.timeS()), alt.stretch(),
                    100 * alt.sharingWithBest());
            System.out.print(RouteDescription.format(alt.path()));
            System.out.println("    crosses the river on: " + bridges(alt.path()));
            paths.add(alt.path());
            labels.add(label);
        }

        SimulationSettings settings = SimulationConfig.load(cs);
        RoadblockSimulator sim = new RoadblockSimulator(w, new EdgeLocator(index), settings);
        SimulationRun run = sim.simulate(paths, progress);
        progress.finishLine();
        System.out.printf(Locale.ROOT, "%nroadblock simulation (%s model):%n", settings.model());
        List<Map<String, Object>> figures = new ArrayList<>();
        for (int i = 0; i < paths.size(); i++) {
            RouteStatistics st = run.routes().get(i).statistics();
            System.out.printf(Locale.ROOT, "    %-14s %4d blocks: mean %s, P90 %s, worst %s, cut %.0f %%, "
                            + "re-routability %.2f%n", labels.get(i), st.points(), CliSupport.formatDuration(st.mean()),
                    CliSupport.formatDuration(st.p90()), CliSupport.formatDuration(st.maxFinite()),
                    100 * st.cutShare(), st.reroutability());
            Map<String, Object> f = new LinkedHashMap<>();
            f.put("penalty_mean_s", st.mean());
            f.put("penalty_p90_s", st.p90());
            f.put("penalty_max_s", st.maxFinite());
            f.put("cut_share", st.cutShare());
            f.put("reroutability", st.reroutability());
            figures.add(f);
        }
        Path geojson = out.resolve("routes.geojson");
        Path gpx = out.resolve("routes.gpx");
        RouteExports.write(RouteExports.of(paths, labels, figures), geojson, gpx);
        System.out.println("\nwrote " + geojson + ", " + gpx);
        if (gui) {
            GuiCommand.openAndWait(graphFile);
        }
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
