package org.robustroute.graph.osm;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Random;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.graph.EdgeFlags;
import org.robustroute.graph.GeoMath;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Progress;

/**
 * Seeded random road networks on a grid of OSM nodes (ways are random walks, some closed, some one-way), written as
 * OSM XML and read back. The graph is checked against what the ways say, computed here the simple way.
 */
class OsmRoadReaderRandomNetworkTest {
    static final int GRID = 8;
    static final double STEP_DEG = 0.001;

    @TempDir
    Path dir;

    record RandomWay(long id, List<Integer> nodes, boolean oneway) {
    }

    static double lat(int node) {
        return 50.0 + (node / GRID) * STEP_DEG;
    }

    static double lon(int node) {
        return 11.5 + (node % GRID) * STEP_DEG;
    }

    static List<RandomWay> randomWays(Random rnd) {
        List<RandomWay> ways = new ArrayList<>();
        int count = 1 + rnd.nextInt(12);
        for (int w = 0; w < count; w++) {
            List<Integer> nodes = new ArrayList<>();
            int at = rnd.nextInt(GRID * GRID);
            nodes.add(at);
            int steps = 1 + rnd.nextInt(10);
            for (int s = 0; s < steps; s++) {
                int r = at / GRID;
                int c = at % GRID;
                int dir = rnd.nextInt(4);
                int nr = r + (dir == 0 ? 1 : dir == 1 ? -1 : 0);
                int nc = c + (dir == 2 ? 1 : dir == 3 ? -1 : 0);
                if (nr < 0 || nr >= GRID || nc < 0 || nc >= GRID) {
                    continue;
                }
                int next = nr * GRID + nc;
                if (nodes.size() >= 2 && next == nodes.get(nodes.size() - 2)) {
                    continue; // no immediate back-and-forth: it would give two edges over one segment
                }
                at = next;
                nodes.add(at);
            }
            int first = nodes.get(0);
            int last = nodes.get(nodes.size() - 1);
            boolean neighbours = Math.abs(first / GRID - last / GRID) + Math.abs(first % GRID - last % GRID) == 1;
            if (nodes.size() >= 3 && neighbours && rnd.nextBoolean()) {
                nodes.add(first); // closed way
            }
            if (nodes.size() >= 2) {
                ways.add(new RandomWay(1000 + w, nodes, rnd.nextInt(3) == 0));
            }
        }
        return ways;
    }

    Path write(List<RandomWay> ways, int round) throws IOException {
        StringBuilder sb = new StringBuilder("<?xml version=\"1.0\"?>\n<osm version=\"0.6\">\n");
        for (int n = 0; n < GRID * GRID; n++) {
            sb.append(String.format(Locale.ROOT, "  <node id=\"%d\" version=\"1\" lat=\"%.7f\" lon=\"%.7f\"/>%n",
                    n + 1, lat(n), lon(n)));
        }
        for (RandomWay w : ways) {
            sb.append("  <way id=\"").append(w.id()).append("\" version=\"1\">");
            for (int n : w.nodes()) {
                sb.append("<nd ref=\"").append(n + 1).append("\"/>");
            }
            sb.append("<tag k=\"highway\" v=\"residential\"/>");
            if (w.oneway()) {
                sb.append("<tag k=\"oneway\" v=\"yes\"/>");
            }
            sb.append("</way>\n");
        }
        sb.append("</osm>\n");
        return Files.writeString(dir.resolve("random-" + round + ".osm"), sb.toString());
    }

    @Test
    void graphAgreesWithTheWaysOnRandomNetworks() throws IOException {
        Random rnd = new Random(20261213);
        int closed = 0;
        for (int round = 0; round < 120; round++) {
            List<RandomWay> ways = randomWays(rnd);
            if (ways.isEmpty()) {
                continue;
            }
            closed += (int) ways.stream().filter(w -> w.nodes().get(0).equals(w.nodes().get(w.nodes().size() - 1)))
                    .count();
            Path file = write(ways, round);
            Graph g = new OsmRoadReader(RoadConfig.load(), new ImportWarnings(), Progress.NONE).read(file).build();
            check(g, ways, round);
        }
        assertThat(closed).as("closed ways generated").isGreaterThan(10);
    }

    static void check(Graph g, List<RandomWay> ways, int round) {
        // reference: how often each OSM node is used, which are junctions or ends
        Map<Integer, Integer> use = new HashMap<>();
        Set<Integer> mustBeNodes = new HashSet<>();
        double expectedLength = 0;
        int expectedOnewayEdgesAtLeast = 0;
        for (RandomWay w : ways) {
            List<Integer> ns = w.nodes();
            mustBeNodes.add(ns.get(0));
            mustBeNodes.add(ns.get(ns.size() - 1));
            for (int n : ns) {
                use.merge(n, 1, Integer::sum);
            }
            double len = 0;
            for (int i = 1; i < ns.size(); i++) {
                len += GeoMath.distance(lat(ns.get(i - 1)), lon(ns.get(i - 1)), lat(ns.get(i)), lon(ns.get(i)));
            }
            expectedLength += w.oneway() ? len : 2 * len;
            expectedOnewayEdgesAtLeast += w.oneway() ? 1 : 0;
        }
        use.forEach((n, c) -> {
            if (c >= 2) {
                mustBeNodes.add(n);
            }
        });
        Map<Long, Integer> graphNodeByPlace = new HashMap<>();
        for (int n = 0; n < g.nodeCount(); n++) {
            graphNodeByPlace.put(place(g.lat(n), g.lon(n)), n);
        }
        for (int osm : mustBeNodes) {
            assertThat(graphNodeByPlace).as("round %d: junction or end node %d is a graph node", round, osm + 1)
                    .containsKey(place(lat(osm), lon(osm)));
        }
        // extra graph nodes only come from splitting closed ways that have no other junction
        assertThat(g.nodeCount() - mustBeNodes.size()).as("round %d: extra nodes", round)
                .isBetween(0, ways.size());
        double total = 0;
        int oneway = 0;
        for (int e = 0; e < g.edgeCount(); e++) {
            total += g.length(e);
            assertThat(g.source(e)).as("round %d: self-loop", round).isNotEqualTo(g.target(e));
            if (g.hasFlag(e, EdgeFlags.ONEWAY)) {
                oneway++;
            } else {
                assertThat(g.reverseEdge(e)).as("round %d: reverse of edge %d", round, e).isNotNegative();
            }
            for (int i = 1; i < g.pointCount(e); i++) {
                double d = GeoMath.distance(g.pointLat(e, i - 1), g.pointLon(e, i - 1), g.pointLat(e, i),
                        g.pointLon(e, i));
                assertThat(d).as("round %d: consecutive points of edge %d are grid neighbours", round, e)
                        .isLessThan(112.0).isGreaterThan(70.0);
            }
            // no inner point of an edge is a graph node: graph nodes split edges
            for (int i = 1; i < g.pointCount(e) - 1; i++) {
                assertThat(graphNodeByPlace).as("round %d: inner point %d of edge %d", round, i, e)
                        .doesNotContainKey(place(g.pointLat(e, i), g.pointLon(e, i)));
            }
        }
        assertThat(total).as("round %d: total length of all directed edges", round)
                .isCloseTo(expectedLength, within(1e-6 * expectedLength));
        assertThat(oneway).isGreaterThanOrEqualTo(expectedOnewayEdgesAtLeast);
    }

    static long place(double lat, double lon) {
        return Math.round(lat * 1e7) * 1_000_000_000L + Math.round(lon * 1e7);
    }
}
