package org.robustroute.app.report;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.robustroute.graph.routing.EdgePath.Segment;
import org.robustroute.graph.util.AtomicFiles;
import org.robustroute.robustness.index.Factor;
import org.robustroute.robustness.sim.BlockVerdict;
import org.robustroute.robustness.sim.Histogram;
import org.robustroute.robustness.sim.RouteSimulation;
import org.robustroute.robustness.sim.RouteStatistics;
import org.robustroute.robustness.sim.SampleResult;
import org.robustroute.robustness.sim.SimulationRun;
import org.robustroute.robustness.sim.SimulationSettings;
import org.robustroute.robustness.sim.Stretch;

/**
 * The JSON report of a roadblock simulation. Times are seconds, lengths metres, positions degrees. A cut (no way
 * round the block) has {@code "cut": true} and a null penalty and colour, never a large number. Identical
 * verdicts of consecutive points are one stretch; each sample names its stretch, whose detour is listed once.
 */
public final class SimulationReport {
    private static final ObjectMapper JSON = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);

    private SimulationReport() {
    }

    /**
     * @param about  what was simulated (graph file, weighting, ...), written first as strings
     * @param routes the routes in the run's order
     * @param run    the run (its colour scale)
     */
    public static ObjectNode toJson(Map<String, String> about, List<SimulatedRoute> routes, SimulationRun run) {
        ObjectNode root = JSON.createObjectNode();
        about.forEach(root::put);
        SimulationSettings s = routes.isEmpty() ? null : routes.get(0).simulation().settings();
        if (s != null) {
            ObjectNode set = root.putObject("settings");
            set.put("model", s.model().cliName());
            set.put("method", s.method().name().toLowerCase(java.util.Locale.ROOT));
            if (s.isRandom()) {
                set.put("sampling", "random");
                set.put("random_points", s.randomPoints());
                set.put("seed", s.seed());
            } else {
                set.put("sampling", "equidistant");
                set.put("spacing_m", s.spacingM());
            }
            set.put("radius_m", s.radiusM());
            set.put("tolerance_s", s.toleranceS());
            set.put("threads", s.effectiveThreads());
        }
        number(root, "worst_finite_penalty_s", run.worstFinitePenalty());
        ArrayNode arr = root.putArray("routes");
        for (SimulatedRoute r : routes) {
            arr.add(route(r, run));
        }
        return root;
    }

    /** Writes the report atomically. */
    public static void write(Path out, Map<String, String> about, List<SimulatedRoute> routes, SimulationRun run) {
        ObjectNode root = toJson(about, routes, run);
        AtomicFiles.write(out, "simulation report", o -> JSON.writeValue(o, root));
    }

    private static ObjectNode route(SimulatedRoute r, SimulationRun run) {
        RouteSimulation sim = r.simulation();
        ObjectNode n = JSON.createObjectNode();
        n.put("label", r.label());
        n.put("length_m", sim.lengthM());
        n.put("cost_s", sim.routeCost());
        n.put("points", sim.samples().size());
        n.put("stretch_count", sim.stretches().size());
        n.set("statistics", statistics(sim.statistics()));
        if (r.index() != null) {
            ObjectNode idx = n.putObject("robustness_index");
            idx.put("value", r.index().value());
            idx.put("success_probability", r.index().successProbability());
            ArrayNode fs = idx.putArray("factors");
            for (Factor f : r.index().factors()) {
                ObjectNode fn = fs.addObject();
                fn.put("name", f.name());
                fn.put("value", f.value());
                if (f.hasPlace()) {
                    fn.put("lat", f.lat());
                    fn.put("lon", f.lon());
                }
                fn.put("reason", f.reason());
            }
        }
        ArrayNode stretches = n.putArray("stretches");
        int[] stretchOf = new int[sim.samples().size()];
        for (int i = 0; i < sim.stretches().size(); i++) {
            Stretch st = sim.stretches().get(i);
            for (int k = st.firstSample(); k <= st.lastSample(); k++) {
                stretchOf[k] = i;
            }
            ObjectNode sn = stretches.addObject();
            sn.put("index", i);
            sn.put("from_m", st.fromM());
            sn.put("to_m", st.toM());
            sn.put("first_sample", st.firstSample());
            sn.put("last_sample", st.lastSample());
            verdict(sn, st.verdict(), run);
            if (st.verdict().detour() != null) {
                ObjectNode d = sn.putObject("detour");
                d.put("from_m", st.verdict().rerouteAlongM());
                d.put("time_s", st.verdict().detour().timeS());
                d.put("length_m", st.verdict().detour().lengthM());
                ArrayNode coords = d.putArray("coordinates");
                double[][] line = st.verdict().detour().polyline();
                for (int k = 0; k < line[0].length; k++) {
                    coords.addArray().add(line[1][k]).add(line[0][k]);
                }
                ArrayNode edges = d.putArray("edges");
                for (Segment seg : st.verdict().detour().segments()) {
                    edges.add(seg.edge());
                }
            }
        }
        ArrayNode samples = n.putArray("samples");
        for (SampleResult sr : sim.samples()) {
            ObjectNode p = samples.addObject();
            p.put("index", sr.point().index());
            p.put("lat", sr.point().lat());
            p.put("lon", sr.point().lon());
            p.put("along_m", sr.point().alongM());
            p.put("stretch", stretchOf[sr.point().index()]);
            verdict(p, sr.verdict(), run);
            ArrayNode closed = p.putArray("closed_edges");
            for (int e : sr.verdict().closedEdges()) {
                closed.add(e);
            }
        }
        return n;
    }

    private static void verdict(ObjectNode n, BlockVerdict v, SimulationRun run) {
        n.put("affected", v.affected());
        n.put("cut", v.cut());
        number(n, "penalty_s", v.penalty());
        number(n, "colour", run.colourValue(v));
        n.put("colour_hex", PenaltyColours.hex(run.colourValue(v)));
        if (v.affected() && !v.cut()) {
            n.put("reroute_from_m", v.rerouteAlongM());
        }
    }

    private static ObjectNode statistics(RouteStatistics st) {
        ObjectNode n = JSON.createObjectNode();
        n.put("points", st.points());
        n.put("cut_points", st.cutPoints());
        n.put("mean_penalty_s", st.mean());
        n.put("variance_s2", st.variance());
        number(n, "p50_s", st.p50());
        number(n, "p90_s", st.p90());
        n.put("max_finite_penalty_s", st.maxFinite());
        n.put("cut_share", st.cutShare());
        n.put("beyond_tolerance_share", st.beyondToleranceShare());
        n.put("reroutability", st.reroutability());
        if (!Double.isNaN(st.ciLow())) {
            ArrayNode ci = n.putArray("mean_penalty_ci95_s");
            ci.add(st.ciLow()).add(st.ciHigh());
        }
        Histogram h = st.histogram();
        ObjectNode hn = n.putObject("histogram");
        hn.put("bin_width_s", h.binWidth());
        ArrayNode counts = hn.putArray("counts");
        for (int c : h.counts()) {
            counts.add(c);
        }
        hn.put("cut", h.cut());
        return n;
    }

    /** Puts a number, or null with the key kept when it is not finite (a cut). */
    private static void number(ObjectNode n, String key, double v) {
        if (Double.isFinite(v)) {
            n.put(key, v);
        } else {
            n.putNull(key);
        }
    }
}
