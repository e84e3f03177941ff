package org.robustroute.app.cli;

import java.nio.file.Path;
import org.robustroute.graph.routing.EdgePath;
import java.util.List;
import java.util.concurrent.Callable;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.graph.FastestWeighting;
import org.robustroute.graph.Graph;
import org.robustroute.graph.RoadSpeeds;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.alt.Alternative;
import org.robustroute.graph.alt.AlternativeConfig;
import org.robustroute.graph.alt.AlternativeParams;
import org.robustroute.graph.alt.AlternativeRoutes;
import org.robustroute.graph.alt.AlternativeSet;
import org.robustroute.graph.osm.RoadConfig;
import org.robustroute.graph.routing.AlgorithmKind;
import org.robustroute.graph.routing.Router;
import org.robustroute.graph.routing.RoutingConfig;
import org.robustroute.graph.routing.Snap;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/**
 * {@code robustroute bench alternatives}: over seeded random origin-destination pairs (or a pairs file), the share
 * of pairs with at least one and at least two admissible alternatives, mean stretch and sharing of the
 * alternatives, and the median and p90 query time, at our defaults (or the given limits) and at GraphHopper's
 * (stretch 1.25, share 0.6, 3 paths), compared in the same run with a single bidirectional Dijkstra.
 */
@Command(name = "alternatives", mixinStandardHelpOptions = true,
        description = "Benchmark alternative routes against a single bidirectional Dijkstra; one JSON line per figure.")
public final class BenchAlternativesCommand implements Callable<Integer> {
    @Mixin
    GraphOption graph;

    @Range(min = 1, max = 1_000_000)
    @Option(names = "--pairs", defaultValue = "1000",
            description = "random origin-destination pairs (1 .. 1000000; default ${DEFAULT-VALUE})")
    int pairs;

    @Option(names = "--seed", defaultValue = "42", description = "seed of the random pairs (default ${DEFAULT-VALUE})")
    long seed;

    @Option(names = "--pairs-file", description = "CSV with columns id,lat1,lon1,lat2,lon2 instead of random pairs")
    Path pairsFile;

    @Range(min = 1, max = 10)
    @Option(names = "--max-stretch", description = "our setting's max stretch c (1 .. 10; default "
            + AlternativeParams.DEFAULT_MAX_STRETCH + ")")
    Double maxStretch;

    @Range(min = 0, max = 1)
    @Option(names = "--max-share", description = "our setting's max share gamma (0 .. 1; default "
            + AlternativeParams.DEFAULT_MAX_SHARE + ")")
    Double maxShare;

    @Option(names = "--ranking", description = "candidate order for both settings: PLATEAU (default) or COST")
    AlternativeParams.Ranking ranking;

    @Mixin
    ConfigOption config;

    @Override
    public Integer call() {
        if (pairs < 1) {
            throw new DataException("--pairs must be at least 1, got " + pairs);
        }
        ConfigSource cs = config.source();
        AlternativeParams ours = AlternativeConfig.load(cs);
        try {
            if (maxStretch != null) {
                ours = ours.withMaxStretch(maxStretch);
            }
            if (maxShare != null) {
                ours = ours.withMaxShare(maxShare);
            }
        } catch (IllegalArgumentException e) {
            throw new DataException("--max-stretch / --max-share: " + e.getMessage());
        }
        AlternativeParams gh = AlternativeParams.graphHopper();
        if (ranking != null) {
            ours = ours.withRanking(ranking);
            gh = gh.withRanking(ranking);
        }
        RoadSpeeds speeds = RoadConfig.load(cs);
        RoutingConfig rc = RoutingConfig.load(cs);
        List<BenchPairs.Line> pairLines = pairsFile != null ? BenchPairs.parse(pairsFile) : null;
        Graph g = graph.load();
        FastestWeighting w = new FastestWeighting(g, speeds, rc.topSpeedKmh(), rc.offRoadSpeedKmh());
        List<Snap[]> queries = pairLines != null ? BenchPairs.snap(pairLines, w, rc) : BenchPairs.random(w, pairs, seed, graph.file());
        BenchJson.of("alternatives", "graph").with("nodes", g.liveNodeCount()).with("edges", g.liveEdgeCount())
                .with("pairs", queries.size()).with("seed", seed).print();

        String oursName = maxStretch == null && maxShare == null ? "defaults" : "custom";
        Router router = new Router(w, AlgorithmKind.BIDIJKSTRA);
        Stats[] settings = {new Stats(oursName, new AlternativeRoutes(w, ours), w, queries.size()),
                new Stats("graphhopper", new AlternativeRoutes(w, gh), w, queries.size())};
        int warm = Math.min(200, queries.size());
        for (int i = 0; i < warm; i++) {
            router.route(queries.get(i)[0], queries.get(i)[1]);
            for (Stats st : settings) {
                st.alt.find(queries.get(i)[0], queries.get(i)[1]);
            }
        }
        // the three queries of a pair run back to back, in rotating order, so that they meet the same machine load
        double[] biMs = new double[queries.size()];
        long biSettled = 0;
        int found = 0;
        for (int i = 0; i < queries.size(); i++) {
            Snap a = queries.get(i)[0];
            Snap b = queries.get(i)[1];
            boolean routable = false;
            for (int k = 0; k < 3; k++) {
                int which = (i + k) % 3;
                if (which == 0) {
                    long t0 = System.nanoTime();
                    EdgePath p = router.route(a, b);
                    biMs[i] = (System.nanoTime() - t0) / 1e6;
                    routable = p != null;
                    biSettled += p != null ? p.visitedNodes() : 0;
                } else {
                    Stats st = settings[which - 1];
                    long t0 = System.nanoTime();
                    AlternativeSet set = st.alt.find(a, b);
                    st.ms[i] = (System.nanoTime() - t0) / 1e6;
                    st.add(i, set);
                }
            }
            found += routable ? 1 : 0;
            for (Stats st : settings) {
                if (st.reachable[i] != routable) {
                    throw new IllegalStateException("pair " + i + ": alternatives and bidirectional Dijkstra "
                            + "disagree on reachability");
                }
            }
        }
        double biMedian = BenchJson.quantile(biMs, 0.5);
        double biP90 = BenchJson.quantile(biMs, 0.9);
        BenchJson.of("alternatives", "bidijkstra_query_ms").with("pairs", queries.size()).with("routable", found)
                .with("median", biMedian).with("p90", biP90)
                .with("settled_nodes_mean", found == 0 ? 0.0 : (double) biSettled / found).print();
        for (Stats st : settings) {
            st.print(biMedian, biP90);
        }
        return 0;
    }

