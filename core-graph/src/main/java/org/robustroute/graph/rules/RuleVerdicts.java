package org.robustroute.graph.rules;

import java.util.ArrayList;
import java.util.List;
import org.robustroute.graph.Graph;
import org.robustroute.graph.StronglyConnectedComponents;

/**
 * What the road rules of one graph say for one vehicle: per rule, open, closed or destination-only, decided once
 * when the verdicts are made so that a weighting pays one array read per edge. Also says why in words.
 * Immutable and safe to share between threads.
 */
public final class RuleVerdicts {
    public static final byte OPEN = 0;
    /** Open only at the start or end of a route. */
    public static final byte DESTINATION = 1;
    public static final byte CLOSED = 2;

    private final Graph graph;
    private final RoadRules rules;
    private final AccessConfig config;
    private final VehicleProfile vehicle;
    private final byte[] verdict;
    private final java.util.BitSet island;

    /** Decides every rule of the graph for the vehicle, under the access config its profile was made with. */
    public RuleVerdicts(Graph graph, VehicleProfile vehicle) {
        this.graph = graph;
        this.rules = graph.rules();
        this.config = vehicle.config();
        this.vehicle = vehicle;
        this.verdict = new byte[rules.ruleCount()];
        byte[] withoutTurns = new byte[verdict.length];
        for (int r = 0; r < verdict.length; r++) {
            verdict[r] = decide(r, null, true);
            withoutTurns[r] = decide(r, null, false);
        }
        this.island = islands(withoutTurns);
    }

    /**
     * Edges the vehicle cannot reach or leave the main network from, because every way there is closed to it (a
     * track connected only over a private road, a yard behind a bollard): closed too, so that no route end is
     * placed where no route can go. A junction counts as reachable when it or any of its turn-state copies is.
     * Turn bans are left out of this: they forbid sequences, not places, and a search honours them exactly.
     */
    private java.util.BitSet islands(byte[] withoutTurns) {
        java.util.BitSet out = new java.util.BitSet();
        boolean anyClosed = false;
        for (byte b : withoutTurns) {
            anyClosed |= b == CLOSED;
        }
        // only in a graph whose junctions all connect (an import keeps its largest component): elsewhere the
        // pieces are the caller's business
        if (!anyClosed || loneJunction()
                || !allJunctionsIn(StronglyConnectedComponents.largestMask(graph, e -> true))) {
            return out;
        }
        boolean[] largest = StronglyConnectedComponents.largestMask(graph,
                e -> withoutTurns[graph.ruleId(e)] != CLOSED);
        boolean[] main = junctionsIn(largest);
        for (int e = 0; e < graph.edgeCount(); e++) {
            if (!graph.isEdge(e)) {
                continue;
            }
            if (!main[graph.baseNode(graph.source(e))] || !main[graph.baseNode(graph.target(e))]) {
                out.set(e);
            }
        }
        return out;
    }

    /**
     * @return true when a grid cell has no edge at all and no turn copy: a component of its own, so (with another
     * junction) not every junction connects, as the search over every edge would find
     */
    private boolean loneJunction() {
        int c = StronglyConnectedComponents.loneCell(graph);
        return c >= 0 && graph.turnCopies(c).length == 0 && graph.liveNodeCount() - graph.turnCopyCount() >= 2;
    }

    public Graph graph() {
        return graph;
    }

    public VehicleProfile vehicle() {
        return vehicle;
    }

    private boolean[] junctionsIn(boolean[] mask) {
        boolean[] main = new boolean[mask.length];
        for (int n = 0; n < mask.length; n++) {
            if (graph.isNode(n)) {
                main[graph.baseNode(n)] |= mask[n];
            }
        }
        return main;
    }

    private boolean allJunctionsIn(boolean[] mask) {
        boolean[] main = junctionsIn(mask);
        for (int n = 0; n < main.length; n++) {
            if (graph.isNode(n) && graph.baseNode(n) == n && !main[n]) {
                return false;
            }
        }
        return true;
    }

    /** @return {@link #OPEN}, {@link #DESTINATION} or {@link #CLOSED} for the edge */
    public byte verdict(int edge) {
        return island.get(edge) ? CLOSED : verdict[graph.ruleId(edge)];
    }

    /** @return {@link #OPEN}, {@link #DESTINATION} or {@link #CLOSED} for the rule, before any island closure */
    public byte ruleVerdict(int rule) {
        return verdict[rule];
    }

    /** @return true when no rule of the graph closes anything or restricts to destination for this vehicle */
    public boolean allOpen() {
        for (byte b : verdict) {
            if (b != OPEN) {
                return false;
            }
        }
        return true;
    }

    /**
     * @return why the vehicle may not use the edge, for example "maxweight 7.5 t < vehicle 15 t on way 14178505",
     * or the empty string when it may
     */
    public String explain(int edge) {
        List<String> why = new ArrayList<>();
        decide(graph.ruleId(edge), why, true);
        if (why.isEmpty() && island.get(edge)) {
            why.add("reachable only over roads closed to " + vehicle.name());
        }
        if (why.isEmpty()) {
            return "";
        }
        long way = graph.osmWayId(edge);
        String where = way != 0 ? " on way " + way : "";
        return String.join("; ", why) + where;
    }

