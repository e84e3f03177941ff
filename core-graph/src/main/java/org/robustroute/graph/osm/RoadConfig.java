package org.robustroute.graph.osm;

import java.util.ArrayList;
import java.util.EnumMap;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.graph.RoadClass;
import org.robustroute.graph.RoadSpeeds;
import org.robustroute.graph.Surface;
import org.robustroute.graph.config.ConfigFiles;
import org.robustroute.graph.config.ConfigNode;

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
    private static final String[] SECTIONS = {"highways", "implicit_maxspeed_kmh", "osm_surfaces", "osm_track_types"};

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
        return parse(ConfigFiles.open(source, FILE));
    }

    /**
     * @param source where to find {@code roads.yaml}
     * @return the mapping of OSM surface values to friction categories ({@code osm_surfaces}, and each highway
     *         class's {@code default_surface})
     * @throws DataException when the file is missing, not YAML, or a field is missing or unknown
     */
    public static SurfaceRules loadSurfaces(ConfigSource source) {
        return parseSurfaces(ConfigFiles.open(source, FILE));
    }

    /** Both loaders read the same file, so both refuse the same unknown keys. */
    private static void checkKeys(ConfigNode root) {
        root.allowOnly(SECTIONS);
        ConfigNode highways = root.optionalChild("highways");
        if (highways != null) {
            highways.allowOnly(knownClasses());
            for (String k : highways.keys()) {
                highways.child(k).allowOnly("speed_kmh", "default_surface");
            }
        }
    }

    static SurfaceRules parseSurfaces(ConfigNode root) {
        checkKeys(root);
        if (!root.has("osm_surfaces")) {
            throw new DataException(root.file() + ": field 'osm_surfaces' is missing; it must map each friction"
                    + " category (" + String.join(", ", categories()) + ") to a list of OSM surface values");
        }
        ConfigNode surfaces = root.child("osm_surfaces");
        surfaces.allowOnly(categories());
        Map<String, Surface> byValue = new HashMap<>();
        for (String name : surfaces.keys()) {
            Surface category = category(name);
            for (String v : surfaces.texts(name)) {
                String value = v.trim().toLowerCase(Locale.ROOT);
                Surface before = byValue.put(value, category);
                if (before != null && before != category) {
                    throw surfaces.error(name, "lists surface '" + value + "' that is also listed under"
                            + " osm_surfaces." + before.configName() + "; list it once");
                }
            }
        }
        Map<RoadClass, Surface> classDefault = new EnumMap<>(RoadClass.class);
        ConfigNode highways = root.optionalChild("highways");
        if (highways != null) {
            for (String k : highways.keys()) {
                RoadClass c = RoadClass.fromOsm(k);
                ConfigNode h = highways.child(k);
                String d = h.choiceOr("default_surface", null, categories().toArray(String[]::new));
                if (c != null && d != null) {
                    classDefault.put(c, category(d));
                }
            }
        }
        Map<String, Surface> byTrackType = new HashMap<>();
        ConfigNode tracks = root.optionalChild("osm_track_types");
        if (tracks != null) {
            for (String k : tracks.keys()) {
                byTrackType.put(k.trim().toLowerCase(Locale.ROOT),
                        category(tracks.choice(k, categories().toArray(String[]::new))));
            }
        }
        return new SurfaceRules(byValue, classDefault, byTrackType);
    }

    private static Surface category(String name) {
        for (Surface s : Surface.values()) {
            if (s.configName().equals(name)) {
                return s;
            }
        }
        throw new IllegalStateException("checked category " + name);
    }

    private static List<String> categories() {
        List<String> out = new ArrayList<>();
        for (Surface s : Surface.values()) {
            out.add(s.configName());
        }
        return out;
    }

    /** @return the validated speeds of the parsed {@code roads.yaml} */
    static RoadSpeeds parse(ConfigNode root) {
        checkKeys(root);
        ConfigNode highways = root.has("highways") ? root.child("highways") : null;
        if (highways == null || highways.keys().isEmpty()) {
            throw new DataException(root.file() + ": field 'highways' is missing or empty; it must map each drivable"
                    + " OSM highway class to { speed_kmh: N }");
        }
        Map<RoadClass, Double> byClass = new EnumMap<>(RoadClass.class);
        for (String k : highways.keys()) {
            byClass.put(RoadClass.fromOsm(k), highways.child(k).number("speed_kmh", 1, MAX_PLAUSIBLE_KMH, "km/h"));
        }
        Map<String, Double> codes = new LinkedHashMap<>();
        ConfigNode implicit = root.optionalChild("implicit_maxspeed_kmh");
        if (implicit != null) {
            for (String code : implicit.keys()) {
                codes.put(code, implicit.number(code, 1, MAX_PLAUSIBLE_KMH, "km/h"));
            }
        }
        return new RoadSpeeds(byClass, codes);
    }

    private static List<String> knownClasses() {
        List<String> out = new ArrayList<>();
        for (RoadClass c : RoadClass.values()) {
            if (c != RoadClass.NONE) {
                out.add(c.osmValue());
            }
        }
        return out;
    }
}
