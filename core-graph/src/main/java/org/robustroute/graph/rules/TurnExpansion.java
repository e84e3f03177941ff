package org.robustroute.graph.rules;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.robustroute.graph.EdgeAttributes;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphBuilder;
import org.robustroute.graph.NodeKind;

/**
 * Makes turn bans part of the graph by splitting the junctions they pass (a local turn expansion): a junction
 * reached over an edge that starts a banned sequence gets a copy ({@link NodeKind#TURN}) that stands for "here,
 * having come that way", whose outgoing edges copy the junction's and carry the ban's items on the banned
 * continuation. The weighting closes those copies for a vehicle the ban binds; for any other vehicle they cost
 * what the original edges cost.
 * <p>
 * The states are those of a string matcher (Aho-Corasick) over edge sequences: a copy stands for the longest
 * recent run of edges that is a proper prefix of some ban, so bans over via ways (three or more edges) and
 * overlapping bans are honoured exactly. Shortest paths in the expanded graph are therefore exactly the
 * shortest paths of the edge-based (turn-expanded) search, while every search stays node-based and junctions no
 * ban touches, the great majority, are unchanged: original nodes keep their ids and their edges keep their ids
 * and order.
 * <p>
 * Works through the public graph API (adjacency, attributes, geometry) only.
 */
public final class TurnExpansion {
    private final Graph g;
    private final RoadRules.Builder rules;
    private final Map<List<Integer>, Integer> prefixState = new HashMap<>();
    private final List<int[]> stateSeq = new ArrayList<>();
    private final Map<List<Integer>, List<List<RoadRules.Item>>> banItems = new HashMap<>();

    private TurnExpansion(Graph g, List<TurnBan> bans, RoadRules.Builder rules) {
        this.g = g;
        this.rules = rules;
        for (TurnBan b : bans) {
            check(b);
            List<Integer> seq = boxed(b.edges(), b.edges().length);
            banItems.computeIfAbsent(seq, k -> new ArrayList<>()).add(b.items());
            for (int len = 1; len < b.edges().length; len++) {
                List<Integer> p = boxed(b.edges(), len);
                if (!prefixState.containsKey(p)) {
                    prefixState.put(p, stateSeq.size());
                    stateSeq.add(Arrays.copyOf(b.edges(), len));
                }
            }
        }
    }

    /**
     * @param g    a graph without turn-state copies
     * @param bans the bans over its edges
     * @return the graph with the junctions the bans pass split, or {@code g} itself when there are no bans
     */
    public static Graph apply(Graph g, List<TurnBan> bans) {
        return apply(g, bans, new RoadRules.Builder(g.rules()));
    }

    /**
     * @param rules the rule table to extend: started from {@code g.rules()}, holding the strings the bans' items
     *              refer to
     * @return the graph with the junctions the bans pass split, or {@code g} itself when there are no bans
     * @throws IllegalArgumentException when some ids of g are no node or edge (a graph with an implicit terrain
     *                                  grid): bans are applied to the road graph, before terrain is merged in
     */
    public static Graph apply(Graph g, List<TurnBan> bans, RoadRules.Builder rules) {
        if (bans.isEmpty()) {
            return g;
        }
        if (g.turnCopyCount() > 0) {
            throw new IllegalArgumentException("the graph is already turn-expanded");
        }
        // the expansion rebuilds the graph id for id in a GraphBuilder, which keeps ids only where every id is used
        if (g.liveNodeCount() != g.nodeCount() || g.liveEdgeCount() != g.edgeCount()) {
            throw new IllegalArgumentException("turn bans are applied to the road graph, before terrain is merged in;"
                    + " this graph has ids that are no node or edge");
        }
        return new TurnExpansion(g, bans, rules).build();
    }

    private void check(TurnBan b) {
        int[] e = b.edges();
        for (int i = 0; i < e.length; i++) {
            if (!g.isEdge(e[i])) {
                throw new IllegalArgumentException("turn ban refers to edge " + e[i] + ", which does not exist");
            }
            if (i > 0 && g.source(e[i]) != g.target(e[i - 1])) {
                throw new IllegalArgumentException("turn ban edges " + e[i - 1] + " and " + e[i] + " do not meet");
            }
        }
    }

    private Graph build() {
        GraphBuilder b = new GraphBuilder();
        int n = g.nodeCount();
        for (int v = 0; v < n; v++) {
            b.addNode(g.lat(v), g.lon(v), g.elevation(v), g.nodeKind(v));
        }
        int[] copy = new int[stateSeq.size()];
        for (int s = 0; s < copy.length; s++) {
            int[] seq = stateSeq.get(s);
            int v = g.target(seq[seq.length - 1]);
            copy[s] = b.addNode(g.lat(v), g.lon(v), g.elevation(v), NodeKind.TURN);
            b.markTurnCopy(copy[s], v);
        }
        EdgeAttributes a = new EdgeAttributes();
        int[] out = new int[g.maxDegree()];
        for (int v = 0; v < n; v++) {
            for (int k = 0, deg = g.outEdges(v, out); k < deg; k++) {
                emit(b, a, v, new int[0], out[k], copy);
            }
        }
        for (int s = 0; s < copy.length; s++) {
            int[] seq = stateSeq.get(s);
            int v = g.target(seq[seq.length - 1]);
            for (int k = 0, deg = g.outEdges(v, out); k < deg; k++) {
                emit(b, a, copy[s], seq, out[k], copy);
            }
        }
        b.metadata().putAll(g.metadata());
        b.setRules(rules.build());
        return b.build();
    }

    /** Adds the copy of edge {@code e} driven from the state {@code history} (at node {@code from} of b). */
    private void emit(GraphBuilder b, EdgeAttributes a, int from, int[] history, int e, int[] copy) {
        int[] run = Arrays.copyOf(history, history.length + 1);
        run[history.length] = e;
        List<List<RoadRules.Item>> extra = new ArrayList<>();
        int to = g.target(e);
        boolean targetFound = false;
        for (int start = 0; start < run.length; start++) {
            List<Integer> suffix = boxed(Arrays.copyOfRange(run, start, run.length), run.length - start);
            List<List<RoadRules.Item>> ban = banItems.get(suffix);
            if (ban != null) {
                extra.addAll(ban);
            }
            Integer state = targetFound ? null : prefixState.get(suffix);
            if (state != null) {
                to = copy[state];
                targetFound = true;
            }
        }
        copyAttributes(a, e);
        if (!extra.isEmpty()) {
            List<RoadRules.Item> items = rules.items(g.ruleId(e));
            for (List<RoadRules.Item> group : extra) {
                // the same relation may ban a sequence twice (two from-edges of one way meeting here)
                if (!items.contains(group.get(0))) {
                    items.addAll(group);
                }
            }
            a.ruleId = rules.intern(items);
        }
        int inner = g.pointCount(e) - 2;
        double[] geom = new double[2 * inner];
        for (int i = 0; i < inner; i++) {
            geom[2 * i] = g.pointLat(e, i + 1);
            geom[2 * i + 1] = g.pointLon(e, i + 1);
        }
        b.addEdge(from, to, a, geom);
    }

    private void copyAttributes(EdgeAttributes a, int e) {
        a.copyOf(g, e);
    }

    private static List<Integer> boxed(int[] a, int len) {
        List<Integer> out = new ArrayList<>(len);
        for (int i = 0; i < len; i++) {
            out.add(a[i]);
        }
        return out;
    }
}
