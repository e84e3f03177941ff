package org.robustroute.bench;

import com.graphhopper.GraphHopper;
import com.graphhopper.config.Profile;
import com.graphhopper.util.Constants;
import com.graphhopper.util.GHUtility;
import com.graphhopper.util.TurnCostsConfig;
import com.sun.management.OperatingSystemMXBean;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.lang.management.ManagementFactory;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.stream.Stream;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Progress;
import org.robustroute.graph.osm.OsmImporter;

/**
 * Times, in one JVM, the warm import of one OSM file by RobustRoute ({@link OsmImporter}, the road graph without
 * terrain, as {@code robustroute preprocess} reads it) and by GraphHopper (its car or truck profile with the turn
 * restrictions, no CH or LM preparation, graph in memory). Both include everything from the
 * file to a routable graph: reading, edge building, the removal of small subnetworks. Warm-up imports of both come
 * first, then the timed imports alternate (which goes first flips every run) so that both see the same machine
 * load. Prints one JSON line and one line for people: medians of the wall time and of the process' CPU time (on
 * a machine shared with other work the CPU time is the steadier figure).
 */
public final class ImportComparison {
    private static final List<String> PROFILES = List.of("car", "truck");

    private ImportComparison() {
    }

    /**
     * @param args {@code --osm FILE} (required), {@code --runs N} timed runs of each (default 7),
     *             {@code --warmup N} untimed runs of each first (default 3), {@code --gh-profile car|truck}
     *             GraphHopper's car profile (car access and speed, turn restrictions of motorcars) or its truck
     *             profile (also hgv access and the weight, height and width limits; default car)
     */
    public static void main(String[] args) throws IOException {
        Path osm = null;
        int runs = 7;
        int warmup = 3;
        String profile = "car";
        for (int i = 0; i < args.length; i++) {
            String a = args[i];
            if (i + 1 >= args.length) {
                usage("option " + a + " needs a value");
            }
            switch (a) {
                case "--osm" -> osm = Path.of(args[++i]);
                case "--runs" -> runs = positive(a, args[++i]);
                case "--warmup" -> warmup = Integer.parseInt(args[++i]);
                case "--gh-profile" -> profile = args[++i];
                default -> usage("unknown option " + a);
            }
        }
        if (!PROFILES.contains(profile)) {
            usage("--gh-profile is car or truck, not " + profile);
        }
        if (osm == null || !Files.isRegularFile(osm)) {
            usage(osm == null ? "--osm FILE is required" : "no such file: " + osm);
        }
        Path tmp = Files.createTempDirectory("rr-bench-gh");
        try {
            run(osm, runs, warmup, profile, tmp);
        } finally {
            deleteTree(tmp);
        }
    }

    private static void run(Path osm, int runs, int warmup, String profile, Path tmp) {
        for (int i = 0; i < warmup; i++) {
            robustRoute(osm);
            graphHopper(osm, profile, tmp, i);
        }
        double[] rr = new double[runs];
        double[] gh = new double[runs];
        double[] rrCpu = new double[runs];
        double[] ghCpu = new double[runs];
        long[] rrSize = null;
        long[] ghSize = null;
        for (int i = 0; i < runs; i++) {
            if (i % 2 == 0) {
                rrSize = time(rr, rrCpu, i, () -> robustRoute(osm));
                int run = warmup + i;
                ghSize = time(gh, ghCpu, i, () -> graphHopper(osm, profile, tmp, run));
            } else {
                int run = warmup + i;
                ghSize = time(gh, ghCpu, i, () -> graphHopper(osm, profile, tmp, run));
                rrSize = time(rr, rrCpu, i, () -> robustRoute(osm));
            }
        }
        double rrMedian = median(rr);
        double ghMedian = median(gh);
        double ratio = rrMedian / ghMedian;
        double rrCpuMedian = median(rrCpu);
        double ghCpuMedian = median(ghCpu);
        System.out.println(String.format(Locale.ROOT, "{\"benchmark\":\"import\",\"osm\":\"%s\",\"runs\":%d,"
                        + "\"warmup\":%d,\"graphhopper_profile\":\"%s\",\"cores\":%d,\"robustroute_median_s\":%.4f,\"graphhopper_median_s\":%.4f,"
                        + "\"ratio\":%.3f,\"robustroute_cpu_median_s\":%.4f,\"graphhopper_cpu_median_s\":%.4f,"
                        + "\"cpu_ratio\":%.3f,\"robustroute_s\":%s,\"graphhopper_s\":%s,\"robustroute_nodes\":%d,"
                        + "\"robustroute_edges\":%d,\"graphhopper_nodes\":%d,\"graphhopper_edges\":%d}",
                osm.getFileName(), runs, warmup, profile, Runtime.getRuntime().availableProcessors(), rrMedian, ghMedian, ratio,
                rrCpuMedian, ghCpuMedian, rrCpuMedian / ghCpuMedian, json(rr), json(gh), rrSize[0], rrSize[1],
                ghSize[0], ghSize[1]));
        System.out.println(String.format(Locale.ROOT, "import of %s, median of %d alternating warm runs: RobustRoute "
                        + "%.3f s (%d nodes, %d directed edges), GraphHopper %s (%s profile) %.3f s (%d nodes, %d edges); "
                        + "ratio %.2fx (CPU time of the process: %.3f s against %.3f s, %.2fx)", osm.getFileName(),
                runs, rrMedian, rrSize[0], rrSize[1], Constants.VERSION, profile, ghMedian, ghSize[0], ghSize[1], ratio,
                rrCpuMedian, ghCpuMedian, rrCpuMedian / ghCpuMedian));
    }

