package org.robustroute.app.export;

import com.fasterxml.jackson.core.JsonEncoding;
import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.core.StreamWriteFeature;
import java.io.IOException;
import java.io.OutputStream;
import java.util.List;
import java.util.Map;
import org.robustroute.graph.BBox;
import org.robustroute.graph.EdgeFlags;
import org.robustroute.graph.Graph;
import org.robustroute.graph.LasClass;
import org.robustroute.graph.Progress;
import org.robustroute.graph.RoadClass;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.index.LocationIndex;
import org.robustroute.graph.util.AtomicFiles;
import org.robustroute.graph.util.IntList;

/**
 * Writes graphs and routes as GeoJSON (RFC 7946) feature collections, streaming, for QGIS and web maps.
 * Coordinates are {@code [lon, lat]} in WGS84 degrees. Unknown values (NaN elevation, grade, speed) are written as
 * null. Files are written to a temporary file and moved into place, so a failure leaves no half file.
 */
public final class GeoJsonWriter {
    private static final JsonFactory JSON = JsonFactory.builder()
            .disable(StreamWriteFeature.AUTO_CLOSE_TARGET).build();
    /** Features between cancellation checks. */
    private static final int CHECK_EVERY = 4096;

    private GeoJsonWriter() {
    }

    /** Writes every node and edge of the graph, without travel times. */
    public static void writeGraph(Graph g, java.nio.file.Path out) {
        writeGraph(g, out, null, null, Progress.NONE);
    }

    /**
     * Writes the nodes (Points) and edges (LineStrings) of the graph with all their attributes.
     * <p>
     * Node properties: {@code feature} ("node"), {@code id}, {@code kind}, {@code elevation_m}. Edge properties:
     * {@code feature} ("edge"), {@code id}, {@code source}, {@code target}, {@code kind}, {@code road_class} (OSM
     * highway value, null off-road), {@code surface}, {@code speed_kmh} (legal speed, null when none),
     * {@code grade} and {@code cross_slope} (rise over run), {@code land_class} (LAS code, null on roads),
     * {@code flags} (bits) and each flag as a boolean ({@code bridge}, {@code tunnel}, {@code ford},
     * {@code water}, {@code roundabout}, {@code oneway}), {@code way_id} (null off-road), {@code name},
     * {@code length_m}, and with a weighting {@code time_s} (seconds, null when the weighting forbids the edge).
     *
     * @param box       only nodes inside the box and edges whose polyline touches it; null for the whole graph
     * @param weighting gives each edge's {@code time_s}; null to leave the property out
     * @param progress  receives features written and may cancel (the old file then stays as it was)
     */
    public static void writeGraph(Graph g, java.nio.file.Path out, BBox box, Weighting weighting,
                                  Progress progress) {
        int[] nodes;
        int[] edges;
        if (box == null) {
            nodes = liveNodes(g);
            edges = liveEdges(g);
        } else {
            IntList n = new IntList();
            for (int i = 0; i < g.nodeCount(); i++) {
                if (g.isNode(i) && box.contains(g.lat(i), g.lon(i))) {
                    n.add(i);
                }
            }
            IntList e = new IntList();
            new LocationIndex(g).edgesInBox(box, e::add);
            nodes = n.toArray();
            edges = e.toArray();
        }
        long total = (long) nodes.length + edges.length;
        AtomicFiles.write(out, "GeoJSON file", stream -> {
            try (JsonGenerator j = JSON.createGenerator(stream, JsonEncoding.UTF8)) {
                j.writeStartObject();
                j.writeStringField("type", "FeatureCollection");
                if (weighting != null) {
                    j.writeStringField("time_weighting", weighting.name());
                }
                j.writeArrayFieldStart("features");
                long done = 0;
                for (int n : nodes) {
                    writeNode(j, g, n);
                    done = tick(progress, ++done, total);
                }
                for (int e : edges) {
                    writeEdge(j, g, e, weighting);
                    done = tick(progress, ++done, total);
                }
                j.writeEndArray();
                j.writeEndObject();
            }
        });
        progress.update("writing GeoJSON", total, total);
    }

    private static long tick(Progress progress, long done, long total) {
        if (done % CHECK_EVERY == 0) {
            progress.checkCancelled();
            progress.update("writing GeoJSON", done, total);
        }
        return done;
    }

    /** @return the ids that are nodes, ascending (an implicit terrain grid leaves some ids empty) */
    private static int[] liveNodes(Graph g) {
        int[] a = new int[g.liveNodeCount()];
        int k = 0;
        for (int i = 0; i < g.nodeCount(); i++) {
            if (g.isNode(i)) {
                a[k++] = i;
            }
        }
        return a;
    }

    /** @return the ids that are edges, ascending */
    private static int[] liveEdges(Graph g) {
        int[] a = new int[g.liveEdgeCount()];
        int k = 0;
        for (int e = 0; e < g.edgeCount(); e++) {
            if (g.isEdge(e)) {
                a[k++] = e;
            }
        }
        return a;
    }

    private static void writeNode(JsonGenerator j, Graph g, int n) throws IOException {
        j.writeStartObject();
        j.writeStringField("type", "Feature");
        j.writeObjectFieldStart("geometry");
        j.writeStringField("type", "Point");
        j.writeArrayFieldStart("coordinates");
        j.writeNumber(g.lon(n));
        j.writeNumber(g.lat(n));
        j.writeEndArray();
        j.writeEndObject();
        j.writeObjectFieldStart("properties");
        j.writeStringField("feature", "node");
        j.writeNumberField("id", n);
        j.writeStringField("kind", g.nodeKind(n).name().toLowerCase(java.util.Locale.ROOT));
        number(j, "elevation_m", g.elevation(n));
        j.writeEndObject();
        j.writeEndObject();
    }

