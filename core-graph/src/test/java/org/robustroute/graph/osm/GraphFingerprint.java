package org.robustroute.graph.osm;

import java.nio.ByteBuffer;
import java.nio.charset.StandardCharsets;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.Map;
import java.util.TreeMap;
import org.robustroute.graph.Graph;
import org.robustroute.graph.rules.RoadRules;

/**
 * A SHA-256 over everything an import puts into a graph, read through the public accessors (so it does not depend
 * on the graph file format): nodes, edges in id order with every attribute and geometry point bit for bit, the
 * reverse index, the rule table, the turn-state copies and the metadata but for the import's wall time; and the
 * import report but for its time.
 */
final class GraphFingerprint {
    private final MessageDigest md;
    private final ByteBuffer buf = ByteBuffer.allocate(8);

    private GraphFingerprint() {
        try {
            md = MessageDigest.getInstance("SHA-256");
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException(e);
        }
    }

    /**
     * @return the fingerprint of the graph and of the report's counts and warning lines (all but its seconds),
     *     as 64 hex digits
     */
    static String of(ImportResult result) {
        GraphFingerprint f = new GraphFingerprint();
        ImportReport rep = result.report();
        f.s(rep.source()).s(rep.format().name()).l(rep.waysRead()).l(rep.roadWaysKept()).i(rep.nodes()).i(rep.edges())
                .i(rep.droppedNodes()).i(rep.droppedEdges()).l(rep.warningCount());
        rep.warnings().forEach(f::s);
        rep.rules().forEach(f::s);
        Graph g = result.graph();
        f.i(g.nodeCount()).i(g.edgeCount());
        // an import's graph lists a node's edges as consecutive ids: hashed as the ranges (first, end) and the
        // reverse index (the in-lists one after the other) they form, so the fingerprints stay those pinned
        int[] list = new int[g.maxDegree()];
        int[] reverseIndex = new int[g.edgeCount()];
        int out = 0;
        int in = 0;
        for (int n = 0; n < g.nodeCount(); n++) {
            int outDeg = g.outEdges(n, list);
            int inDeg = g.inEdges(n, list);
            System.arraycopy(list, 0, reverseIndex, in, inDeg);
            f.d(g.lat(n)).d(g.lon(n)).fl(g.elevation(n)).i(g.nodeKind(n).ordinal()).i(out).i(out + outDeg).i(in)
                    .i(in + inDeg);
            out += outDeg;
            in += inDeg;
        }
        for (int e = 0; e < g.edgeCount(); e++) {
            f.i(reverseIndex[e]).i(g.source(e)).i(g.target(e)).d(g.length(e)).i(g.edgeKind(e).ordinal())
                    .i(g.roadClass(e).ordinal()).i(g.surface(e).ordinal()).fl(g.speedKmh(e)).fl(g.grade(e))
                    .fl(g.crossSlope(e)).i(g.landClass(e)).i(g.flags(e)).l(g.osmWayId(e)).s(g.name(e))
                    .i(g.ruleId(e)).i(g.pointCount(e));
            for (int i = 0; i < g.pointCount(e); i++) {
                f.d(g.pointLat(e, i)).d(g.pointLon(e, i));
            }
        }
        RoadRules r = g.rules();
        f.ints(r.ruleStartArray());
        for (byte t : r.typeArray()) {
            f.i(t);
        }
        f.ints(r.keyArray());
        for (float v : r.valueArray()) {
            f.fl(v);
        }
        for (byte c : r.conditionArray()) {
            f.i(c);
        }
        for (float v : r.conditionValueArray()) {
            f.fl(v);
        }
        for (long v : r.refArray()) {
            f.l(v);
        }
        for (String s : r.stringArray()) {
            f.s(s);
        }
        f.ints(g.turnNodeArray()).ints(g.turnBaseArray());
        Map<String, String> meta = new TreeMap<>(g.metadata());
        meta.remove("import.seconds");
        meta.forEach((k, v) -> f.s(k).s(v));
        StringBuilder hex = new StringBuilder();
        for (byte b : f.md.digest()) {
            hex.append(String.format("%02x", b));
        }
        return hex.toString();
    }

    private GraphFingerprint ints(int[] a) {
        i(a.length);
        for (int v : a) {
            i(v);
        }
        return this;
    }

    private GraphFingerprint i(int v) {
        buf.clear();
        md.update(buf.putInt(v).array(), 0, 4);
        return this;
    }

    private GraphFingerprint l(long v) {
        buf.clear();
        md.update(buf.putLong(v).array(), 0, 8);
        return this;
    }

    private GraphFingerprint d(double v) {
        return l(Double.doubleToRawLongBits(v));
    }

    private GraphFingerprint fl(float v) {
        return i(Float.floatToRawIntBits(v));
    }

    private GraphFingerprint s(String v) {
        if (v == null) {
            return i(-1);
        }
        byte[] b = v.getBytes(StandardCharsets.UTF_8);
        i(b.length);
        md.update(b);
        return this;
    }
}
