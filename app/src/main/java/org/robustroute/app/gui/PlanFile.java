package org.robustroute.app.gui;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.robustroute.graph.util.AtomicFiles;
import org.robustroute.app.gui.map.LatLon;
import org.robustroute.graph.DataException;
import org.robustroute.robustness.Weather;
import org.robustroute.robustness.exposure.PointThreat;
import org.robustroute.robustness.exposure.ThreatKind;
import org.robustroute.robustness.exposure.ThreatZone;
import org.robustroute.robustness.exposure.Threats;
import org.robustroute.robustness.model.Wetness;
import org.robustroute.robustness.sim.PenaltyModel;

/**
 * Reads and writes plan files ({@code .rrplan}): JSON of this form (version 2), units in the key names.
 * <pre>
 * {
 *   "format": "robustroute-plan", "version": 1,
 *   "graph": {"path": "/data/north-bayreuth.rrg", "sha256": "9f2c..."},
 *   "start": {"lat": 49.995, "lon": 11.493}, "destination": {"lat": 50.03, "lon": 11.57},
 *   "vehicle": "radar-truck",
 *   "weather": {"name": "dry-summer", "season_moisture_pct": 18, "rain_24h_mm": 0, "temperature_c": 22,
 *               "days_below_zero": 0, "ice_thickness_cm": 0, "wetness_model": null},
 *   "threats": {"points": [{"name": "radar 1", "kind": "radar", "lat": 50.0, "lon": 11.5, "range_m": 800,
 *                           "rate_per_min": 1, "height_m": 2}],
 *               "zones": [{"name": "no-go 1", "mode": "no_go", "penalty_s_per_s": 0,
 *                          "rings": [[[50.0, 11.5], [50.01, 11.5], [50.01, 11.51]]]}]},
 *   "simulated": true,
 *   "simulation": {"spacing_m": 50, "random_points": 0, "random_seed": 42, "radius_m": 30, "tolerance_s": 900,
 *                  "model": "discovered"},
 *   "routes": [{"label": "A", "colour": "#1e88e5", "checkpoints": [{"lat": 49.995, "lon": 11.493}, ...]}]
 * }
 * </pre>
 * "start", "destination", "vehicle" and "weather" may be null. Version 1 is the same without "simulation" (the
 * settings were not stored); it is still read. A reader refuses another format or a newer version and names the
 * field of anything missing or malformed.
 */