    /** Figures of one setting, summed over the pairs. */
    private static final class Stats {
        final String name;
        final AlternativeRoutes alt;
        final AlternativeParams params;
        final Weighting weighting;
        final double[] ms;
        final boolean[] reachable;
        int found;
        int withOne;
        int withTwo;
        int routes;
        int inadmissible;
        double stretchSum;
        double shareSum;
        double maxSeenStretch;
        long settled;
        long localSearches;
        long candidates;
        long checked;
        long loops;
        long sharing;
        long local;

        Stats(String name, AlternativeRoutes alt, Weighting weighting, int pairs) {
            this.name = name;
            this.alt = alt;
            this.weighting = weighting;
            this.params = alt.params();
            this.ms = new double[pairs];
            this.reachable = new boolean[pairs];
        }

        void add(int i, AlternativeSet set) {
            reachable[i] = set.found();
            if (!set.found()) {
                return;
            }
            found++;
            settled += set.settledNodes();
            localSearches += set.localSearches();
            candidates += set.candidates();
            checked += set.checked();
            loops += set.rejectedLoop();
            sharing += set.rejectedSharing();
            local += set.rejectedLocal();
            withOne += set.alternativeCount() >= 1 ? 1 : 0;
            withTwo += set.alternativeCount() >= 2 ? 1 : 0;
            List<EdgePath> paths = set.routes().stream().map(Alternative::path).toList();
            // the limits are checked from the returned edges, not from the figures the algorithm reports
            boolean[] bad = AdmissibilityCheck.inadmissible(weighting, paths, params);
            for (int k = 1; k < set.routes().size(); k++) {
                Alternative a = set.routes().get(k);
                routes++;
                stretchSum += a.stretch();
                shareSum += a.sharingWithBest();
                maxSeenStretch = Math.max(maxSeenStretch, a.stretch());
                if (bad[k] || (params.requireLocalOptimality() && !a.locallyOptimal())) {
                    inadmissible++;
                }
            }
        }

        void print(double biMedian, double biP90) {
            double median = BenchJson.quantile(ms, 0.5);
            double p90 = BenchJson.quantile(ms, 0.9);
            double n = Math.max(1, found);
            BenchJson.of("alternatives", "success").with("setting", name).with("ranking", params.ranking().name())
                    .with("max_stretch", params.maxStretch()).with("max_share", params.maxShare())
                    .with("max_routes", params.maxRoutes()).with("routable", found)
                    .with("share_with_1_alternative", withOne / n).with("share_with_2_alternatives", withTwo / n)
                    .print();
            BenchJson.of("alternatives", "quality").with("setting", name).with("alternatives", routes)
                    .with("mean_stretch", routes == 0 ? Double.NaN : stretchSum / routes)
                    .with("max_stretch_seen", maxSeenStretch)
                    .with("mean_sharing_with_best", routes == 0 ? Double.NaN : shareSum / routes)
                    .with("inadmissible", inadmissible).print();
            BenchJson.of("alternatives", "query_ms").with("setting", name).with("median", median).with("p90", p90)
                    .with("ratio_to_bidijkstra_median", median / biMedian).with("ratio_to_bidijkstra_p90", p90 / biP90)
                    .with("settled_nodes_mean", settled / n).with("t_test_searches_mean", localSearches / n).print();
            BenchJson.of("alternatives", "candidates").with("setting", name).with("candidates_mean", candidates / n)
                    .with("fully_checked_mean", checked / n).with("rejected_loop_mean", loops / n)
                    .with("rejected_sharing_mean", sharing / n).with("rejected_t_test_mean", local / n).print();
        }
    }
}
