package org.robustroute.app.cli;

import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.lang.management.MemoryPoolMXBean;
import java.lang.management.MemoryType;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.robustroute.graph.BBox;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.graph.FastestWeighting;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphFile;
import org.robustroute.graph.Progress;
import org.robustroute.graph.osm.OsmImporter;
import org.robustroute.graph.osm.RoadConfig;
import org.robustroute.graph.routing.AlgorithmKind;
import org.robustroute.graph.routing.EdgePath;
import org.robustroute.graph.routing.LandmarkConfig;
import org.robustroute.graph.routing.Landmarks;
import org.robustroute.graph.routing.Router;
import org.robustroute.graph.routing.RoutingConfig;
import org.robustroute.graph.routing.Snap;
import org.robustroute.terrain.TerrainMerger;
import org.robustroute.terrain.TerrainParams;
import org.robustroute.terrain.TerrainPreprocessor;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/**
 * {@code robustroute bench scale}: merged graphs of growing area from the shared SRTM tiles, the North Bayreuth
 * class raster (ground it does not cover gets {@code --default-class}) and the OSM roads. Per area one JSON line:
 * grid cells, graph bytes per cell in memory and on disk, preprocessing time and peak heap, load time, and per
 * algorithm the median query time and mean settled nodes over seeded random pairs.
 */
@Command(name = "scale", mixinStandardHelpOptions = true,
        description = "Benchmark graph size, preprocessing, loading and queries over growing areas; one JSON line"
                + " per area.")
public final class BenchScaleCommand implements Callable<Integer> {
    /** The shared SRTM tiles that hold the North Bayreuth area and 25 km around it. */
    static final List<String> SRTM_TILES = List.of("N49E011.hgt.zip", "N50E011.hgt.zip");
    /** Centre of the complete-data box of the North Bayreuth extract (shared/data/PROVENANCE.md), degrees. */
    private static final double CENTRE_LON = (11.4807 + 11.6053) / 2;
    private static final double CENTRE_LAT = (49.9721 + 50.0470) / 2;

    @Option(names = "--data", description = "folder with the North Bayreuth data and SRTM tiles (default: ../shared/data)")
    Path data;

    @Range(min = 1, max = 100_000, unit = "km2")
    @Option(names = "--areas", split = ",", defaultValue = "74,540,2500",
            description = "areas to build, km2: squares about the study box's centre (1 .. 100000 km2 each;"
                    + " default ${DEFAULT-VALUE})")
    List<Double> areas = new ArrayList<>();

    @Range(min = 1, max = 10_000, unit = "m")
    @Option(names = "--spacing", description = "terrain grid spacing, metres (1 .. 10000 m; default:"
            + " config/terrain.yaml)")
    Double spacing;

    @Range(min = 0, max = 255)
    @Option(names = "--default-class", defaultValue = "3",
            description = "LAS class of ground no class raster covers (0 .. 255; default ${DEFAULT-VALUE}, low"
                    + " vegetation)")
    int defaultClass;

    @Range(min = 1, max = 1_000_000)
    @Option(names = "--pairs", defaultValue = "100", description = "seeded random node pairs per area (1 .. 1000000;"
            + " default ${DEFAULT-VALUE})")
    int pairs;

    @Option(names = "--seed", defaultValue = "42", description = "seed of the pairs (default ${DEFAULT-VALUE})")
    long seed;

    @Option(names = "--algorithms", split = ",", defaultValue = "bidijkstra,alt,bialt",
            description = "algorithms to time (default ${DEFAULT-VALUE})")
    List<String> algorithms = new ArrayList<>();

    @Option(names = "--tmp", description = "folder for the graph files (default: a temporary folder; files deleted)")
    Path tmp;

    @Option(names = "--reuse", description = "load the graph file of an area already in --tmp instead of building it"
            + " again (no preprocessing figures then)")
    boolean reuse;

    @Range(min = 0, max = 64)
    @Option(names = "--landmarks", description = "compute the landmarks again after loading, this many (0 .. 64; 0:"
            + " none), on the metric of routing.yaml, and time it (default: the graph file's)")
    Integer landmarks;

