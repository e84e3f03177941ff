package org.robustroute.app.cli;

import java.io.IOException;
import java.nio.charset.CharacterCodingException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.robustroute.graph.DataException;
import org.robustroute.graph.Graph;
import org.robustroute.graph.InputLimits;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.index.LocationIndex;
import org.robustroute.graph.routing.RoutingConfig;
import org.robustroute.graph.routing.Snap;

/**
 * The origin-destination pairs of the routing benchmarks: seeded random nodes, or the points of a CSV file with
 * columns {@code id,lat1,lon1,lat2,lon2} so that runs and other engines can be compared on the same queries.
 */
final class BenchPairs {
    private BenchPairs() {
    }

    /**
     * @return {@code count} random node pairs, as snaps at the source end of an outgoing edge of each node that the
     * weighting leaves open (a node on a road closed to the vehicle, behind a barrier say, is drawn again: no route
     * can start or end there, and its query would time only the failure)
     */
    static List<Snap[]> random(Weighting w, int count, long seed, Path graphFile) {
        Graph g = w.graph();
        Random r = new Random(seed);
        List<Snap[]> out = new ArrayList<>();
        int tries = 0;
        int[] buf = new int[g.maxDegree()];
        while (out.size() < count) {
            if (++tries > 100 * count + 1000) {
                throw new DataException("graph " + graphFile + " has too few nodes with open outgoing edges for"
                        + " random pairs");
            }
            int a = openEdge(w, r.nextInt(g.nodeCount()), buf);
            int b = openEdge(w, r.nextInt(g.nodeCount()), buf);
            if (a >= 0 && b >= 0) {
                out.add(new Snap[]{Snap.atSource(g, a), Snap.atSource(g, b)});
            }
        }
        return out;
    }

    /**
     * @param buf scratch for the node's edge ids, {@link Graph#maxDegree()} long
     * @return the first outgoing edge of the node the weighting leaves open, or -1 (also for a turn-state copy and
     * for an id that is no node, an empty position of an implicit terrain grid)
     */
    private static int openEdge(Weighting w, int node, int[] buf) {
        Graph g = w.graph();
        if (!g.isNode(node) || g.baseNode(node) != node) {
            return -1; // a turn-state copy of a junction is no place of its own
        }
        for (int i = 0, n = g.outEdges(node, buf); i < n; i++) {
            int e = buf[i];
            if (Double.isFinite(w.weight(e))) {
                return e;
            }
        }
        return -1;
    }

    /**
     * Checks that the pairs file can be read, before the benchmark spends time on the graph.
     *
     * @throws DataException when it is missing, a directory or larger than {@link InputLimits#PAIRS_FILE_MB}
     */
    private static void checkReadable(Path pairsFile) {
        if (Files.isDirectory(pairsFile)) {
            throw new DataException("pairs file " + pairsFile + " is a directory; give a CSV file with lines"
                    + " id,lat1,lon1,lat2,lon2");
        }
        if (!Files.exists(pairsFile)) {
            throw new DataException("pairs file " + pairsFile + " does not exist; give a CSV file with lines"
                    + " id,lat1,lon1,lat2,lon2");
        }
        long size;
        try {
            size = Files.size(pairsFile);
        } catch (IOException e) {
            throw new DataException("pairs file " + pairsFile + ": cannot read it (" + e.getMessage() + ")", e);
        }
        if (size > InputLimits.PAIRS_FILE_MB.bytes()) {
            throw InputLimits.PAIRS_FILE_MB.exceeded("pairs file " + pairsFile + " has " + InputLimits.mib(size));
        }
    }

    /** One pair of a pairs file: where it stands (file and line, for messages) and its two points as text. */
    record Line(String where, String from, String to) {
    }

    /**
     * Reads and checks the whole pairs file (text, five fields a line, coordinates on earth), so that a file that
     * is not a pairs file is refused before the benchmark spends time on the graph.
     *
     * @throws DataException naming the file, and the line where one is at fault
     */
    static List<Line> parse(Path pairsFile) {
        checkReadable(pairsFile);
        List<String> lines;
        try {
            lines = Files.readAllLines(pairsFile);
        } catch (CharacterCodingException e) {
            throw new DataException("pairs file " + pairsFile + " is not text (not UTF-8); give a CSV file with"
                    + " lines id,lat1,lon1,lat2,lon2", e);
        } catch (IOException e) {
            throw new DataException("pairs file " + pairsFile + ": cannot read it (" + e.getMessage() + ")", e);
        }
        List<Line> out = new ArrayList<>();
        for (int i = 0; i < lines.size(); i++) {
            String line = lines.get(i).trim();
            if (line.isEmpty() || (i == 0 && line.startsWith("id"))) {
                continue;
            }
            String[] f = line.split(",");
            String where = pairsFile + " line " + (i + 1);
            if (f.length != 5) {
                throw new DataException(where + ": expected id,lat1,lon1,lat2,lon2");
            }
            Line pair = new Line(where, f[1] + "," + f[2], f[3] + "," + f[4]);
            CliSupport.parseLatLon(where, pair.from());
            CliSupport.parseLatLon(where, pair.to());
            out.add(pair);
        }
        if (out.isEmpty()) {
            throw new DataException(pairsFile + " holds no pairs; expected lines id,lat1,lon1,lat2,lon2");
        }
        return out;
    }

    /** @return the pairs, snapped to edges the weighting allows */
    static List<Snap[]> snap(List<Line> pairs, Weighting w, RoutingConfig rc) {
        LocationIndex index = new LocationIndex(w.graph());
        List<Snap[]> out = new ArrayList<>();
        for (Line p : pairs) {
            out.add(new Snap[]{RouteCommand.snap(index, w, p.where(), p.from(), rc),
                    RouteCommand.snap(index, w, p.where(), p.to(), rc)});
        }
        return out;
    }

    /** @return the pairs of the CSV file, snapped to edges the weighting allows */
    static List<Snap[]> read(Path pairsFile, Weighting w, RoutingConfig rc) {
        return snap(parse(pairsFile), w, rc);
    }
}
