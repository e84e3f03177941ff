package org.robustroute.robustness.sim;

import org.robustroute.graph.Graph;
import org.robustroute.graph.index.LocationIndex;
import org.robustroute.graph.util.IntList;

/**
 * Finds the edges a roadblock closes: the graph's {@link LocationIndex} lists the edges whose polyline meets the
 * block's bounding box, and the block's exact geometric test decides (the same test that decides whether a piece
 * of the route touches the block, so the two can never disagree). Immutable, safe to share between threads.
 */
public final class EdgeLocator {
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
        index.edgesInBox(block.bounds(), e -> {
            if (block.crossesEdge(g, e)) {
                out.add(e);
            }
        });
        return out.toArray();
    }
}