    @Option(names = "--representation", defaultValue = "grid", description = "how the terrain is stored: grid (the"
            + " implicit grid) or edges (one record per terrain edge, as before; default ${DEFAULT-VALUE})")
    String representation;

    @Mixin
    ConfigOption config;

    @Override
    public Integer call() throws IOException {
        ConfigSource cs = config.source();
        List<AlgorithmKind> kinds = new ArrayList<>();
        for (String a : algorithms) {
            try {
                kinds.add(AlgorithmKind.parse(a.trim()));
            } catch (IllegalArgumentException e) {
                throw new DataException("--algorithms: " + e.getMessage());
            }
        }
        for (double km2 : areas) {
            if (!(km2 > 0)) {
                throw new DataException("--areas: " + km2 + " is not a positive area in km2");
            }
        }
        TerrainMerger.Representation stored = switch (representation) {
            case "grid" -> TerrainMerger.Representation.GRID;
            case "edges" -> TerrainMerger.Representation.EDGE_RECORDS;
            default -> throw new DataException("--representation: '" + representation + "' is neither grid nor edges");
        };
        if (reuse && tmp == null) {
            throw new DataException("--reuse needs --tmp DIR, the folder that keeps the graph files");
        }
        Path dir = DataLocator.locate(data);
        List<Path> dem = new ArrayList<>();
        for (String t : SRTM_TILES) {
            Path f = dir.resolve(t);
            if (!Files.isRegularFile(f)) {
                throw new DataException("bench scale needs the SRTM tile " + f + " (see shared/data/PROVENANCE.md)");
            }
            dem.add(f);
        }
        TerrainParams params = TerrainParams.load(cs);
        if (spacing != null) {
            params = params.withSpacing(spacing);
        }
        Path osm = dir.resolve(DataLocator.OSM);
        Graph roads = OsmImporter.importFile(osm, cs, Progress.NONE).graph();
        Path out = tmp != null ? Files.createDirectories(tmp) : Files.createTempDirectory("robustroute-scale");
        for (double km2 : areas) {
            Path file = out.resolve(String.format(Locale.ROOT, "scale-%.0f%s.rrg", km2,
                    stored == TerrainMerger.Representation.GRID ? "" : "-edges"));
            try {
                if (reuse && Files.isRegularFile(file)) {
                    checkSpacing(file, params.spacingM());
                    BenchJson line = BenchJson.of("scale", "area").with("area_km2", km2)
                            .with("spacing_m", params.spacingM()).with("representation", representation)
                            .with("reused", true);
                    loadAndQuery(file, cs, kinds, line, Double.NaN);
                } else {
                    measure(km2, roads, osm, dem, params.withBbox(square(km2)), dir, cs, file, kinds, stored);
                }
            } finally {
                if (tmp == null) {
                    Files.deleteIfExists(file);
                }
            }
        }
        if (tmp == null) {
            Files.deleteIfExists(out);
        }
        return 0;
    }

    /** Refuses to reuse a graph file built at another grid spacing than this run's. */
    private static void checkSpacing(Path file, double spacingM) {
        String kept = GraphFile.readHeader(file).metadata().get("terrain.spacing_m");
        double keptM;
        try {
            keptM = kept == null ? Double.NaN : Double.parseDouble(kept);
        } catch (NumberFormatException e) {
            keptM = Double.NaN;
        }
        if (keptM != spacingM) {
            throw new DataException("--reuse: " + file + " was built at a grid spacing of " + kept + " m, this run asks"
                    + " for " + spacingM + " m; delete the file or run without --reuse");
        }
    }

    /** @return a square of the area about the study box's centre, degrees */
    static BBox square(double km2) {
        double halfM = Math.sqrt(km2) * 1000 / 2;
        double dLat = halfM / org.robustroute.graph.GeoMath.metresPerDegreeLat();
        double dLon = halfM / org.robustroute.graph.GeoMath.metresPerDegreeLon(CENTRE_LAT);
        return new BBox(CENTRE_LON - dLon, CENTRE_LAT - dLat, CENTRE_LON + dLon, CENTRE_LAT + dLat);
    }

