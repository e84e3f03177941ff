package org.robustroute.graph.osm;

import java.util.EnumMap;
import java.util.HashMap;
import java.util.Locale;
import java.util.Map;
import org.robustroute.graph.RoadClass;
import org.robustroute.graph.Surface;

/**
 * Maps OSM {@code surface=*} values to the friction categories of MODELS.md section 4, as
 * {@code config/roads.yaml} lists them ({@code osm_surfaces} and each class's {@code default_surface}).
 */
public final class SurfaceRules {
    private final Map<String, Surface> byOsmValue;
    private final EnumMap<RoadClass, Surface> classDefault;

    /**
     * @param byOsmValue   OSM value (lower case) to category
     * @param classDefault category of a way of the class without a known surface; classes missing here get asphalt
     */
    public SurfaceRules(Map<String, Surface> byOsmValue, Map<RoadClass, Surface> classDefault) {
        this.byOsmValue = new HashMap<>(byOsmValue);
        this.classDefault = new EnumMap<>(RoadClass.class);
        this.classDefault.putAll(classDefault);
    }

    /**
     * @param osmSurface the way's {@code surface} tag, may be null
     * @param c          the way's class
     * @return the category: the listed one, concrete for any {@code concrete*} value, else the class default
     */
    public Surface surface(String osmSurface, RoadClass c) {
        if (osmSurface != null) {
            String s = osmSurface.trim().toLowerCase(Locale.ROOT);
            Surface listed = byOsmValue.get(s);
            if (listed != null) {
                return listed;
            }
            if (s.startsWith("concrete")) {
                return Surface.CONCRETE;
            }
        }
        return classDefault(c);
    }

    /** @return the category of a way of the class without a known surface tag */
    public Surface classDefault(RoadClass c) {
        return classDefault.getOrDefault(c, Surface.ASPHALT);
    }
}
