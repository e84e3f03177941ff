package org.robustroute.graph.alt;

import java.util.ArrayList;
import java.util.List;
import org.robustroute.graph.EdgeGeometry;
import org.robustroute.graph.GeoMath;
import org.robustroute.graph.Graph;
import org.robustroute.graph.routing.EdgePath;

/**
 * Where a route runs, for measuring how much of another route it repeats, by length. Road pieces are compared by
 * edge identity (either direction of a two-way road is the same road, and partial edges at the ends count by the
 * overlap of their fractions); off-road pieces (terrain and link edges) are compared by corridor: the route's
 * polyline marks the grid cells of side {@code cellM} it passes through, and an off-road piece of another route is
 * shared where it lies in one of those cells or in one of the 8 cells around them. Node ids would call two tracks
 * through the same field one grid step apart different routes; the study found exactly that.
 */
final class RouteFootprint {
    private final Graph graph;
    private final double cellM;
    private final double refCos;
    private final double lengthM;
    /** Edge marks: {@code marks[e] == stamp} when the route covers edge e or its reverse whole. */
    private final int[] marks;
    private final int stamp;
    /** Partial edges the route covers, in both directions: {edge, from, to} in that edge's direction. */
    private final List<double[]> partial = new ArrayList<>(4);
    private LongHashSet corridor;
    private final EdgePath path;

    /**
     * @param marks an array of one int per edge, shared between footprints that never live at the same time with
     *              the same stamp (the caller hands out fresh stamps)
     */
    RouteFootprint(EdgePath path, double cellM, int[] marks, int stamp) {
        this.path = path;
        this.graph = path.graph();
        this.cellM = cellM;
        this.refCos = Math.cos(Math.toRadians(graph.bounds().isEmpty() ? 0 : centreLat(graph)));
        this.lengthM = path.lengthM();
        this.marks = marks;
        this.stamp = stamp;
        for (EdgePath.Segment s : path.segments()) {
            int e = s.edge();
            int r = graph.reverseEdge(e);
            if (s.from() <= 0 && s.to() >= 1) {
                marks[e] = stamp;
                if (r >= 0) {
                    marks[r] = stamp;
                }
            } else {
                partial.add(new double[]{e, s.from(), s.to()});
                if (r >= 0) {
                    partial.add(new double[]{r, 1 - s.to(), 1 - s.from()});
                }
            }
        }
    }

    /** A footprint with its own marks, for one-off comparisons. */
    RouteFootprint(EdgePath path, double cellM) {
        this(path, cellM, new int[path.graph().edgeCount()], 1);
    }

    private static double centreLat(Graph g) {
        return (g.bounds().minLat() + g.bounds().maxLat()) / 2;
    }

    /** @return the smaller id of the edge and its reverse: one id per road, whichever way it is driven */
    static int canonical(Graph g, int edge) {
        int r = g.reverseEdge(edge);
        return r >= 0 && r < edge ? r : edge;
    }

    /** @return the route's length, metres */
    double lengthM() {
        return lengthM;
    }

    EdgePath path() {
        return path;
    }

    /** @return metres of the part {@code [from, to]} of the edge that this route also covers */
    double sharedM(int edge, double from, double to) {
        if (to <= from) {
            return 0;
        }
        if (graph.edgeKind(edge).isOffRoad()) {
            return corridorShareM(edge, from, to);
        }
        if (marks[edge] == stamp) {
            return (to - from) * graph.length(edge);
        }
        if (partial.isEmpty()) {
            return 0;
        }
        double covered = 0;
        for (double[] iv : partial) {
            if ((int) iv[0] == edge) {
                covered += Math.max(0, Math.min(to, iv[2]) - Math.max(from, iv[1]));
            }
        }
        return Math.min(covered, to - from) * graph.length(edge);
    }

    /** @return metres of route {@code p} that this route also covers (by road identity and off-road corridor) */
    double sharedM(EdgePath p) {
        double shared = 0;
        for (EdgePath.Segment s : p.segments()) {
            shared += sharedM(s.edge(), s.from(), s.to());
        }
        return shared;
    }

    /** @return the fraction of this route's length that {@code p} repeats, 0..1 */
    double shareOf(EdgePath p) {
        return lengthM > 0 ? Math.min(1, sharedM(p) / lengthM) : 1;
    }

    private double corridorShareM(int edge, double from, double to) {
        if (corridor == null) {
            corridor = buildCorridor();
        }
        double len = (to - from) * graph.length(edge);
        int pieces = Math.max(1, (int) Math.ceil(len / (cellM / 2)));
        int inside = 0;
        boolean straight = graph.pointCount(edge) == 2;
        double lat0 = graph.pointLat(edge, 0);
        double lon0 = graph.pointLon(edge, 0);
        double dLat = graph.pointLat(edge, 1) - lat0;
        double dLon = graph.pointLon(edge, 1) - lon0;
        for (int i = 0; i < pieces; i++) {
            double f = from + (to - from) * (i + 0.5) / pieces;
            boolean in;
            if (straight) {
                // terrain and link edges are straight: interpolate without measuring the polyline
                in = corridor.contains(cell(lat0 + f * dLat, lon0 + f * dLon));
            } else {
                double[] pt = EdgeGeometry.pointAt(graph, edge, f);
                in = corridor.contains(cell(pt[0], pt[1]));
            }
            if (in) {
                inside++;
            }
        }
        return len * inside / pieces;
    }

    /** Marks every cell within one cell of the route's polyline, sampled at half a cell. */
    private LongHashSet buildCorridor() {
        LongHashSet cells = new LongHashSet();
        double[][] line = path.polyline();
        double[] lat = line[0];
        double[] lon = line[1];
        for (int i = 0; i < lat.length; i++) {
            addAround(cells, lat[i], lon[i]);
            if (i > 0) {
                double d = GeoMath.haversine(lat[i - 1], lon[i - 1], lat[i], lon[i]);
                int steps = (int) Math.ceil(d / (cellM / 2));
                for (int k = 1; k < steps; k++) {
                    double t = (double) k / steps;
                    addAround(cells, lat[i - 1] + t * (lat[i] - lat[i - 1]), lon[i - 1] + t * (lon[i] - lon[i - 1]));
                }
            }
        }
        return cells;
    }

    private void addAround(LongHashSet cells, double lat, double lon) {
        long cx = cellX(lon);
        long cy = cellY(lat);
        for (long dx = -1; dx <= 1; dx++) {
            for (long dy = -1; dy <= 1; dy++) {
                cells.add(key(cx + dx, cy + dy));
            }
        }
    }

    private long cell(double lat, double lon) {
        return key(cellX(lon), cellY(lat));
    }

    private long cellX(double lon) {
        return (long) Math.floor(lon * GeoMath.metresPerDegreeLat() * refCos / cellM);
    }

    private long cellY(double lat) {
        return (long) Math.floor(lat * GeoMath.metresPerDegreeLat() / cellM);
    }

    private static long key(long x, long y) {
        return (x << 32) ^ (y & 0xFFFFFFFFL);
    }
}