    private void measure(double km2, Graph roads, Path osm, List<Path> dem, TerrainParams p, Path dir,
                         ConfigSource cs, Path file, List<AlgorithmKind> kinds,
                         TerrainMerger.Representation stored) {
        BenchJson line = BenchJson.of("scale", "area").with("area_km2", km2).with("spacing_m", p.spacingM())
                .with("representation", representation);
        ConsoleProgress console = new ConsoleProgress(System.err);
        PhaseTimes progress;
        long[] heap = new long[1];
        double preprocessS;
        double share;
        String grid;
        Graph built;
        try {
            System.gc();
            List<MemoryPoolMXBean> pools = heapPools();
            pools.forEach(MemoryPoolMXBean::resetPeakUsage);
            long t0 = System.nanoTime();
            progress = new PhaseTimes(console);
            TerrainPreprocessor.Outcome o = TerrainPreprocessor.run(roads, osm, dem,
                    List.of(dir.resolve(DataLocator.CLASSES)), p, Double.NaN, null, defaultClass, cs, progress,
                    stored);
            built = o.merge().graph();
            GraphFile.write(built, file, progress);
            preprocessS = (System.nanoTime() - t0) / 1e9;
            progress.finish();
            heap[0] = pools.stream().mapToLong(b -> b.getPeakUsage().getUsed()).sum();
            share = o.defaultClassShare();
            grid = built.metadata().get("terrain.grid");
        } catch (OutOfMemoryError e) {
            console.finishLine();
            line.with("error", "out of memory while preprocessing (max heap "
                    + Runtime.getRuntime().maxMemory() / 1048576 + " MB)").print();
            return;
        }
        console.finishLine();
        long cells = cells(grid);
        int terrainNodes = built.countNodes(org.robustroute.graph.NodeKind.TERRAIN);
        int nodes = built.liveNodeCount();
        int edges = built.liveEdgeCount();
        built = null;
        line.with("cells", cells).with("terrain_nodes", terrainNodes).with("nodes", nodes).with("edges", edges)
                .with("default_class", defaultClass).with("default_class_share", share)
                .with("preprocess_s", preprocessS).with("peak_heap_mb", heap[0] / 1048576.0);
        progress.seconds().forEach((phase, sec) -> line.with(PhaseTimes.field(phase), sec));
        progress.cpuSeconds().forEach((phase, sec) -> line.with(PhaseTimes.cpuField(phase), sec));
        loadAndQuery(file, cs, kinds, line, cells);
    }

    /**
     * Loads the graph file three times (median time and heap it takes), recomputes the landmarks when
     * {@code --landmarks} says so, times the queries and prints the line.
     *
     * @param cells grid cells of the area, NaN: read from the graph's metadata
     */
    private void loadAndQuery(Path file, ConfigSource cs, List<AlgorithmKind> kinds, BenchJson line, double cells) {
        long fileBytes;
        try {
            fileBytes = Files.size(file);
        } catch (IOException e) {
            throw new DataException("cannot read the size of " + file + ": " + e.getMessage(), e);
        }
        // memory: live heap with the loaded graph minus live heap without it
        System.gc();
        long before = usedHeap();
        double[] loadMs = new double[3];
        Graph g = null;
        for (int i = 0; i < loadMs.length; i++) {
            g = null;
            System.gc();
            long t0 = System.nanoTime();
            g = GraphFile.read(file);
            loadMs[i] = (System.nanoTime() - t0) / 1e6;
        }
        System.gc();
        long graphBytes = usedHeap() - before;
        double c = Double.isNaN(cells) ? cells(g.metadata().get("terrain.grid")) : cells;
        if (Double.isNaN(cells)) {
            line.with("cells", (long) c).with("terrain_nodes", g.countNodes(org.robustroute.graph.NodeKind.TERRAIN))
                    .with("nodes", g.liveNodeCount()).with("edges", g.liveEdgeCount());
        }
        line.with("max_heap_mb", Runtime.getRuntime().maxMemory() / 1048576.0)
                .with("file_bytes", fileBytes).with("file_bytes_per_cell", fileBytes / c)
                .with("memory_bytes_per_cell", graphBytes / c)
                .with("load_ms_median", BenchJson.quantile(loadMs, 0.5));
        if (landmarks != null) {
            LandmarkConfig lc = LandmarkConfig.load(cs);
            long t0 = System.nanoTime();
            g.attachLandmarks(landmarks == 0 ? null : Landmarks.compute(g, lc.speeds(), landmarks, Progress.NONE));
            line.with("landmarks_recomputed_s", (System.nanoTime() - t0) / 1e9);
        }
        org.robustroute.graph.TerrainCells grid = g.terrainCells();
        line.with("grid_bytes_per_cell", grid == null ? 0.0 : (double) grid.bytes() / grid.cellCount())
                .with("explicit_edges", g.explicitEdgeCount());
        Landmarks lm = g.landmarks();
        line.with("landmarks", lm == null ? 0 : lm.count())
                .with("landmark_bytes_per_cell", lm == null ? 0.0 : 4.0 * lm.distanceCount() / c);
        queries(g, file, cs, kinds, line);
        if (lm != null) {
            // the heap copy the landmark searches made of the distances they read (LandmarkColumns)
            line.with("landmark_copy_bytes_per_cell_after_queries", lm.copiedBytes() / c);
        }
        line.print();
    }

