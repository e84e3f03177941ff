package org.robustroute.graph.routing;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import org.robustroute.graph.EdgeGeometry;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.util.DoubleList;
import org.robustroute.graph.util.IntList;

/**
 * A route: a sequence of edge segments, each a whole edge or (at the ends, and at via points) part of one, with
 * its cost, travel time and length.
 */
public final class EdgePath {

    /**
     * A stretch of one edge between two fractions of its length, in edge direction.
     *
     * @param edge the edge id
     * @param from start fraction (0 = source node)
     * @param to   end fraction (1 = target node)
     */
    public record Segment(int edge, double from, double to) {
        /** @return the share of the edge covered */
        public double share() {
            return to - from;
        }
    }

    private final Graph graph;
    private final List<Segment> segments;
    private final double weight;
    private final double timeS;
    private final double lengthM;
    private final int visited;

    private EdgePath(Graph graph, List<Segment> segments, double weight, double timeS, double lengthM, int visited) {
        this.graph = graph;
        this.segments = Collections.unmodifiableList(segments);
        this.weight = weight;
        this.timeS = timeS;
        this.lengthM = lengthM;
        this.visited = visited;
    }

    /** @return a path over the segments, with cost and time from the weighting */
    public static EdgePath of(Weighting w, List<Segment> segments, int visited) {
        double weight = 0;
        double time = 0;
        double length = 0;
        for (Segment s : segments) {
            double share = s.share();
            if (share <= 0) {
                continue;
            }
            weight += share * w.weight(s.edge());
            time += share * w.time(s.edge());
            length += share * w.graph().length(s.edge());
        }
        return new EdgePath(w.graph(), new ArrayList<>(segments), weight, time, length, visited);
    }

    /** @return a path over whole edges */
    public static EdgePath ofEdges(Weighting w, int[] edges, int visited) {
        List<Segment> segs = new ArrayList<>(edges.length);
        for (int e : edges) {
            segs.add(new Segment(e, 0, 1));
        }
        return of(w, segs, visited);
    }

    /** @return the legs joined in order, costs added */
    public static EdgePath concat(Weighting w, List<EdgePath> legs) {
        List<Segment> segs = new ArrayList<>();
        int visited = 0;
        for (EdgePath p : legs) {
            segs.addAll(p.segments);
            visited += p.visited;
        }
        return of(w, segs, visited);
    }

    public Graph graph() {
        return graph;
    }

    /** @return the segments in travel order */
    public List<Segment> segments() {
        return segments;
    }

    /** @return the edge ids in travel order (an edge cut by a via point appears twice) */
    public int[] edges() {
        int[] out = new int[segments.size()];
        for (int i = 0; i < out.length; i++) {
            out[i] = segments.get(i).edge();
        }
        return out;
    }

    /** @return the graph nodes passed in travel order: every segment end that is a node */
    public int[] nodes() {
        IntList out = new IntList();
        for (Segment s : segments) {
            if (s.from() <= 0 && (out.size() == 0 || out.get(out.size() - 1) != graph.source(s.edge()))) {
                out.add(graph.source(s.edge()));
            }
            if (s.to() >= 1) {
                out.add(graph.target(s.edge()));
            }
        }
        return out.toArray();
    }

    /** @return the cost in weighting units (seconds for time weightings) */
    public double weight() {
        return weight;
    }

    /** @return travel time, seconds */
    public double timeS() {
        return timeS;
    }

    /** @return length, metres */
    public double lengthM() {
        return lengthM;
    }

    /** @return nodes settled by the searches that found the path */
    public int visitedNodes() {
        return visited;
    }

    /** @return true for a path with no segment (start and end at the same point) */
    public boolean isEmpty() {
        return segments.isEmpty();
    }

    /** @return the route's polyline as {lats, lons}, degrees */
    public double[][] polyline() {
        DoubleList lats = new DoubleList();
        DoubleList lons = new DoubleList();
        for (Segment s : segments) {
            EdgeGeometry.appendPart(graph, s.edge(), s.from(), s.to(), lats.size() > 0, lats, lons);
        }
        return new double[][]{lats.toArray(), lons.toArray()};
    }
}
