package org.robustroute.graph.fuzz;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.stream.Stream;
import org.robustroute.graph.DataException;
import org.robustroute.graph.Graph;

/**
 * What every reader's fuzz test asks of an input: a result, or a refusal a user can act on. A refusal is a
 * {@link DataException} with one non-empty line; a refusal that only wraps a programming error of RobustRoute's
 * own code (a null pointer, an index out of bounds ...), or running out of memory or stack, is a bug, not a
 * refusal, and fails the input like any other exception would.
 */
public final class FuzzChecks {
    /** Exceptions that mean the reader has a bug, whatever message it put around them. */
    private static final Class<?>[] BUGS = {NullPointerException.class, IndexOutOfBoundsException.class,
        ClassCastException.class, ArithmeticException.class, NegativeArraySizeException.class,
        ArrayStoreException.class, IllegalMonitorStateException.class, VirtualMachineError.class};

    private static final Path DIR = createDirectory();

    private FuzzChecks() {
    }

    private static Path createDirectory() {
        try {
            Path d = Files.createTempDirectory("robustroute-fuzz-");
            Runtime.getRuntime().addShutdownHook(new Thread(() -> deleteTree(d)));
            return d;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /**
     * Writes the input to a file of that name (readers choose their format by the file name) in this JVM's fuzz
     * folder, replacing the previous input of that name.
     */
    public static Path file(String name, byte[] data) {
        try {
            return Files.write(DIR.resolve(name), data);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** @return a fresh empty folder inside this JVM's fuzz folder, for readers that take a directory */
    public static Path emptyDirectory(String name) {
        Path d = DIR.resolve(name);
        deleteTree(d);
        try {
            return Files.createDirectories(d);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /**
     * Passes for a refusal a user can act on; throws an {@link AssertionError} (a fuzzing finding) for an empty
     * or multi-line message, or one that hides a programming error.
     */
    public static void assertRefusal(DataException e) {
        String m = e.getMessage();
        if (m == null || m.isBlank()) {
            throw new AssertionError("refusal without a message", e);
        }
        if (m.contains("\n") || m.contains("\r")) {
            throw new AssertionError("refusal of more than one line: " + m, e);
        }
        for (Throwable t = e; t != null; t = t.getCause()) {
            for (Class<?> bug : BUGS) {
                // a library's own slip on damaged data (its index error) is its refusal, once translated; ours, or
                // running out of memory or stack on a small input, is a bug
                if (bug.isInstance(t) && (t instanceof VirtualMachineError || thrownHere(t))) {
                    throw new AssertionError("a " + t.getClass().getSimpleName() + " passed off as the refusal '" + m
                            + "'", e);
                }
            }
            if (t.getCause() == t) {
                break;
            }
        }
    }

    /**
     * Fails unless the graph could be routed on: coordinates finite and on earth, edge ends valid node ids,
     * lengths finite and not negative.
     */
    public static void assertSaneGraph(Graph g) {
        for (int v = 0; v < g.nodeCount(); v++) {
            if (g.isNode(v)) {
                assertOnEarth(g.lat(v), g.lon(v), "node " + v);
            }
        }
        for (int e = 0; e < g.edgeCount(); e++) {
            if (!g.isEdge(e)) {
                continue;
            }
            if (!g.isNode(g.source(e)) || !g.isNode(g.target(e))) {
                throw new AssertionError("edge " + e + " joins " + g.source(e) + " and " + g.target(e) + " of "
                        + g.nodeCount() + " nodes");
            }
            if (!(g.length(e) >= 0) || Double.isInfinite(g.length(e))) {
                throw new AssertionError("edge " + e + " is " + g.length(e) + " m long");
            }
            for (int i = 0; i < g.pointCount(e); i++) {
                assertOnEarth(g.pointLat(e, i), g.pointLon(e, i), "point " + i + " of edge " + e);
            }
        }
        // the adjacency the routers walk: out-edges of v start at v, in-edges of v end at v
        int[] buf = new int[g.maxDegree()];
        for (int v = 0; v < g.nodeCount(); v++) {
            if (!g.isNode(v)) {
                continue;
            }
            for (int k = 0, deg = g.outEdges(v, buf); k < deg; k++) {
                int e = buf[k];
                if (g.source(e) != v) {
                    throw new AssertionError("edge " + e + " is listed from node " + v + " but starts at "
                            + g.source(e));
                }
            }
            for (int k = 0, deg = g.inEdges(v, buf); k < deg; k++) {
                if (g.target(buf[k]) != v) {
                    throw new AssertionError("edge " + buf[k] + " is listed into node " + v + " but ends at "
                            + g.target(buf[k]));
                }
            }
        }
    }

    private static void assertOnEarth(double lat, double lon, String what) {
        if (!(lat >= -90 && lat <= 90 && lon >= -180 && lon <= 180)) {
            throw new AssertionError(what + " lies at latitude " + lat + ", longitude " + lon);
        }
    }

    private static boolean thrownHere(Throwable t) {
        StackTraceElement[] st = t.getStackTrace();
        return st.length == 0 || st[0].getClassName().startsWith("org.robustroute.");
    }

    private static void deleteTree(Path d) {
        if (!Files.exists(d)) {
            return;
        }
        try (Stream<Path> s = Files.walk(d)) {
            s.sorted(Comparator.reverseOrder()).forEach(p -> p.toFile().delete());
        } catch (IOException ignored) {
            // a temporary folder; the operating system cleans it eventually
        }
    }
}
