package org.robustroute.graph.rules;

import java.util.List;

/**
 * A sequence of consecutive edges of a graph that a vehicle the items bind may not drive in a row: a turn
 * restriction ({@code no_left_turn} from one edge into another over a via node, or over via ways) or the passage
 * through a barrier. The items (a {@link RoadRules#TURN} or {@link RoadRules#BARRIER} group) go onto the last
 * edge of the sequence where it is driven after the others, so a weighting closes exactly that turn.
 *
 * @param edges at least two edge ids, each starting where the one before ends
 * @param items the rule items saying whom the ban binds
 */
public record TurnBan(int[] edges, List<RoadRules.Item> items) {
    public TurnBan {
        if (edges.length < 2) {
            throw new IllegalArgumentException("a turn ban needs at least two edges");
        }
        edges = edges.clone();
        items = List.copyOf(items);
    }
}
