package org.robustroute.app.cli;

import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.lang.management.MemoryPoolMXBean;
import java.lang.management.MemoryType;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.stream.Stream;
import org.robustroute.graph.BBox;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Progress;
import org.robustroute.graph.osm.OsmImporter;
import org.robustroute.terrain.SyntheticTerrain;
import org.robustroute.terrain.TerrainMerger;
import org.robustroute.terrain.TerrainParams;
import org.robustroute.terrain.TerrainPreprocessor;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/**
 * {@code robustroute bench preprocess}: the terrain merge on North Bayreuth (study box), and with {@code --large}
 * on a generated tiled raster of {@code --size}^2 pixels (run that one with {@code -Xmx1g} to show the streaming):
 * seconds, decoded megapixels per second, peak heap, nodes and edges, one JSON line each.
 */
@Command(name = "preprocess", mixinStandardHelpOptions = true,
        description = "Benchmark the terrain preprocessing; one JSON line per figure.")
public final class BenchPreprocessCommand implements Callable<Integer> {
    /** The complete-data box of the North Bayreuth extract (shared/data/PROVENANCE.md). */
    static final String NB_BOX = "11.4807,49.9721,11.6053,50.0470";

    @Option(names = "--data", description = "folder with the North Bayreuth data (default: ../shared/data)")
    Path data;

    @Range(min = 1, max = 100)
    @Option(names = "--runs", defaultValue = "2", description = "North Bayreuth runs (1 .. 100; the first is"
            + " cold; default ${DEFAULT-VALUE})")
    int runs;

    @Option(names = "--large", description = "also (or with --only-large: only) run a generated large raster")
    boolean large;

    @Option(names = "--only-large", description = "skip North Bayreuth")
    boolean onlyLarge;

    @Range(min = 100, max = 200_000)
    @Option(names = "--size", defaultValue = "20000", description = "generated raster width and height, pixels"
            + " (100 .. 200000; default ${DEFAULT-VALUE})")
    int size;

    @Range(min = 0.01, max = 1000, unit = "m")
    @Option(names = "--pixel", defaultValue = "0.5", description = "generated raster pixel size, metres (0.01"
            + " .. 1000 m; default ${DEFAULT-VALUE})")
    double pixel;

    @Range(min = 1, max = 10_000, unit = "m")
    @Option(names = "--spacing", description = "terrain grid spacing, metres (1 .. 10000 m; default:"
            + " config/terrain.yaml)")
    Double spacing;

    @Option(names = "--tmp", description = "folder for the generated rasters (default: a new temporary folder, deleted after)")
    Path tmp;

    @Option(names = "--reuse", description = "keep generated rasters of the right size found in --tmp")
    boolean reuse;

    @Mixin
    ConfigOption config;

    @Override
    public Integer call() throws IOException {
        ConfigSource cs = config.source();
        TerrainParams params = TerrainParams.load(cs);
        if (spacing != null) {
            params = params.withSpacing(spacing);
        }
        if (!onlyLarge) {
            Path dir = DataLocator.locate(data);
            Path osm = dir.resolve(DataLocator.OSM);
            for (int run = 1; run <= runs; run++) {
                long t0 = System.nanoTime();
                Graph roads = OsmImporter.importFile(osm, cs, Progress.NONE).graph();
                double importS = (System.nanoTime() - t0) / 1e9;
                TerrainParams p = params.withBbox(BBox.parse(NB_BOX));
                Measured m = measure(() -> TerrainPreprocessor.run(roads, osm, List.of(dir.resolve(DataLocator.DEM)),
                        List.of(dir.resolve(DataLocator.CLASSES)), p, Double.NaN, cs, Progress.NONE));
                print("north-bayreuth", run, m, importS, 0);
            }
        }
        if (large || onlyLarge) {
            Path dir = tmp != null ? Files.createDirectories(tmp) : Files.createTempDirectory("robustroute-bench");
            try {
                long t0 = System.nanoTime();
                ConsoleProgress progress = new ConsoleProgress(System.err);
                SyntheticTerrain.Result syn = SyntheticTerrain.write(dir, size, pixel, progress, reuse);
                progress.finishLine();
                double genS = (System.nanoTime() - t0) / 1e9;
                TerrainParams p = params.withBbox(syn.area());
                Measured m = measure(() -> TerrainPreprocessor.run(syn.roads(), null, List.of(syn.dem()),
                        List.of(syn.classes()), p, Double.NaN, cs, progress));
                progress.finishLine();
                print("generated-" + size + "x" + size, 1, m, Double.NaN, genS);
            } finally {
                if (tmp == null) {
                    try (Stream<Path> s = Files.walk(dir)) {
                        s.sorted(Comparator.reverseOrder()).forEach(f -> f.toFile().delete());
                    }
                }
            }
        }
        return 0;
    }

