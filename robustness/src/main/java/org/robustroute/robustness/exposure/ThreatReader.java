package org.robustroute.robustness.exposure;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.StreamReadFeature;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.robustroute.graph.DataException;
import org.robustroute.graph.InputLimits;
import org.robustroute.graph.config.ConfigNode;
import org.robustroute.graph.config.Spelling;

/**
 * Reads threats from a GeoJSON FeatureCollection. Points carry {@code kind} (eye-linear, eye-exponential,
 * eye-inverse, radar), {@code range_m}, {@code rate_per_min} and optionally {@code height_m} and {@code name};
 * Polygons and MultiPolygons carry {@code mode} (no-go or penalty) and, for penalty zones, {@code penalty_s_per_s}.
 */
public final class ThreatReader {
    private static final ObjectMapper JSON = new ObjectMapper(JsonFactory.builder()
            .enable(StreamReadFeature.STRICT_DUPLICATE_DETECTION).build());
    private static final List<String> POINT_PROPERTIES = List.of("name", "kind", "range_m", "rate_per_min",
            "height_m");
    private static final List<String> ZONE_PROPERTIES = List.of("name", "mode", "penalty_s_per_s");

    private final double defaultHeightM;

    /** @param defaultHeightM threat height above the ground when a point gives none, metres */
    public ThreatReader(double defaultHeightM) {
        this.defaultHeightM = defaultHeightM;
    }

    /** @throws DataException naming the file, the feature and the property when the file cannot be used */
    public Threats read(Path file) {
        if (!Files.isRegularFile(file)) {
            throw new DataException("threat file " + file + " not found");
        }
        try {
            long size = Files.size(file);
            if (size > InputLimits.GEOJSON_MB.bytes()) {
                throw InputLimits.GEOJSON_MB.exceeded("threat file " + file + " has " + InputLimits.mib(size));
            }
        } catch (IOException e) {
            throw new DataException(file + ": cannot read: " + e.getMessage(), e);
        }
        try (InputStream in = Files.newInputStream(file)) {
            return read(in, file.toString());
        } catch (IOException e) {
            throw new DataException(file + ": cannot read: " + e.getMessage(), e);
        }
    }

    /** @param name the file name for messages */
    public Threats read(InputStream in, String name) {
        JsonNode root;
        try {
            root = JSON.readTree(in);
        } catch (JsonProcessingException e) {
            String where = e.getLocation() == null ? "" : " at line " + e.getLocation().getLineNr() + ", column "
                    + e.getLocation().getColumnNr();
            throw new DataException(name + ": not valid JSON" + where + ": " + e.getOriginalMessage(), e);
        } catch (IOException e) {
            throw new DataException(name + ": cannot read: " + e.getMessage(), e);
        }
        if (root == null || !"FeatureCollection".equals(root.path("type").asText())
                || !root.path("features").isArray()) {
            throw new DataException(name + ": expected a GeoJSON FeatureCollection with a 'features' list");
        }
        List<PointThreat> points = new ArrayList<>();
        List<ThreatZone> zones = new ArrayList<>();
        JsonNode features = root.get("features");
        for (int i = 0; i < features.size(); i++) {
            JsonNode f = features.get(i);
            String at = name + ": feature " + i;
            JsonNode geom = f.path("geometry");
            String type = geom.path("type").asText("");
            JsonNode props = f.path("properties");
            String label = props.path("name").asText(type.toLowerCase(Locale.ROOT) + " " + i);
            switch (type) {
                case "Point" -> points.add(point(at + " (Point)", geom.path("coordinates"), props, label));
                case "Polygon" -> zones.add(zone(at + " (Polygon)", List.of(geom.path("coordinates")), props,
                        label));
                case "MultiPolygon" -> {
                    JsonNode polys = geom.path("coordinates");
                    if (!polys.isArray() || polys.isEmpty()) {
                        throw new DataException(at + " (MultiPolygon): 'coordinates' must be a list of polygons");
                    }
                    for (int k = 0; k < polys.size(); k++) {
                        zones.add(zone(at + " (MultiPolygon part " + k + ")", List.of(polys.get(k)), props,
                                label));
                    }
                }
                default -> throw new DataException(at + ": geometry type '" + type
                        + "' is not supported; use Point, Polygon or MultiPolygon");
            }
        }
        return new Threats(points, zones, name);
    }