    /** @return node and directed edge count of RobustRoute's road graph */
    private static long[] robustRoute(Path osm) {
        Graph g = OsmImporter.importFile(osm, ConfigSource.defaults(), Progress.NONE).graph();
        return new long[] {g.liveNodeCount(), g.liveEdgeCount()};
    }

    /** @return node and edge count of GraphHopper's base graph (its edges are two-way where the road is) */
    private static long[] graphHopper(Path osm, String profile, Path tmp, int run) {
        Path dir = tmp.resolve("gh-" + run);
        GraphHopper hopper = new GraphHopper();
        try {
            hopper.setOSMFile(osm.toString());
            hopper.setGraphHopperLocation(dir.toString());
            hopper.setStoreOnFlush(false);
            // the encoded values and turn restriction types the custom model files of GraphHopper ask for
            if (profile.equals("car")) {
                hopper.setEncodedValuesString("car_access, car_average_speed, road_access");
                hopper.setProfiles(new Profile("car").setCustomModel(GHUtility.loadCustomModelFromJar("car.json"))
                        .setTurnCostsConfig(TurnCostsConfig.car()));
            } else {
                hopper.setEncodedValuesString("road_access, car_access, hgv, max_width, max_height,"
                        + " car_average_speed, max_weight, max_weight_except");
                hopper.setProfiles(new Profile("truck").setCustomModel(GHUtility.loadCustomModelFromJar("truck.json"))
                        .setTurnCostsConfig(new TurnCostsConfig(List.of("hgv", "motorcar", "motor_vehicle"))));
            }
            hopper.importOrLoad();
            return new long[] {hopper.getBaseGraph().getNodes(), hopper.getBaseGraph().getEdges()};
        } finally {
            hopper.close();
            deleteTree(dir);
        }
    }

    private interface Import {
        long[] run();
    }

    /** Records the wall time and the CPU time of the whole process (all threads, GC and JIT included). */
    private static long[] time(double[] wall, double[] cpu, int i, Import work) {
        System.gc();
        OperatingSystemMXBean os = (OperatingSystemMXBean) ManagementFactory.getOperatingSystemMXBean();
        long c0 = os.getProcessCpuTime();
        long t0 = System.nanoTime();
        long[] size = work.run();
        wall[i] = (System.nanoTime() - t0) / 1e9;
        cpu[i] = (os.getProcessCpuTime() - c0) / 1e9;
        return size;
    }

    private static double median(double[] v) {
        double[] s = v.clone();
        Arrays.sort(s);
        int n = s.length;
        return n % 2 == 1 ? s[n / 2] : (s[n / 2 - 1] + s[n / 2]) / 2;
    }

    private static String json(double[] v) {
        List<String> out = new ArrayList<>();
        for (double x : v) {
            out.add(String.format(Locale.ROOT, "%.4f", x));
        }
        return "[" + String.join(",", out) + "]";
    }

    private static int positive(String option, String value) {
        int n = Integer.parseInt(value);
        if (n < 1) {
            usage(option + " must be at least 1");
        }
        return n;
    }

    private static void usage(String why) {
        System.err.println("ImportComparison: " + why + "\nusage: ImportComparison --osm FILE [--runs N]"
                + " [--warmup N] [--gh-profile car|truck]");
        System.exit(2);
    }

    private static void deleteTree(Path dir) {
        if (!Files.exists(dir)) {
            return;
        }
        try (Stream<Path> s = Files.walk(dir)) {
            for (Path p : s.sorted(Comparator.reverseOrder()).toList()) {
                Files.delete(p);
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