    private record Measured(TerrainMerger.MergeResult result, double seconds, double cpuSeconds, long peakSampled,
                            long poolPeaks, double load, long retained) {
    }

    private static Measured measure(java.util.function.Supplier<TerrainMerger.MergeResult> work) {
        System.gc();
        List<MemoryPoolMXBean> pools = ManagementFactory.getMemoryPoolMXBeans().stream()
                .filter(b -> b.getType() == MemoryType.HEAP).toList();
        pools.forEach(MemoryPoolMXBean::resetPeakUsage);
        long[] peak = {0};
        boolean[] stop = {false};
        Thread sampler = new Thread(() -> {
            while (!stop[0]) {
                peak[0] = Math.max(peak[0], ManagementFactory.getMemoryMXBean().getHeapMemoryUsage().getUsed());
                try {
                    Thread.sleep(10);
                } catch (InterruptedException e) {
                    return;
                }
            }
        }, "heap-sampler");
        sampler.setDaemon(true);
        sampler.start();
        java.lang.management.ThreadMXBean threads = ManagementFactory.getThreadMXBean();
        long c0 = threads.getCurrentThreadCpuTime();
        long t0 = System.nanoTime();
        TerrainMerger.MergeResult r = work.get();
        double s = (System.nanoTime() - t0) / 1e9;
        double cpu = (threads.getCurrentThreadCpuTime() - c0) / 1e9;
        stop[0] = true;
        try {
            sampler.join(1000);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        long poolPeaks = pools.stream().mapToLong(b -> b.getPeakUsage().getUsed()).sum();
        double load = ManagementFactory.getOperatingSystemMXBean().getSystemLoadAverage();
        // what stays live afterwards: the merged graph (the rasters are closed)
        System.gc();
        long retained = ManagementFactory.getMemoryMXBean().getHeapMemoryUsage().getUsed();
        return new Measured(r, s, cpu, peak[0], poolPeaks, load, retained);
    }

    private void print(String name, int run, Measured m, double importS, double generateS) {
        Graph g = m.result().graph();
        var rep = m.result().report();
        long maxHeap = Runtime.getRuntime().maxMemory();
        if (!Double.isNaN(importS)) {
            BenchJson.of("preprocess", "import_s").with("case", name).with("run", run).with("value", importS).print();
        }
        if (generateS > 0) {
            BenchJson.of("preprocess", "generate_s").with("case", name).with("value", generateS).print();
        }
        // wall time depends on what else runs on the machine: the thread's CPU time and the load are printed too
        BenchJson.of("preprocess", "terrain_s").with("case", name).with("run", run).with("value", m.seconds())
                .with("cpu_s", m.cpuSeconds()).with("load_average", m.load()).print();
        BenchJson.of("preprocess", "megapixels_per_s").with("case", name).with("run", run)
                .with("value", rep.pixelsDecoded() / 1e6 / m.seconds())
                .with("per_cpu_s", rep.pixelsDecoded() / 1e6 / m.cpuSeconds())
                .with("megapixels_decoded", rep.pixelsDecoded() / 1e6).print();
        BenchJson.of("preprocess", "peak_heap_mb").with("case", name).with("run", run)
                .with("value", m.peakSampled() / 1048576.0).with("pool_peaks_sum_mb", m.poolPeaks() / 1048576.0)
                .with("max_heap_mb", maxHeap / 1048576.0).with("retained_after_gc_mb", m.retained() / 1048576.0)
                .print();
        BenchJson.of("preprocess", "nodes").with("case", name).with("run", run).with("value", g.liveNodeCount())
                .with("terrain_nodes", rep.terrainNodes()).with("road_nodes", rep.roadNodes()).print();
        BenchJson.of("preprocess", "edges").with("case", name).with("run", run).with("value", g.liveEdgeCount())
                .with("terrain_edges", rep.terrainEdges()).with("link_edges", rep.linkEdges()).print();
    }
}