final class PlanFile {
    /** The extension of plan files, without the dot. */
    static final String EXTENSION = "rrplan";
    private static final String FORMAT = "robustroute-plan";
    private static final ObjectMapper JSON = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);

    private PlanFile() {
    }

    /** Writes the plan (through a temporary file: never half-written). */
    static void write(Plan plan, Path file) {
        ObjectNode root = JSON.createObjectNode();
        root.put("format", FORMAT);
        root.put("version", Plan.VERSION);
        ObjectNode graph = root.putObject("graph");
        graph.put("path", plan.graphFile().toString());
        graph.put("sha256", plan.graphSha256());
        putPoint(root, "start", plan.start());
        putPoint(root, "destination", plan.destination());
        root.put("vehicle", plan.vehicle());
        Weather w = plan.weather();
        if (w == null) {
            root.putNull("weather");
        } else {
            ObjectNode wn = root.putObject("weather");
            wn.put("name", w.name());
            wn.put("season_moisture_pct", w.seasonMoisturePct());
            wn.put("rain_24h_mm", w.rain24hMm());
            wn.put("temperature_c", w.temperatureC());
            wn.put("days_below_zero", w.daysBelowZero());
            wn.put("ice_thickness_cm", w.iceThicknessCm());
            wn.put("wetness_model", w.wetnessModel() == null ? null : w.wetnessModel().name().toLowerCase(Locale.ROOT));
        }
        ObjectNode threats = root.putObject("threats");
        ArrayNode points = threats.putArray("points");
        for (PointThreat t : plan.threats().points()) {
            ObjectNode p = points.addObject();
            p.put("name", t.name());
            p.put("kind", t.kind().configName());
            p.put("lat", t.lat());
            p.put("lon", t.lon());
            p.put("range_m", t.rangeM());
            p.put("rate_per_min", t.ratePerMin());
            p.put("height_m", t.heightM());
        }
        ArrayNode zones = threats.putArray("zones");
        for (ThreatZone z : plan.threats().zones()) {
            ObjectNode zn = zones.addObject();
            zn.put("name", z.name());
            zn.put("mode", z.mode().name().toLowerCase(Locale.ROOT));
            zn.put("penalty_s_per_s", z.penaltySPerS());
            ArrayNode rings = zn.putArray("rings");
            for (double[][] ring : z.rings()) {
                ArrayNode rn = rings.addArray();
                for (int i = 0; i < ring[0].length; i++) {
                    rn.addArray().add(ring[0][i]).add(ring[1][i]);
                }
            }
        }
        root.put("simulated", plan.simulated());
        Plan.Simulation sim = plan.simulation();
        if (sim == null) {
            root.putNull("simulation");
        } else {
            root.putObject("simulation").put("spacing_m", sim.spacingM()).put("random_points", sim.randomPoints())
                    .put("random_seed", sim.seed()).put("radius_m", sim.radiusM()).put("tolerance_s", sim.toleranceS())
                    .put("model", sim.model().cliName());
        }
        ArrayNode routes = root.putArray("routes");
        for (Plan.Route r : plan.routes()) {
            ObjectNode rn = routes.addObject();
            rn.put("label", r.label());
            rn.put("colour", String.format(Locale.ROOT, "#%06x", r.colourRgb() & 0xFFFFFF));
            ArrayNode cps = rn.putArray("checkpoints");
            for (LatLon c : r.checkpoints()) {
                cps.addObject().put("lat", c.lat()).put("lon", c.lon());
            }
        }
        byte[] bytes;
        try {
            bytes = JSON.writeValueAsBytes(root);
        } catch (JsonProcessingException e) {
            throw new IllegalStateException("a plan tree always serialises", e);
        }
        AtomicFiles.write(file, "plan file", out -> out.write(bytes));
    }

    private static void putPoint(ObjectNode root, String key, LatLon p) {
        if (p == null) {
            root.putNull(key);
        } else {
            root.putObject(key).put("lat", p.lat()).put("lon", p.lon());
        }
    }

    /**
     * @throws DataException naming the file and the field when the file is missing, not a plan, of another version
     *                       or has a missing or malformed field
     */
    static Plan read(Path file) {
        JsonNode root;
        try {
            root = JSON.readTree(Files.readAllBytes(file));
        } catch (NoSuchFileException e) {
            throw new DataException("plan file " + file + " does not exist: pick another file");
        } catch (JsonProcessingException e) {
            throw new DataException("plan file " + file + " is not valid JSON (line " + e.getLocation().getLineNr()
                    + ", column " + e.getLocation().getColumnNr() + "): " + e.getOriginalMessage());
        } catch (IOException e) {
            throw new DataException("cannot read plan file " + file + ": " + e.getMessage(), e);
        }
        Reader r = new Reader(file);
        if (root == null || !root.isObject() || !FORMAT.equals(root.path("format").asText(null))) {
            throw new DataException("file " + file + " is not a RobustRoute plan (no \"format\": \"" + FORMAT
                    + "\"): open a .rrplan file saved by RobustRoute");
        }
        JsonNode v = root.path("version");
        int version = v.isInt() ? v.asInt() : -1;
        if (version < Plan.OLDEST_VERSION || version > Plan.VERSION) {
            throw new DataException("plan file " + file + ": unexpected version " + v + ", this program reads "
                    + "versions " + Plan.OLDEST_VERSION + " to " + Plan.VERSION + "; open it with the RobustRoute "
                    + "that saved it, or save the plan again");
        }
        JsonNode graph = r.object(root, "graph");
        Path graphFile = Path.of(r.text(graph, "graph.path"));
        String sha = r.text(graph, "graph.sha256");
        LatLon start = r.pointOrNull(root, "start");
        LatLon destination = r.pointOrNull(root, "destination");
        String vehicle = root.path("vehicle").isNull() || root.path("vehicle").isMissingNode() ? null
                : r.text(root, "vehicle");
        Weather weather = null;
        if (!root.path("weather").isNull() && !root.path("weather").isMissingNode()) {
            JsonNode w = r.object(root, "weather");
            String wm = w.path("wetness_model").isNull() || w.path("wetness_model").isMissingNode() ? null
                    : r.text(w, "weather.wetness_model");
            Wetness.Model model = wm == null ? null : Wetness.Model.parse(wm);
            if (wm != null && model == null) {
                throw r.bad("weather.wetness_model", "unknown wetness model '" + wm + "'");
            }
            weather = new Weather(r.text(w, "weather.name"), r.number(w, "weather.season_moisture_pct"),
                    r.number(w, "weather.rain_24h_mm"), r.number(w, "weather.temperature_c"),
                    r.number(w, "weather.days_below_zero"), r.number(w, "weather.ice_thickness_cm"), model);
        }
        Threats threats = readThreats(r, r.object(root, "threats"));
        List<Plan.Route> routes = new ArrayList<>();
        JsonNode rs = r.array(root, "routes");
        for (int i = 0; i < rs.size(); i++) {
            String at = "routes[" + i + "]";
            JsonNode rn = rs.get(i);
            String colour = r.text(rn, at + ".colour");
            if (!colour.matches("#[0-9a-fA-F]{6}")) {
                throw r.bad(at + ".colour", "'" + colour + "' is not a colour like #1e88e5");
            }
            List<LatLon> cps = new ArrayList<>();
            JsonNode cn = r.array(rn, at + ".checkpoints");
            for (int k = 0; k < cn.size(); k++) {
                cps.add(r.point(cn.get(k), at + ".checkpoints[" + k + "]"));
            }
            if (cps.size() < 2) {
                throw r.bad(at + ".checkpoints", "a route needs at least two checkpoints, found " + cps.size());
            }
            routes.add(new Plan.Route(r.text(rn, at + ".label"), Integer.parseInt(colour.substring(1), 16), cps));
        }
        Plan.Simulation sim = version >= 2 && !root.path("simulation").isNull()
                ? readSimulation(r, r.object(root, "simulation")) : null;
        return new Plan(graphFile, sha, start, destination, vehicle, weather, threats,
                root.path("simulated").asBoolean(false), sim, routes);
    }

    private static Plan.Simulation readSimulation(Reader r, JsonNode s) {
        double spacing = r.number(s, "simulation.spacing_m");
        if (!(spacing > 0) || Double.isInfinite(spacing)) {
            throw r.bad("simulation.spacing_m", spacing + " m is not allowed; use a positive distance");
        }
        JsonNode points = s.path("random_points");
        if (!points.isInt() || points.asInt() < 0) {
            throw r.bad("simulation.random_points", points.isMissingNode() ? "missing"
                    : points + " is not allowed; use a whole number 0 or more");
        }
        JsonNode seed = s.path("random_seed");
        if (!seed.isIntegralNumber() || !seed.canConvertToLong()) {
            throw r.bad("simulation.random_seed", seed.isMissingNode() ? "missing" : seed + " is not a whole number");
        }
        double radius = r.notNegative(s, "simulation.radius_m");
        double tolerance = r.notNegative(s, "simulation.tolerance_s");
        String model = r.text(s, "simulation.model");
        PenaltyModel m;
        try {
            m = PenaltyModel.parse(model);
        } catch (IllegalArgumentException e) {
            throw r.bad("simulation.model", e.getMessage());
        }
        return new Plan.Simulation(spacing, points.asInt(), seed.asLong(), radius, tolerance, m);
    }

    private static Threats readThreats(Reader r, JsonNode t) {
        List<PointThreat> points = new ArrayList<>();
        JsonNode ps = r.array(t, "threats.points");
        for (int i = 0; i < ps.size(); i++) {
            String at = "threats.points[" + i + "]";
            JsonNode p = ps.get(i);
            String kind = r.text(p, at + ".kind");
            ThreatKind k = ThreatKind.parse(kind);
            if (k == null) {
                throw r.bad(at + ".kind", "unknown threat kind '" + kind + "'");
            }
            points.add(new PointThreat(r.text(p, at + ".name"), k, r.number(p, at + ".lat"), r.number(p, at + ".lon"),
                    r.number(p, at + ".range_m"), r.number(p, at + ".rate_per_min"), r.number(p, at + ".height_m")));
        }
        List<ThreatZone> zones = new ArrayList<>();
        JsonNode zs = r.array(t, "threats.zones");
        for (int i = 0; i < zs.size(); i++) {
            String at = "threats.zones[" + i + "]";
            JsonNode z = zs.get(i);
            String mode = r.text(z, at + ".mode");
            ThreatZone.Mode m;
            try {
                m = ThreatZone.Mode.valueOf(mode.toUpperCase(Locale.ROOT));
            } catch (IllegalArgumentException e) {
                throw r.bad(at + ".mode", "unknown zone mode '" + mode + "' (no_go or penalty)");
            }
            List<double[][]> rings = new ArrayList<>();
            JsonNode rn = r.array(z, at + ".rings");
            for (int k = 0; k < rn.size(); k++) {
                JsonNode ring = rn.get(k);
                String ra = at + ".rings[" + k + "]";
                if (!ring.isArray() || ring.size() < 3) {
                    throw r.bad(ra, "a ring needs at least three [lat, lon] corners");
                }
                double[][] ll = new double[2][ring.size()];
                for (int c = 0; c < ring.size(); c++) {
                    JsonNode corner = ring.get(c);
                    if (!corner.isArray() || corner.size() != 2 || !corner.get(0).isNumber()
                            || !corner.get(1).isNumber()) {
                        throw r.bad(ra + "[" + c + "]", "expected [latitude, longitude] in degrees");
                    }
                    ll[0][c] = corner.get(0).asDouble();
                    ll[1][c] = corner.get(1).asDouble();
                }
                rings.add(ll);
            }
            zones.add(new ThreatZone(r.text(z, at + ".name"), m, r.number(z, at + ".penalty_s_per_s"), rings));
        }
        return points.isEmpty() && zones.isEmpty() ? Threats.NONE : new Threats(points, zones, "plan file");
    }

    /** Field access that names the file and the field of a bad value. */
    private record Reader(Path file) {
        DataException bad(String field, String what) {
            return new DataException("plan file " + file + ", field " + field + ": " + what
                    + "; fix the file or save the plan again");
        }

        JsonNode object(JsonNode parent, String field) {
            JsonNode n = parent.path(leaf(field));
            if (!n.isObject()) {
                throw bad(field, n.isMissingNode() ? "missing" : "expected an object");
            }
            return n;
        }

        JsonNode array(JsonNode parent, String field) {
            JsonNode n = parent.path(leaf(field));
            if (!n.isArray()) {
                throw bad(field, n.isMissingNode() ? "missing" : "expected a list");
            }
            return n;
        }

        String text(JsonNode parent, String field) {
            JsonNode n = parent.path(leaf(field));
            if (!n.isTextual()) {
                throw bad(field, n.isMissingNode() ? "missing" : "expected text, found " + n);
            }
            return n.asText();
        }

        double number(JsonNode parent, String field) {
            JsonNode n = parent.path(leaf(field));
            if (!n.isNumber()) {
                throw bad(field, n.isMissingNode() ? "missing" : "expected a number, found " + n);
            }
            return n.asDouble();
        }

        double notNegative(JsonNode parent, String field) {
            double x = number(parent, field);
            if (!(x >= 0) || Double.isInfinite(x)) {
                throw bad(field, x + " is not allowed; use 0 or more");
            }
            return x;
        }

        LatLon point(JsonNode n, String field) {
            if (n == null || !n.isObject()) {
                throw bad(field, "expected {\"lat\": degrees, \"lon\": degrees}");
            }
            double lat = number(n, field + ".lat");
            double lon = number(n, field + ".lon");
            if (Math.abs(lat) > 90 || Math.abs(lon) > 180) {
                throw bad(field, "lat " + lat + ", lon " + lon + " is not a position on Earth");
            }
            return new LatLon(lat, lon);
        }

        LatLon pointOrNull(JsonNode parent, String field) {
            JsonNode n = parent.path(field);
            return n.isNull() || n.isMissingNode() ? null : point(n, field);
        }

        private static String leaf(String field) {
            String f = field.substring(field.lastIndexOf('.') + 1);
            return f.contains("[") ? f.substring(0, f.indexOf('[')) : f;
        }
    }
}