    /**
     * @return every limit of the edge that binds the vehicle, with its margin ("maxweight 30 t, vehicle 15 t"),
     * and every limit that could not be read ("maxheight not readable")
     */
    public List<String> limits(int edge) {
        List<String> out = new ArrayList<>();
        int rule = graph.ruleId(edge);
        for (int i = rules.itemsFrom(rule); i < rules.itemsEnd(rule); i++) {
            byte t = rules.type(i);
            if (t == RoadRules.LIMIT_UNREAD) {
                out.add(LimitKind.of(rules.key(i)).key() + " could not be read (check the sign)");
                continue;
            }
            if (t != RoadRules.LIMIT && t != RoadRules.LIMIT_BELOW) {
                continue;
            }
            LimitKind k = LimitKind.of(rules.key(i));
            double have = vehicle.measure(k);
            if (!vehicle.limits().contains(k) || Double.isNaN(have)
                    || !Condition.holds(rules.condition(i), rules.conditionValue(i), vehicle)) {
                continue;
            }
            String limit = t == RoadRules.LIMIT_BELOW ? "below_default (< " + LimitText.value(k, rules.value(i)) + ")"
                    : LimitText.value(k, rules.value(i));
            out.add(k.key() + " " + limit + ", vehicle " + LimitText.value(k, have));
        }
        return out;
    }

    /** Decides a rule; when {@code why} is given, adds the reasons it is not open. */
    private byte decide(int rule, List<String> why, boolean turns) {
        byte result = OPEN;
        String accessTag = null;
        AccessValue access = null;
        int accessRank = Integer.MAX_VALUE;
        boolean accessConditional = false;
        int from = rules.itemsFrom(rule);
        int end = rules.itemsEnd(rule);
        for (int i = from; i < end; i++) {
            byte t = rules.type(i);
            boolean holds = Condition.holds(rules.condition(i), rules.conditionValue(i), vehicle);
            if (t == RoadRules.LIMIT || t == RoadRules.LIMIT_BELOW) {
                LimitKind k = LimitKind.of(rules.key(i));
                double have = vehicle.measure(k);
                if (!holds || !vehicle.limits().contains(k) || Double.isNaN(have)) {
                    continue;
                }
                boolean over = t == RoadRules.LIMIT ? have > rules.value(i) : have >= rules.value(i);
                if (over) {
                    result = CLOSED;
                    if (why != null) {
                        String lim = t == RoadRules.LIMIT ? LimitText.value(k, rules.value(i))
                                : "below_default (< " + LimitText.value(k, rules.value(i)) + ")";
                        why.add(k.key() + " " + lim + " < vehicle " + LimitText.value(k, have));
                    }
                }
            } else if (t == RoadRules.ACCESS && holds) {
                String tag = rules.string(rules.key(i));
                int rank = vehicle.accessChain().indexOf(tag);
                boolean conditional = rules.condition(i) != Condition.NONE;
                // the most specific tag decides; at equal rank a conditional value that holds beats the plain one
                if (rank >= 0 && (rank < accessRank || rank == accessRank && conditional && !accessConditional)) {
                    accessRank = rank;
                    accessTag = tag + (conditional ? ":conditional" : "");
                    access = AccessValue.of((int) rules.value(i));
                    accessConditional = conditional;
                }
            } else if (t == RoadRules.BARRIER) {
                if (!barrier(i, end, why)) {
                    result = CLOSED;
                }
            } else if (t == RoadRules.TURN && turns) {
                if (turnApplies(i, end)) {
                    result = CLOSED;
                    if (why != null) {
                        why.add(rules.string(rules.key(i)) + " (turn restriction, relation " + rules.ref(i) + ")");
                    }
                }
            }
        }
        if (access != null) {
            byte a = accessVerdict(access);
            if (a != OPEN && why != null) {
                why.add(accessTag + "=" + access.osm() + (a == DESTINATION ? " (only to reach a destination)"
                        : " for " + vehicle.name()));
            }
            result = (byte) Math.max(result, a);
        }
        return result;
    }

    private byte accessVerdict(AccessValue v) {
        switch (v) {
            case YES:
                return OPEN;
            case DESTINATION:
                return DESTINATION;
            case DELIVERY:
                return vehicle.counts("goods") ? DESTINATION : CLOSED;
            case NO:
                return CLOSED;
            default:
                return vehicle.permits().contains(v) ? OPEN : CLOSED;
        }
    }

    /** @return true when the vehicle passes the barrier at item {@code i} (its access items follow it) */
    private boolean barrier(int i, int end, List<String> why) {
        String type = rules.string(rules.key(i));
        boolean pass = config.barrierPassable(type, vehicle);
        int best = Integer.MAX_VALUE;
        String decidedBy = null;
        for (int j = i + 1; j < end && rules.type(j) == RoadRules.BARRIER_ACCESS; j++) {
            String tag = rules.string(rules.key(j));
            int rank = vehicle.accessChain().indexOf(tag);
            if (rank >= 0 && rank < best) {
                best = rank;
                AccessValue v = AccessValue.of((int) rules.value(j));
                pass = accessVerdict(v) != CLOSED;
                decidedBy = tag + "=" + v.osm();
            }
        }
        if (!pass && why != null) {
            why.add("barrier=" + type + (decidedBy != null ? " with " + decidedBy : "") + " at node " + rules.ref(i));
        }
        return pass;
    }

    /** @return true when the turn ban at item {@code i} binds the vehicle ({@code restriction:CAT}, {@code except}) */
    private boolean turnApplies(int i, int end) {
        boolean applies = true;
        for (int j = i + 1; j < end; j++) {
            byte t = rules.type(j);
            if (t == RoadRules.TURN_FOR) {
                applies &= vehicle.counts(rules.string(rules.key(j)));
            } else if (t == RoadRules.TURN_EXCEPT) {
                applies &= !vehicle.counts(rules.string(rules.key(j)));
            } else {
                break;
            }
        }
        return applies;
    }
}