    private static void writeEdge(JsonGenerator j, Graph g, int e, Weighting w) throws IOException {
        j.writeStartObject();
        j.writeStringField("type", "Feature");
        j.writeObjectFieldStart("geometry");
        j.writeStringField("type", "LineString");
        j.writeArrayFieldStart("coordinates");
        for (int i = 0; i < g.pointCount(e); i++) {
            j.writeStartArray();
            j.writeNumber(g.pointLon(e, i));
            j.writeNumber(g.pointLat(e, i));
            j.writeEndArray();
        }
        j.writeEndArray();
        j.writeEndObject();
        j.writeObjectFieldStart("properties");
        j.writeStringField("feature", "edge");
        j.writeNumberField("id", e);
        j.writeNumberField("source", g.source(e));
        j.writeNumberField("target", g.target(e));
        j.writeStringField("kind", g.edgeKind(e).name().toLowerCase(java.util.Locale.ROOT));
        RoadClass rc = g.roadClass(e);
        j.writeStringField("road_class", rc == RoadClass.NONE ? null : rc.osmValue());
        j.writeStringField("surface", g.surface(e).configName());
        number(j, "speed_kmh", g.speedKmh(e));
        number(j, "grade", g.grade(e));
        number(j, "cross_slope", g.crossSlope(e));
        if (g.landClass(e) == LasClass.NONE) {
            j.writeNullField("land_class");
        } else {
            j.writeNumberField("land_class", g.landClass(e));
        }
        int flags = g.flags(e);
        j.writeNumberField("flags", flags);
        j.writeBooleanField("bridge", (flags & EdgeFlags.BRIDGE) != 0);
        j.writeBooleanField("tunnel", (flags & EdgeFlags.TUNNEL) != 0);
        j.writeBooleanField("ford", (flags & EdgeFlags.FORD) != 0);
        j.writeBooleanField("water", (flags & EdgeFlags.WATER) != 0);
        j.writeBooleanField("roundabout", (flags & EdgeFlags.ROUNDABOUT) != 0);
        j.writeBooleanField("oneway", (flags & EdgeFlags.ONEWAY) != 0);
        if (g.osmWayId(e) == 0) {
            j.writeNullField("way_id");
        } else {
            j.writeNumberField("way_id", g.osmWayId(e));
        }
        j.writeStringField("name", g.name(e));
        j.writeNumberField("length_m", g.length(e));
        if (w != null) {
            number(j, "time_s", w.time(e));
        }
        j.writeEndObject();
        j.writeEndObject();
    }

    /**
     * Writes routes as LineString features. Properties: {@code label}, {@code colour}, {@code time_s},
     * {@code length_m}, {@code weight} (the cost the route was chosen by), {@code edges} (edge
     * ids in travel order), then the route's figures in their order. An empty route (start equals destination) has
     * a null geometry.
     */
    public static void writeRoutes(List<ExportRoute> routes, java.nio.file.Path out) {
        AtomicFiles.write(out, "GeoJSON file", stream -> writeRoutes(routes, stream));
    }

    private static void writeRoutes(List<ExportRoute> routes, OutputStream stream) throws IOException {
        try (JsonGenerator j = JSON.createGenerator(stream, JsonEncoding.UTF8)) {
            j.writeStartObject();
            j.writeStringField("type", "FeatureCollection");
            j.writeArrayFieldStart("features");
            for (ExportRoute r : routes) {
                j.writeStartObject();
                j.writeStringField("type", "Feature");
                RoutePoints pts = RoutePoints.of(r.path());
                if (pts.lat.length < 2) {
                    j.writeNullField("geometry");
                } else {
                    j.writeObjectFieldStart("geometry");
                    j.writeStringField("type", "LineString");
                    j.writeArrayFieldStart("coordinates");
                    for (int i = 0; i < pts.lat.length; i++) {
                        j.writeStartArray();
                        j.writeNumber(pts.lon[i]);
                        j.writeNumber(pts.lat[i]);
                        if (!Double.isNaN(pts.ele[i])) {
                            j.writeNumber(pts.ele[i]);
                        }
                        j.writeEndArray();
                    }
                    j.writeEndArray();
                    j.writeEndObject();
                }
                j.writeObjectFieldStart("properties");
                j.writeStringField("label", r.label());
                j.writeStringField("colour", r.colour());
                number(j, "time_s", r.path().timeS());
                number(j, "length_m", r.path().lengthM());
                number(j, "weight", r.path().weight());
                j.writeArrayFieldStart("edges");
                for (int e : r.path().edges()) {
                    j.writeNumber(e);
                }
                j.writeEndArray();
                for (Map.Entry<String, Object> f : r.figures().entrySet()) {
                    j.writeFieldName(f.getKey());
                    JsonValues.write(j, f.getValue());
                }
                j.writeEndObject();
                j.writeEndObject();
            }
            j.writeEndArray();
            j.writeEndObject();
        }
    }

    /** Writes a number field, or null for NaN and infinities (JSON has neither). */
    private static void number(JsonGenerator j, String field, double v) throws IOException {
        if (Double.isFinite(v)) {
            j.writeNumberField(field, v);
        } else {
            j.writeNullField(field);
        }
    }

    private static void number(JsonGenerator j, String field, float v) throws IOException {
        if (Float.isFinite(v)) {
            j.writeNumberField(field, v);
        } else {
            j.writeNullField(field);
        }
    }
}
