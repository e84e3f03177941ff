package org.robustroute.app.cli;

import java.io.IOException;
import org.robustroute.graph.routing.EdgePath;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.graph.FastestWeighting;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphFile;
import org.robustroute.graph.RoadSpeeds;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.rules.RoadRules;
import org.robustroute.graph.rules.RuleVerdicts;
import org.robustroute.graph.rules.RulesWeighting;
import org.robustroute.robustness.config.VehicleLoader;
import org.robustroute.graph.osm.OsmImporter;
import org.robustroute.graph.osm.RoadConfig;
import org.robustroute.graph.routing.AlgorithmKind;
import org.robustroute.graph.routing.Router;
import org.robustroute.graph.routing.RoutingConfig;
import org.robustroute.graph.routing.Snap;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/**
 * {@code robustroute bench routing}: import time (with {@code --osm}), graph size, file size, load time, and per
 * algorithm the median and p90 query time and mean settled nodes over seeded random pairs or a pairs file.
 */
@Command(name = "routing", mixinStandardHelpOptions = true,
        description = "Benchmark import, graph file loading and point-to-point queries; one JSON line per figure.")
public final class BenchRoutingCommand implements Callable<Integer> {
    @Option(names = "--graph", description = "graph file to load; with --osm it is (re)written from the import")
    Path graph;

    @Option(names = "--osm", description = "OSM file: also time the import (warm JVM: second of two runs)")
    Path osm;

    @Range(min = 1, max = 1_000_000)
    @Option(names = "--pairs", defaultValue = "1000", description = "random origin-destination pairs (1 .."
            + " 1000000; default ${DEFAULT-VALUE})")
    int pairs;

    @Option(names = "--seed", defaultValue = "42", description = "seed of the random pairs (default ${DEFAULT-VALUE})")
    long seed;

    @Option(names = "--pairs-file", description = "CSV with columns id,lat1,lon1,lat2,lon2 instead of random pairs")
    Path pairsFile;

    @Mixin
    ConfigOption config;

    @Override
    public Integer call() throws IOException {
        ConfigSource cs = config.source();
        RoadSpeeds speeds = RoadConfig.load(cs);
        RoutingConfig rc = RoutingConfig.load(cs);
        if (graph == null && osm == null) {
            throw new DataException("bench routing needs --graph FILE.rrg, or --osm FILE to import first");
        }
        // the whole pairs file is read and checked before the import and the graph loads take their time
        List<BenchPairs.Line> pairLines = pairsFile != null ? BenchPairs.parse(pairsFile) : null;
        if (osm != null) {
            new OutputCheck().input("--osm", osm).input("--pairs-file", pairsFile).output("--graph", graph).check();
        }
        Path file = graph;
        if (osm != null) {
            OsmImporter.importFile(osm, cs, org.robustroute.graph.Progress.NONE);   // warm-up
            long t0 = System.nanoTime();
            Graph imported = OsmImporter.importFile(osm, cs, org.robustroute.graph.Progress.NONE).graph();
            double importS = (System.nanoTime() - t0) / 1e9;
            BenchJson.of("routing", "import_s").with("file", osm.getFileName().toString()).with("value", importS)
                    .print();
            if (file == null) {
                file = Files.createTempFile("bench-routing", ".rrg");
                file.toFile().deleteOnExit();
            }
            GraphFile.write(imported, file);
        }
        double[] loadMs = new double[5];
        Graph g = null;
        for (int i = 0; i < loadMs.length; i++) {
            long t0 = System.nanoTime();
            g = CliSupport.loadGraph(file);
            loadMs[i] = (System.nanoTime() - t0) / 1e6;
        }
        long bytes = Files.size(file);
        BenchJson.of("routing", "nodes").with("value", g.liveNodeCount()).print();
        BenchJson.of("routing", "edges").with("value", g.liveEdgeCount()).print();
        BenchJson.of("routing", "file_bytes_per_edge").with("value", (double) bytes / Math.max(1, g.liveEdgeCount()))
                .print();
        BenchJson.of("routing", "load_ms_median").with("runs", loadMs.length).with("value",
                BenchJson.quantile(loadMs, 0.5)).print();

        BenchJson.of("routing", "turn_copies").with("value", g.turnCopyCount()).print();
        BenchJson.of("routing", "rules").with("value", g.rules().ruleCount()).print();
        BenchJson.of("routing", "rule_bytes_per_edge").with("value", ruleBytes(g) / Math.max(1, g.liveEdgeCount()))
                .print();
        // the default vehicle's road rules bind every query, as they bind every route
        RuleVerdicts verdicts = new RuleVerdicts(g, VehicleLoader.load(cs, VehicleLoader.DEFAULT).roadRules());
        Weighting w = new RulesWeighting(new FastestWeighting(g, speeds, rc.topSpeedKmh(), rc.offRoadSpeedKmh()),
                verdicts);
        List<Snap[]> queries = pairLines != null ? BenchPairs.snap(pairLines, w, rc) : BenchPairs.random(w, pairs, seed, graph);
        for (AlgorithmKind kind : AlgorithmKind.values()) {
            Router router = new Router(w, kind.create(w, rc.activeLandmarks()));
            for (int i = 0; i < Math.min(200, queries.size()); i++) {      // JIT warm-up
                router.route(queries.get(i)[0], queries.get(i)[1]);
            }
            double[] ms = new double[queries.size()];
            long settled = 0;
            int found = 0;
            for (int i = 0; i < queries.size(); i++) {
                long t0 = System.nanoTime();
                EdgePath p = router.route(queries.get(i)[0], queries.get(i)[1]);
                ms[i] = (System.nanoTime() - t0) / 1e6;
                if (p != null) {
                    settled += p.visitedNodes();
                    found++;
                }
            }
            BenchJson.of("routing", "query_ms_median").with("algorithm", kind.cliName()).with("pairs", ms.length)
                    .with("value", BenchJson.quantile(ms, 0.5)).print();
            BenchJson.of("routing", "query_ms_p90").with("algorithm", kind.cliName()).with("pairs", ms.length)
                    .with("value", BenchJson.quantile(ms, 0.9)).print();
            BenchJson.of("routing", "settled_nodes_mean").with("algorithm", kind.cliName()).with("found", found)
                    .with("value", found == 0 ? 0.0 : (double) settled / found).print();
        }
        return 0;
    }

    /** @return bytes the road rules add to the graph: rule ids per edge, the rule table, the turn-copy index */
    static double ruleBytes(Graph g) {
        RoadRules r = g.rules();
        long strings = 0;
        for (String x : r.stringArray()) {
            strings += 4 + x.getBytes(java.nio.charset.StandardCharsets.UTF_8).length;
        }
        // the rule id array has one slot per explicit edge (grid edges carry none); per item: type 1, key 4,
        // value 4, condition 1, condition value 4, ref 8 bytes
        return 4.0 * g.ruleIdArray().length + 4.0 * (r.ruleCount() + 1) + 22.0 * r.itemCount() + strings
                + 8.0 * g.turnCopyCount();
    }
}
