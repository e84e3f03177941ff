package org.robustroute.graph.rules;

import java.util.ArrayDeque;
import java.util.BitSet;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Weighting;

/**
 * A weighting that closes (+Infinity) every edge the vehicle may not use under the road rules: a limit below its
 * size or mass, an access tag closed to it, a barrier it cannot pass, a banned turn. Destination-only edges are
 * open only in the zones around the ends of a route ({@link #withEnds}): the destination-only edges connected to
 * the start or end edge through other destination-only edges, as GraphHopper and OSRM treat them. Everything else
 * costs what the wrapped weighting says. Immutable.
 */
public final class RulesWeighting implements Weighting {
    private final Weighting base;
    private final RuleVerdicts verdicts;
    private final BitSet openDestination;

    public RulesWeighting(Weighting base, RuleVerdicts verdicts) {
        this(base, verdicts, new BitSet());
    }

    private RulesWeighting(Weighting base, RuleVerdicts verdicts, BitSet openDestination) {
        if (base.graph() != verdicts.graph()) {
            throw new IllegalArgumentException("the weighting and the rule verdicts are for different graphs");
        }
        this.base = base;
        this.verdicts = verdicts;
        this.openDestination = openDestination;
    }

    /** @return the weighting the rules wrap */
    public Weighting base() {
        return base;
    }

    /** @return the weighting the rules wrap: rules only close edges (+Infinity), they never make one cheaper */
    @Override
    public Weighting atLeast() {
        return base;
    }

    public RuleVerdicts verdicts() {
        return verdicts;
    }

    /**
     * @return this weighting with every destination-only edge open: for placing the ends of a route (a destination
     * street may be where it starts or ends), not for searching
     */
    public RulesWeighting withAllDestinationsOpen() {
        Graph g = graph();
        BitSet open = new BitSet();
        // the edges of a terrain grid carry no rules (rule 0): they are destination-only only where that is
        int end = verdicts.ruleVerdict(0) == RuleVerdicts.DESTINATION ? g.edgeCount() : g.explicitEdgeCount();
        for (int e = 0; e < end; e++) {
            if (g.isEdge(e) && verdicts.verdict(e) == RuleVerdicts.DESTINATION) {
                open.set(e);
            }
        }
        return new RulesWeighting(base, verdicts, open);
    }

    /**
     * @param endEdges the edges a route starts or ends on (the edges of its snapped points)
     * @return this weighting with the destination-only zones around those edges open
     */
    public RulesWeighting withEnds(int... endEdges) {
        return new RulesWeighting(base, verdicts, destinationZones(verdicts, endEdges));
    }

    /**
     * @param endEdges the edges a route starts or ends on (the edges of its snapped points)
     * @return the destination-only edges of the zones around those edges: the destination-only edges connected to
     * an end edge (either direction, any turn-state copy) through other destination-only edges
     */
    public static BitSet destinationZones(RuleVerdicts verdicts, int... endEdges) {
        Graph g = verdicts.graph();
        BitSet open = new BitSet();
        ArrayDeque<Integer> queue = new ArrayDeque<>();
        for (int e : endEdges) {
            openTwins(verdicts, g.edgeTwins(e), open, queue);
            int r = g.reverseEdge(e);
            if (r >= 0) {
                openTwins(verdicts, g.edgeTwins(r), open, queue);
            }
        }
        // spread over destination-only edges meeting at a node, in either direction
        int[] buf = new int[g.maxDegree()];
        while (!queue.isEmpty()) {
            int e = queue.poll();
            for (int node : new int[]{g.baseNode(g.source(e)), g.baseNode(g.target(e))}) {
                spread(verdicts, node, open, queue, buf);
                for (int c : g.turnCopies(node)) {
                    spread(verdicts, c, open, queue, buf);
                }
            }
        }
        return open;
    }

    private static void openTwins(RuleVerdicts verdicts, int[] twins, BitSet open, ArrayDeque<Integer> queue) {
        for (int t : twins) {
            if (verdicts.verdict(t) == RuleVerdicts.DESTINATION && !open.get(t)) {
                open.set(t);
                queue.add(t);
            }
        }
    }

    /** Opens the node's destination-only out- and in-edges; buf is at least the graph's maxDegree long. */
    private static void spread(RuleVerdicts verdicts, int node, BitSet open, ArrayDeque<Integer> queue, int[] buf) {
        Graph g = verdicts.graph();
        for (int k = 0, deg = g.outEdges(node, buf); k < deg; k++) {
            int f = buf[k];
            if (verdicts.verdict(f) == RuleVerdicts.DESTINATION && !open.get(f)) {
                open.set(f);
                queue.add(f);
            }
        }
        for (int k = 0, deg = g.inEdges(node, buf); k < deg; k++) {
            int f = buf[k];
            if (verdicts.verdict(f) == RuleVerdicts.DESTINATION && !open.get(f)) {
                open.set(f);
                queue.add(f);
            }
        }
    }

    @Override
    public Graph graph() {
        return base.graph();
    }

    /** @return true when the rules let the vehicle use the edge (destination zones as set by {@link #withEnds}) */
    public boolean allowed(int edge) {
        byte v = verdicts.verdict(edge);
        return v == RuleVerdicts.OPEN || v == RuleVerdicts.DESTINATION && openDestination.get(edge);
    }

    @Override
    public double weight(int edge) {
        return allowed(edge) ? base.weight(edge) : Double.POSITIVE_INFINITY;
    }

    @Override
    public double time(int edge) {
        return allowed(edge) ? base.time(edge) : Double.POSITIVE_INFINITY;
    }

    @Override
    public double minWeightPerMetre() {
        return base.minWeightPerMetre();
    }

    @Override
    public String name() {
        return base.name();
    }

    /**
     * @return why the vehicle may not use the edge ("maxweight 7.5 t < vehicle 15 t on way 14178505"), or the
     * empty string when the rules allow it
     */
    public String explain(int edge) {
        return allowed(edge) ? "" : verdicts.explain(edge);
    }
}
