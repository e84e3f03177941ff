package org.robustroute.app.cli;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.Graph;
import org.robustroute.graph.RoadSpeeds;
import org.robustroute.graph.osm.RoadConfig;
import org.robustroute.robustness.Conditions;
import org.robustroute.robustness.ConditionsWeighting;
import org.robustroute.robustness.config.WeatherLoader;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/**
 * {@code robustroute bench weighting}: how long a weather change costs (building a {@link ConditionsWeighting}
 * over a graph, with and without threats) and how fast its {@code weight()} reads are.
 */
@Command(name = "weighting", mixinStandardHelpOptions = true,
        description = "Benchmark building the conditions weighting per weather and reading its edge weights.")
public final class BenchWeightingCommand implements Callable<Integer> {
    @Mixin
    GraphOption graph;

    @Option(names = "--vehicle", description = "vehicle name or YAML file (default radar-truck)")
    String vehicle;

    @Option(names = "--weather", arity = "1..*", description = "weather presets or files to build, in order "
            + "(default: dry-summer after-rain frozen)")
    List<String> weathers = new ArrayList<>(List.of("dry-summer", "after-rain", "frozen"));

    @Option(names = "--threats", description = "GeoJSON threats: also time the exposure precomputation")
    Path threats;

    @Range(min = 1, max = 100)
    @Option(names = "--rounds", defaultValue = "3", description = "builds per weather; the best is reported "
            + "(1 .. 100; default ${DEFAULT-VALUE})")
    int rounds;

    @Mixin
    ConfigOption config;

    @Override
    public Integer call() {
        if (rounds < 1) {
            throw new IllegalArgumentException("--rounds must be at least 1");
        }
        ConfigSource cs = config.source();
        Graph g = graph.load();
        RoadSpeeds speeds = RoadConfig.load(cs);
        Conditions base = Conditions.load(cs, vehicle, null, null);
        ConditionsWeighting last = null;
        for (String w : weathers) {
            Conditions c = base.withWeather(WeatherLoader.load(cs, w));
            double best = Double.MAX_VALUE;
            for (int r = 0; r < rounds; r++) {
                long t0 = System.nanoTime();
                last = new ConditionsWeighting(g, speeds, c);
                best = Math.min(best, (System.nanoTime() - t0) / 1e6);
            }
            int open = 0;
            for (int e = 0; e < g.edgeCount(); e++) {
                if (g.isEdge(e) && last.weight(e) < Double.POSITIVE_INFINITY) {
                    open++;
                }
            }
            BenchJson.of("weighting", "build_ms").with("value", best).with("weather", c.weather().name())
                    .with("edges", g.liveEdgeCount()).with("open_edges", open).print();
        }
        if (threats != null) {
            Conditions c = Conditions.load(cs, vehicle, weathers.get(0), threats);
            double best = Double.MAX_VALUE;
            for (int r = 0; r < rounds; r++) {
                long t0 = System.nanoTime();
                last = new ConditionsWeighting(g, speeds, c);
                best = Math.min(best, (System.nanoTime() - t0) / 1e6);
            }
            int exposed = 0;
            for (int e = 0; e < g.edgeCount(); e++) {
                if (g.isEdge(e) && last.exposureProbability(e) < 1) {
                    exposed++;
                }
            }
            BenchJson.of("weighting", "build_with_threats_ms").with("value", best)
                    .with("threats", c.threats().points().size() + c.threats().zones().size())
                    .with("exposed_edges", exposed).print();
        }
        // weight() reads over every edge id (an id without an edge is a read like any other), ten passes after one
        // warm-up pass
        double sum = 0;
        for (int e = 0; e < g.edgeCount(); e++) {
            sum += Math.min(last.weight(e), 1e9);
        }
        long t0 = System.nanoTime();
        for (int pass = 0; pass < 10; pass++) {
            for (int e = 0; e < g.edgeCount(); e++) {
                sum += Math.min(last.weight(e), 1e9);
            }
        }
        double ns = (System.nanoTime() - t0) / (10.0 * g.edgeCount());
        BenchJson.of("weighting", "weight_read_ns").with("value", ns).with("checksum", sum > 0).print();
        return 0;
    }
}
