package org.robustroute.graph.osm;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.dataformat.yaml.YAMLFactory;
import java.io.IOException;
import java.io.InputStream;
import java.util.EnumMap;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.graph.RoadClass;
import org.robustroute.graph.RoadSpeeds;
import org.robustroute.graph.Surface;

/**
 * Loads {@code config/roads.yaml}: the drivable highway classes with their typical speed (km/h), the speeds
 * that implicit maxspeed codes such as {@code DE:urban} stand for, and the friction category of OSM surfaces.
 * Every value is checked; a bad one gives a {@link DataException} naming the file and the field.
 */
public final class RoadConfig {
    /** Name of the file inside the config directory. */
    public static final String FILE = "roads.yaml";
    /** Largest speed accepted in the file, km/h: anything above is a typo. */
    private static final double MAX_PLAUSIBLE_KMH = 300;

    private RoadConfig() {
    }

    /** @return the speeds of the packaged defaults, or of the override directory when one is set */
    public static RoadSpeeds load() {
        return load(ConfigSource.defaults());
    }

    /**
     * @param source where to find {@code roads.yaml}
     * @return the validated speeds
     * @throws DataException when the file is missing, not YAML, or a field is missing or out of range
     */
    public static RoadSpeeds load(ConfigSource source) {
        String where = source.describe(FILE);
        return parse(read(source, where), where);
    }

    /**
     * @param source where to find {@code roads.yaml}
     * @return the mapping of OSM surface values to friction categories ({@code osm_surfaces}, and each highway
     *         class's {@code default_surface})
     * @throws DataException when the file is missing, not YAML, or a field is missing or unknown
     */
    public static SurfaceRules loadSurfaces(ConfigSource source) {
        String where = source.describe(FILE);
        return parseSurfaces(read(source, where), where);
    }

    private static JsonNode read(ConfigSource source, String where) {
        try (InputStream in = source.open(FILE)) {
            return new ObjectMapper(new YAMLFactory()).readTree(in);
        } catch (JsonProcessingException e) {
            String pos = e.getLocation() == null ? ""
                    : " at line " + e.getLocation().getLineNr() + ", column " + e.getLocation().getColumnNr();
            throw new DataException(where + " is not valid YAML" + pos + ": " + e.getOriginalMessage()
                    + ". Fix the file or remove it to use the packaged defaults.", e);
        } catch (IOException e) {
            throw new DataException("cannot read " + where + ": " + e.getMessage(), e);
        }
    }

    static SurfaceRules parseSurfaces(JsonNode root, String where) {
        if (root == null || !root.isObject()) {
            throw new DataException(where + ": expected a mapping with 'highways' and 'osm_surfaces'");
        }
        JsonNode surfaces = root.get("osm_surfaces");
        if (surfaces == null || !surfaces.isObject()) {
            throw new DataException(where + ": field 'osm_surfaces' is missing; it must map each friction category ("
                    + categories() + ") to a list of OSM surface values");
        }
        Map<String, Surface> byValue = new HashMap<>();
        for (Map.Entry<String, JsonNode> e : surfaces.properties()) {
            String field = "osm_surfaces." + e.getKey();
            Surface category = category(e.getKey(), where, field);
            if (!e.getValue().isArray()) {
                throw new DataException(where + ": field '" + field + "' must be a list of OSM surface values");
            }
            for (JsonNode v : e.getValue()) {
                String value = v.asText().trim().toLowerCase(Locale.ROOT);
                Surface before = byValue.put(value, category);
                if (before != null && before != category) {
                    throw new DataException(where + ": field '" + field + "': surface '" + value + "' is also listed"
                            + " under osm_surfaces." + before.configName() + "; list it once");
                }
            }
        }
        Map<RoadClass, Surface> classDefault = new EnumMap<>(RoadClass.class);
        JsonNode highways = root.get("highways");
        if (highways != null && highways.isObject()) {
            for (Map.Entry<String, JsonNode> e : highways.properties()) {
                RoadClass c = RoadClass.fromOsm(e.getKey());
                JsonNode d = e.getValue() == null ? null : e.getValue().get("default_surface");
                if (c != null && d != null && !d.isNull()) {
                    classDefault.put(c, category(d.asText(), where, "highways." + e.getKey() + ".default_surface"));
                }
            }
        }
        return new SurfaceRules(byValue, classDefault);
    }

    private static Surface category(String name, String where, String field) {
        for (Surface s : Surface.values()) {
            if (s.configName().equals(name)) {
                return s;
            }
        }
        throw new DataException(where + ": field '" + field + "': unknown surface category '" + name
                + "'; known categories are " + categories());
    }

    private static String categories() {
        StringBuilder sb = new StringBuilder();
        for (Surface s : Surface.values()) {
            sb.append(sb.length() == 0 ? "" : ", ").append(s.configName());
        }
        return sb.toString();
    }

    /**
     * @param root  the parsed YAML tree
     * @param where the file name used in messages
     * @return the validated speeds
     */
    static RoadSpeeds parse(JsonNode root, String where) {
        if (root == null || !root.isObject()) {
            throw new DataException(where + ": expected a mapping with 'highways' and 'implicit_maxspeed_kmh'");
        }
        JsonNode highways = root.get("highways");
        if (highways == null || !highways.isObject() || highways.isEmpty()) {
            throw new DataException(where + ": field 'highways' is missing or empty; it must map each drivable"
                    + " OSM highway class to { speed_kmh: N }");
        }
        Map<RoadClass, Double> byClass = new EnumMap<>(RoadClass.class);
        for (Map.Entry<String, JsonNode> e : highways.properties()) {
            String field = "highways." + e.getKey();
            RoadClass c = RoadClass.fromOsm(e.getKey());
            if (c == null) {
                throw new DataException(where + ": field '" + field + "': unknown highway class; known classes are "
                        + knownClasses());
            }
            JsonNode speed = e.getValue() == null ? null : e.getValue().get("speed_kmh");
            byClass.put(c, speed(speed, where, field + ".speed_kmh"));
        }
        Map<String, Double> codes = new LinkedHashMap<>();
        JsonNode implicit = root.get("implicit_maxspeed_kmh");
        if (implicit != null && !implicit.isNull()) {
            if (!implicit.isObject()) {
                throw new DataException(where + ": field 'implicit_maxspeed_kmh' must map codes such as DE:urban"
                        + " to a speed in km/h");
            }
            for (Map.Entry<String, JsonNode> e : implicit.properties()) {
                codes.put(e.getKey(), speed(e.getValue(), where, "implicit_maxspeed_kmh." + e.getKey()));
            }
        }
        return new RoadSpeeds(byClass, codes);
    }

    private static double speed(JsonNode n, String where, String field) {
        if (n == null || n.isNull()) {
            throw new DataException(where + ": field '" + field + "' is missing; give a speed in km/h");
        }
        if (!n.isNumber()) {
            throw new DataException(where + ": field '" + field + "' must be a number of km/h, not '"
                    + n.asText() + "'");
        }
        double v = n.doubleValue();
        if (!(v > 0 && v <= MAX_PLAUSIBLE_KMH)) {
            throw new DataException(where + ": field '" + field + "' is " + n.asText()
                    + " km/h; it must be above 0 and at most " + (int) MAX_PLAUSIBLE_KMH);
        }
        return v;
    }

    private static String knownClasses() {
        StringBuilder sb = new StringBuilder();
        for (RoadClass c : RoadClass.values()) {
            if (c != RoadClass.NONE) {
                sb.append(sb.length() == 0 ? "" : ", ").append(c.osmValue());
            }
        }
        return sb.toString();
    }
}
