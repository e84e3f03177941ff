package org.robustroute.app.report;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.nio.file.Path;
import java.util.List;
import org.robustroute.graph.util.AtomicFiles;
import org.robustroute.robustness.sim.BlockVerdict;
import org.robustroute.robustness.sim.RouteSimulation;
import org.robustroute.robustness.sim.SimulationRun;
import org.robustroute.robustness.sim.Stretch;

/**
 * The simulation as GeoJSON (RFC 7946, lon/lat order): one LineString per stretch of route with its penalty,
 * colour value (eq. 2.11 over the run) and a {@code stroke} colour (green to red, magenta for a cut), and one
 * LineString per detour of an affected stretch.
 */
public final class SimulationGeoJson {
    private static final ObjectMapper JSON = new ObjectMapper();

    private SimulationGeoJson() {
    }

    /** @return the feature collection */
    public static ObjectNode toJson(List<SimulatedRoute> routes, SimulationRun run) {
        ObjectNode root = JSON.createObjectNode();
        root.put("type", "FeatureCollection");
        ArrayNode features = root.putArray("features");
        for (SimulatedRoute r : routes) {
            RouteSimulation sim = r.simulation();
            for (int i = 0; i < sim.stretches().size(); i++) {
                Stretch st = sim.stretches().get(i);
                BlockVerdict v = st.verdict();
                ObjectNode f = feature(features, sim.polyline(st.fromM(), st.toM()));
                ObjectNode p = f.putObject("properties");
                p.put("kind", "stretch");
                p.put("route", r.label());
                p.put("stretch", i);
                p.put("from_m", st.fromM());
                p.put("to_m", st.toM());
                p.put("cut", v.cut());
                put(p, "penalty_s", v.penalty());
                double c = run.colourValue(v);
                put(p, "colour", c);
                p.put("stroke", PenaltyColours.hex(c));
                p.put("stroke-width", 4);
            }
            for (int i = 0; i < sim.stretches().size(); i++) {
                BlockVerdict v = sim.stretches().get(i).verdict();
                if (v.detour() == null || v.detour().isEmpty()) {
                    continue;
                }
                ObjectNode f = feature(features, v.detour().polyline());
                ObjectNode p = f.putObject("properties");
                p.put("kind", "detour");
                p.put("route", r.label());
                p.put("stretch", i);
                p.put("reroute_from_m", v.rerouteAlongM());
                p.put("penalty_s", v.penalty());
                p.put("time_s", v.detour().timeS());
                p.put("length_m", v.detour().lengthM());
                p.put("stroke", "#3050ff");
                p.put("stroke-width", 2);
            }
        }
        return root;
    }

    /** Writes the GeoJSON atomically. */
    public static void write(Path out, List<SimulatedRoute> routes, SimulationRun run) {
        ObjectNode root = toJson(routes, run);
        AtomicFiles.write(out, "GeoJSON file", o -> JSON.writeValue(o, root));
    }

    private static ObjectNode feature(ArrayNode features, double[][] line) {
        ObjectNode f = features.addObject();
        f.put("type", "Feature");
        ObjectNode g = f.putObject("geometry");
        g.put("type", "LineString");
        ArrayNode coords = g.putArray("coordinates");
        for (int k = 0; k < line[0].length; k++) {
            coords.addArray().add(line[1][k]).add(line[0][k]);
        }
        if (line[0].length == 1) {
            // a LineString needs two positions; a stretch of zero length repeats its point
            coords.addArray().add(line[1][0]).add(line[0][0]);
        }
        return f;
    }

    private static void put(ObjectNode n, String key, double v) {
        if (Double.isFinite(v)) {
            n.put(key, v);
        } else {
            n.putNull(key);
        }
    }
}