    private void queries(Graph g, Path file, ConfigSource cs, List<AlgorithmKind> kinds, BenchJson line) {
        RoutingConfig rc = RoutingConfig.load(cs);
        FastestWeighting w = new FastestWeighting(g, RoadConfig.load(cs), rc.topSpeedKmh(), rc.offRoadSpeedKmh());
        List<Snap[]> q = BenchPairs.random(w, pairs, seed, file);
        double[] medians = new double[kinds.size()];
        double[] settledMeans = new double[kinds.size()];
        for (int a = 0; a < kinds.size(); a++) {
            AlgorithmKind kind = kinds.get(a);
            org.robustroute.graph.routing.RoutingAlgorithm alg = kind.create(w, rc.activeLandmarks());
            Router router = new Router(w, alg);
            for (int i = 0; i < Math.min(20, q.size()); i++) {      // JIT warm-up
                router.route(q.get(i)[0], q.get(i)[1]);
            }
            double[] ms = new double[q.size()];
            long settled = 0;
            int found = 0;
            for (int i = 0; i < q.size(); i++) {
                long t0 = System.nanoTime();
                EdgePath path = router.route(q.get(i)[0], q.get(i)[1]);
                ms[i] = (System.nanoTime() - t0) / 1e6;
                if (path != null) {
                    settled += path.visitedNodes();
                    found++;
                }
            }
            String k = kind.cliName();
            if (alg instanceof org.robustroute.graph.routing.LandmarkAStar alt) {
                line.with(k + "_uses_landmarks", alt.usesLandmarks());
            } else if (alg instanceof org.robustroute.graph.routing.BidirectionalLandmarkAStar bialt) {
                line.with(k + "_uses_landmarks", bialt.usesLandmarks());
            }
            medians[a] = BenchJson.quantile(ms, 0.5);
            settledMeans[a] = found == 0 ? 0.0 : (double) settled / found;
            line.with(k + "_query_ms_median", medians[a]).with(k + "_settled_mean", settledMeans[a])
                    .with(k + "_found", found);
        }
        // the yardstick: speed-up and settled share against bidirectional Dijkstra when it ran too
        int ref = kinds.indexOf(AlgorithmKind.BIDIJKSTRA);
        for (int a = 0; ref >= 0 && a < kinds.size(); a++) {
            if (a != ref) {
                String k = kinds.get(a).cliName();
                line.with(k + "_speedup_vs_bidijkstra", medians[ref] / medians[a])
                        .with(k + "_settled_share_of_bidijkstra", settledMeans[ref] == 0 ? Double.NaN
                                : settledMeans[a] / settledMeans[ref]);
            }
        }
    }

    private static long cells(String grid) {
        if (grid == null) {
            return 1;
        }
        String[] f = grid.split("x");
        return Long.parseLong(f[0]) * Long.parseLong(f[1]);
    }

    private static List<MemoryPoolMXBean> heapPools() {
        return ManagementFactory.getMemoryPoolMXBeans().stream().filter(b -> b.getType() == MemoryType.HEAP)
                .toList();
    }

    private static long usedHeap() {
        return ManagementFactory.getMemoryMXBean().getHeapMemoryUsage().getUsed();
    }
}
