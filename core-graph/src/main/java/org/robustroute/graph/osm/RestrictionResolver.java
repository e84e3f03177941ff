package org.robustroute.graph.osm;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.robustroute.graph.Graph;
import org.robustroute.graph.rules.AccessConfig;
import org.robustroute.graph.rules.RoadRules;
import org.robustroute.graph.rules.TurnBan;
import org.robustroute.graph.util.IntList;

/**
 * Turns restriction relations and barrier nodes into {@link TurnBan}s over the edges of the imported graph.
 * <ul>
 * <li>{@code no_*} via a node bans every pair (edge of a from way entering the node, edge of a to way leaving it);
 * with from way = to way ({@code no_u_turn}) only the turn back onto the same way.</li>
 * <li>{@code only_*} via a node bans, for each from edge, every other edge leaving the node.</li>
 * <li>Via ways: every simple path along the via ways from the end of a from edge to the start of a to edge is a
 * banned sequence (for {@code only_*}: the path followed by any other edge leaving its end).</li>
 * <li>A barrier bans driving through its node: every entering edge followed by any leaving edge except the way
 * back (turning round at a gate is allowed).</li>
 * </ul>
 * A restriction whose ways or via node are not in the graph (not drivable, outside the extract, dropped as
 * unconnected) is counted as not applied; one for vehicle categories the config does not know
 * ({@code restriction:bicycle}) as for other vehicles.
 */
final class RestrictionResolver {
    /** Via paths longer than this many edges are not followed (a via way chain is a short link). */
    private static final int MAX_VIA_EDGES = 32;

    private final Graph g;
    private final RoadRules.Builder table;
    private final AccessConfig config;
    private final RuleCounts counts;
    private final ImportWarnings warnings;
    private final Map<Long, IntList> wayEdges = new HashMap<>();
    private final List<TurnBan> bans = new ArrayList<>();
    /** Receive a node's out- and in-edges (two: the barrier bans pair every in-edge with every out-edge). */
    private final int[] outBuf;
    private final int[] inBuf;

    RestrictionResolver(Graph g, RoadRules.Builder table, AccessConfig config, RuleCounts counts,
                        ImportWarnings warnings) {
        this.g = g;
        this.table = table;
        this.config = config;
        this.counts = counts;
        this.warnings = warnings;
        this.outBuf = new int[g.maxDegree()];
        this.inBuf = new int[g.maxDegree()];
        for (int e = 0; e < g.edgeCount(); e++) {
            if (!g.isEdge(e)) {
                continue;
            }
            wayEdges.computeIfAbsent(g.osmWayId(e), k -> new IntList()).add(e);
        }
    }

    /** @return the bans made so far */
    List<TurnBan> bans() {
        return bans;
    }

    /** @param viaNode the graph node of the relation's via node, or -1 (absent, or the relation has via ways) */
    void restriction(RestrictionRelation r, int viaNode) {
        if (r.category() != null && !config.isCategory(r.category())) {
            counts.add("restriction.for_other_vehicles");
            return;
        }
        List<RoadRules.Item> items = new ArrayList<>();
        items.add(RoadRules.Item.of(RoadRules.TURN, table.string(r.type()), 0, r.id()));
        if (r.category() != null) {
            items.add(RoadRules.Item.of(RoadRules.TURN_FOR, table.string(r.category()), 0, r.id()));
        }
        for (String e : r.except()) {
            items.add(RoadRules.Item.of(RoadRules.TURN_EXCEPT, table.string(e), 0, r.id()));
        }
        int before = bans.size();
        if (r.viaWays().isEmpty()) {
            if (viaNode < 0) {
                notApplied(r, "its via node " + r.viaNode() + " is not on a road of the graph");
                return;
            }
            viaNodeBans(r, viaNode, items);
        } else {
            viaWayBans(r, items);
        }
        if (bans.size() == before) {
            notApplied(r, "its from and to ways do not meet at the via member on roads of the graph");
        } else {
            counts.add("restriction.applied");
        }
    }