    /** Refuses a property that is not read, so that a misspelled one is not silently replaced by a default. */
    private static void allowOnly(String at, JsonNode props, List<String> allowed) {
        for (String k : (Iterable<String>) props::fieldNames) {
            if (!allowed.contains(k)) {
                String near = Spelling.nearest(k, allowed);
                throw new DataException(at + ": unknown property '" + k + "'"
                        + (near == null ? "" : "; did you mean " + near + "?") + " Allowed properties: "
                        + String.join(", ", allowed));
            }
        }
    }

    private PointThreat point(String at, JsonNode coords, JsonNode props, String label) {
        allowOnly(at, props, POINT_PROPERTIES);
        double[] ll = position(at, coords);
        String k = props.path("kind").asText(null);
        if (k == null) {
            throw new DataException(at + ": missing property 'kind' (eye-linear, eye-exponential, eye-inverse,"
                    + " radar)");
        }
        ThreatKind kind = ThreatKind.parse(k.trim().toLowerCase(Locale.ROOT));
        if (kind == null) {
            throw new DataException(at + ": property 'kind' is '" + k + "'; allowed values: eye-linear,"
                    + " eye-exponential, eye-inverse, radar");
        }
        double range = number(at, props, "range_m", 1, 100_000, "m", Double.NaN);
        double rate = number(at, props, "rate_per_min", 0, 1000, "per minute", Double.NaN);
        double height = number(at, props, "height_m", 0, 1000, "m", defaultHeightM);
        return new PointThreat(label, kind, ll[0], ll[1], range, rate, height);
    }

    private ThreatZone zone(String at, List<JsonNode> polygon, JsonNode props, String label) {
        allowOnly(at, props, ZONE_PROPERTIES);
        String m = props.path("mode").asText(null);
        if (m == null) {
            throw new DataException(at + ": missing property 'mode' (no-go or penalty)");
        }
        ThreatZone.Mode mode = switch (m.trim().toLowerCase(Locale.ROOT)) {
            case "no-go" -> ThreatZone.Mode.NO_GO;
            case "penalty" -> ThreatZone.Mode.PENALTY;
            default -> throw new DataException(at + ": property 'mode' is '" + m + "'; allowed values: no-go,"
                    + " penalty");
        };
        double penalty = mode == ThreatZone.Mode.PENALTY
                ? number(at, props, "penalty_s_per_s", 0, 1000, "s per s", Double.NaN) : 0;
        JsonNode rings = polygon.get(0);
        if (!rings.isArray() || rings.isEmpty()) {
            throw new DataException(at + ": 'coordinates' must be a list of rings");
        }
        List<double[][]> out = new ArrayList<>();
        for (int r = 0; r < rings.size(); r++) {
            JsonNode ring = rings.get(r);
            if (!ring.isArray() || ring.size() < 4) {
                throw new DataException(at + ": ring " + r + " needs at least 4 positions (a closed triangle)");
            }
            double[] la = new double[ring.size()];
            double[] lo = new double[ring.size()];
            for (int p = 0; p < ring.size(); p++) {
                double[] ll = position(at + " ring " + r + " position " + p, ring.get(p));
                la[p] = ll[0];
                lo[p] = ll[1];
            }
            out.add(new double[][]{la, lo});
        }
        return new ThreatZone(label, mode, penalty, out);
    }

    private static double[] position(String at, JsonNode c) {
        if (!c.isArray() || c.size() < 2 || !c.get(0).isNumber() || !c.get(1).isNumber()) {
            throw new DataException(at + ": coordinates must be [longitude, latitude] in degrees");
        }
        double lon = c.get(0).asDouble();
        double lat = c.get(1).asDouble();
        if (!(lon >= -180 && lon <= 180) || !(lat >= -90 && lat <= 90)) {
            throw new DataException(at + ": position [" + lon + ", " + lat + "] is not a longitude -180 .. 180"
                    + " and latitude -90 .. 90");
        }
        return new double[]{lat, lon};
    }

    private static double number(String at, JsonNode props, String key, double min, double max, String unit,
                                 double dflt) {
        JsonNode v = props.get(key);
        if (v == null || v.isNull()) {
            if (Double.isNaN(dflt)) {
                throw new DataException(at + ": missing property '" + key + "' (" + ConfigNode.range(min, max, unit)
                        + ")");
            }
            return dflt;
        }
        if (!v.isNumber() || !(v.asDouble() >= min && v.asDouble() <= max)) {
            throw new DataException(at + ": property '" + key + "' is " + v + ", outside the allowed range "
                    + ConfigNode.range(min, max, unit));
        }
        return v.asDouble();
    }
}
