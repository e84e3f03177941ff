package org.robustroute.robustness.sim;

import org.robustroute.graph.Graph;
import org.robustroute.graph.index.LocationIndex;
import org.robustroute.graph.util.IntList;

/**
 * Finds the edges a roadblock closes: the graph's {@link LocationIndex} lists candidates (edges within the circle
 * plus a little slack, or whose polyline meets a polygon's bounding box), and the block's exact geometric test
 * decides (the same test that decides whether a piece of the route touches the block, so the two can never
 * disagree). Immutable, safe to share between threads.
 */
public final class EdgeLocator {
    private static final double CIRCLE_SLACK_M = 0.5;
    private final LocationIndex index;

    /** @param index the spatial index of the graph the blocks are placed on */
    public EdgeLocator(LocationIndex index) {
        this.index = index;
    }

    /** Builds a spatial index of the graph. */
    public EdgeLocator(Graph graph) {
        this(new LocationIndex(graph));
    }

    /** @return the graph the locator indexes */
    public Graph graph() {
        return index.graph();
    }

    /** @return the spatial index */
    public LocationIndex index() {
        return index;
    }

    /** @return the ids of every edge the block closes, ascending, without duplicates */
    public int[] closedEdges(Roadblock block) {
        IntList out = new IntList();
        Graph g = index.graph();
        if (block instanceof CircleBlock c) {
            // the index's own circle query is the cheaper prefilter (same local projection); half a metre of slack
            // so that rounding never drops an edge the exact test keeps
            for (int e : index.edgesCrossingCircle(c.lat(), c.lon(), c.radiusM() + CIRCLE_SLACK_M)) {
                if (block.crossesEdge(g, e)) {
                    out.add(e);
                }
            }
            return out.toArray();
        }
        index.edgesInBox(block.bounds(), e -> {
            if (block.crossesEdge(g, e)) {
                out.add(e);
            }
        });
        return out.toArray();
    }
}