    private void viaNodeBans(RestrictionRelation r, int via, List<RoadRules.Item> items) {
        boolean uTurn = r.from().equals(r.to());
        for (long fromWay : r.from()) {
            for (int e : edges(fromWay)) {
                if (g.target(e) != via) {
                    continue;
                }
                if (r.only()) {
                    for (int k = 0, deg = g.outEdges(via, outBuf); k < deg; k++) {
                        int f = outBuf[k];
                        if (!r.to().contains(g.osmWayId(f))) {
                            bans.add(new TurnBan(new int[]{e, f}, items));
                        }
                    }
                    continue;
                }
                for (long toWay : r.to()) {
                    for (int f : edges(toWay)) {
                        if (g.source(f) != via || uTurn && g.target(f) != g.source(e)) {
                            continue;
                        }
                        bans.add(new TurnBan(new int[]{e, f}, items));
                    }
                }
            }
        }
    }

    private void viaWayBans(RestrictionRelation r, List<RoadRules.Item> items) {
        Set<Long> via = new HashSet<>(r.viaWays());
        for (long fromWay : r.from()) {
            for (int e : edges(fromWay)) {
                List<Integer> path = new ArrayList<>();
                path.add(e);
                Set<Integer> seen = new HashSet<>();
                seen.add(g.source(e));
                seen.add(g.target(e));
                follow(r, via, path, seen, items);
            }
        }
    }

    /** Depth-first over via-way edges from the end of {@code path}; bans where a to edge (or, for only, another) leaves. */
    private void follow(RestrictionRelation r, Set<Long> via, List<Integer> path, Set<Integer> seen,
                        List<RoadRules.Item> items) {
        int at = g.target(path.get(path.size() - 1));
        // one list per level of the recursion: the loop below goes deeper while it runs over this one
        int[] out = new int[g.maxDegree()];
        int deg = g.outEdges(at, out);
        if (path.size() > 1 && usesAll(path, via)) {
            for (int k = 0; k < deg; k++) {
                int f = out[k];
                boolean isTo = r.to().contains(g.osmWayId(f));
                if (isTo != r.only() && !via.contains(g.osmWayId(f))) {
                    int[] seq = new int[path.size() + 1];
                    for (int i = 0; i < path.size(); i++) {
                        seq[i] = path.get(i);
                    }
                    seq[path.size()] = f;
                    bans.add(new TurnBan(seq, items));
                }
            }
        }
        if (path.size() > MAX_VIA_EDGES) {
            return;
        }
        for (int k = 0; k < deg; k++) {
            int f = out[k];
            if (via.contains(g.osmWayId(f)) && !seen.contains(g.target(f))) {
                seen.add(g.target(f));
                path.add(f);
                follow(r, via, path, seen, items);
                path.remove(path.size() - 1);
                seen.remove(g.target(f));
            }
        }
    }

    private boolean usesAll(List<Integer> path, Set<Long> via) {
        Set<Long> used = new HashSet<>();
        for (int i = 1; i < path.size(); i++) {
            used.add(g.osmWayId(path.get(i)));
        }
        return used.containsAll(via);
    }

    /** Bans driving through a barrier node for the vehicles its items bind; turning round stays allowed. */
    void barrier(int node, List<RoadRules.Item> items) {
        int before = bans.size();
        int outDeg = g.outEdges(node, outBuf);
        for (int i = 0, inDeg = g.inEdges(node, inBuf); i < inDeg; i++) {
            int e = inBuf[i];
            for (int k = 0; k < outDeg; k++) {
                int f = outBuf[k];
                boolean back = g.target(f) == g.source(e) && g.osmWayId(f) == g.osmWayId(e);
                if (!back) {
                    bans.add(new TurnBan(new int[]{e, f}, items));
                }
            }
        }
        counts.add(bans.size() > before ? "barrier.applied" : "barrier.not_on_a_through_road");
    }

    private void notApplied(RestrictionRelation r, String why) {
        counts.add("restriction.not_applied");
        warnings.warn("relation " + r.id() + " (" + r.type() + "): not applied, " + why);
    }

    private int[] edges(long way) {
        IntList l = wayEdges.get(way);
        return l == null ? new int[0] : l.toArray();
    }
}
