package org.robustroute.graph.osm;

import java.util.EnumMap;
import java.util.HashMap;
import java.util.Locale;
import java.util.Map;
import org.robustroute.graph.RoadClass;
import org.robustroute.graph.Surface;

/**
 * Maps OSM {@code surface=*} values to the friction categories of MODELS.md section 4, as
 * {@code config/roads.yaml} lists them ({@code osm_surfaces}, {@code osm_track_types} and each class's
 * {@code default_surface}).
 * <p>
 * A way without a known {@code surface} but with a {@code tracktype} takes the tracktype's category (grade1 firm,
 * grade2 gravel, grade3 mixed, grade4 and grade5 off-road soil by default): a grade1 track is paved-like and does
 * not close after rain like a field. {@code surface} wins where both are tagged, since it says what the ground is;
 * tracktype only says how firm it is.
 */
public final class SurfaceRules {
    private final Map<String, Surface> byOsmValue;
    private final EnumMap<RoadClass, Surface> classDefault;
    private final Map<String, Surface> byTrackType;

    /**
     * @param byOsmValue   OSM value (lower case) to category
     * @param classDefault category of a way of the class without a known surface; classes missing here get asphalt
     */
    public SurfaceRules(Map<String, Surface> byOsmValue, Map<RoadClass, Surface> classDefault) {
        this(byOsmValue, classDefault, Map.of());
    }

    /**
     * @param byTrackType OSM {@code tracktype} value (lower case, for example grade1) to category
     */
    public SurfaceRules(Map<String, Surface> byOsmValue, Map<RoadClass, Surface> classDefault,
                        Map<String, Surface> byTrackType) {
        this.byOsmValue = new HashMap<>(byOsmValue);
        this.classDefault = new EnumMap<>(RoadClass.class);
        this.classDefault.putAll(classDefault);
        this.byTrackType = new HashMap<>(byTrackType);
    }

    /**
     * @param osmSurface the way's {@code surface} tag, may be null
     * @param c          the way's class
     * @return the category: the listed one, concrete for any {@code concrete*} value, else the class default
     */
    public Surface surface(String osmSurface, RoadClass c) {
        return surface(osmSurface, null, c);
    }

    /**
     * @param osmSurface the way's {@code surface} tag, may be null
     * @param trackType  the way's {@code tracktype} tag, may be null
     * @param c          the way's class
     * @return the category of a known surface, else of a known tracktype, else the class default
     */
    public Surface surface(String osmSurface, String trackType, RoadClass c) {
        Surface known = knownSurface(osmSurface);
        if (known != null) {
            return known;
        }
        if (trackType != null) {
            Surface t = byTrackType.get(trackType.trim().toLowerCase(Locale.ROOT));
            if (t != null) {
                return t;
            }
        }
        return classDefault(c);
    }

    private Surface knownSurface(String osmSurface) {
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
        return null;
    }

    /** @return the category of a way of the class without a known surface tag */
    public Surface classDefault(RoadClass c) {
        return classDefault.getOrDefault(c, Surface.ASPHALT);
    }
}
