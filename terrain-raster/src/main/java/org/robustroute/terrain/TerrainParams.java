package org.robustroute.terrain;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.robustroute.graph.BBox;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.graph.config.ConfigFiles;
import org.robustroute.graph.config.ConfigNode;

/**
 * Settings of the terrain grid and its merge with the road graph, loaded from {@code config/terrain.yaml}.
 * Immutable; the {@code with...} methods return changed copies.
 */
public final class TerrainParams {
    /** Config file name inside the config directory. */
    public static final String FILE = "terrain.yaml";

    private final double spacingM;
    private final int neighbours;
    private final boolean[] buildable = new boolean[256];
    private final boolean[] water = new boolean[256];
    private final boolean[] known = new boolean[256];
    private final int[] rank = new int[256];
    private final int[] order;
    private final int linkMax;
    private final double linkRadiusDiagonals;
    private final long cacheBytes;
    private final BBox bbox;
    private final double roadGradeWindowM;
    private final double roadGradeWindowMinPixels;
    private final double roadCrossSlopeMaxDemPixelM;

    private TerrainParams(double spacingM, int neighbours, int[] buildableCodes, int[] waterCodes, int[] knownCodes,
                          int[] order, int linkMax, double linkRadiusDiagonals, long cacheBytes,
                          double roadGradeWindowM, double roadGradeWindowMinPixels, double roadCrossSlopeMaxDemPixelM,
                          BBox bbox) {
        this.roadGradeWindowM = roadGradeWindowM;
        this.roadCrossSlopeMaxDemPixelM = roadCrossSlopeMaxDemPixelM;
        this.roadGradeWindowMinPixels = roadGradeWindowMinPixels;
        this.spacingM = spacingM;
        this.neighbours = neighbours;
        for (int c : buildableCodes) {
            buildable[c] = true;
        }
        for (int c : waterCodes) {
            water[c] = true;
        }
        for (int c : knownCodes) {
            known[c] = true;
        }
        Arrays.fill(rank, -1);
        for (int i = 0; i < order.length; i++) {
            rank[order[i]] = i;
        }
        this.order = order.clone();
        this.linkMax = linkMax;
        this.linkRadiusDiagonals = linkRadiusDiagonals;
        this.cacheBytes = cacheBytes;
        this.bbox = bbox;
    }

    /** Loads {@code terrain.yaml} from the config source. */
    public static TerrainParams load(ConfigSource config) {
        ConfigNode n = ConfigFiles.open(config, FILE);
        n.allowOnly("spacing_m", "neighbours", "buildable_classes", "water_classes", "known_classes",
                "restrictiveness_order", "link_max_per_road_node", "link_radius_diagonals", "tile_cache_mb",
                "road_grade_window_m", "road_grade_window_min_dem_pixels", "road_cross_slope_max_dem_pixel_m");
        return create(n.number("spacing_m"), n.integer("neighbours"), classCodes(n, "buildable_classes"),
                classCodes(n, "water_classes"), classCodes(n, "known_classes"), classCodes(n, "restrictiveness_order"),
                n.integer("link_max_per_road_node"), n.number("link_radius_diagonals"),
                (long) (n.number("tile_cache_mb", 1, 1 << 20, "MB") * (1 << 20)),
                n.number("road_grade_window_m", 1, 10_000, "m"),
                n.number("road_grade_window_min_dem_pixels", 0, 10, "DEM pixels"),
                n.number("road_cross_slope_max_dem_pixel_m", 0, 1000, "m"), null, n.file());
    }

    private static int[] classCodes(ConfigNode n, String key) {
        return n.integers(key, 0, 255, "(LAS class code)");
    }

    /**
     * Builds and validates settings.
     *
     * @param where name of the source, for messages
     */
    static TerrainParams create(double spacing, int neighbours, int[] buildable, int[] water, int[] known,
                                int[] order, int linkMax, double radius, long cacheBytes, double gradeWindowM,
                                double gradeWindowMinPixels, double crossSlopeMaxPixelM, BBox bbox, String where) {
        if (!(spacing >= 1 && spacing <= 10_000)) {
            throw new DataException(where + ": spacing_m must be between 1 and 10000 metres, not " + spacing);
        }
        if (neighbours != 8 && neighbours != 16) {
            throw new DataException(where + ": neighbours must be 8 or 16, not " + neighbours);
        }
        if (linkMax < 0 || linkMax > 16) {
            throw new DataException(where + ": link_max_per_road_node must be 0..16, not " + linkMax);
        }
        if (!(radius > 0 && radius <= 4)) {
            throw new DataException(where + ": link_radius_diagonals must be in (0, 4], not " + radius);
        }
        if (cacheBytes < (1 << 20)) {
            throw new DataException(where + ": tile_cache_mb must be at least 1");
        }
        List<Integer> orderList = new ArrayList<>();
        for (int c : order) {
            orderList.add(c);
        }
        for (int c : buildable) {
            if (!orderList.contains(c)) {
                throw new DataException(where + ": buildable class " + c + " is missing from restrictiveness_order");
            }
        }
        for (int c : known) {
            if (c == 0) {
                throw new DataException(where + ": class 0 is reserved for road edges and cannot be a known class");
            }
        }
        for (int c : buildable) {
            if (!contains(known, c)) {
                throw new DataException(where + ": buildable class " + c + " is not in known_classes");
            }
        }
        if (!(gradeWindowM >= 1 && gradeWindowM <= 10_000)) {
            throw new DataException(where + ": road_grade_window_m must be between 1 and 10000 metres, not "
                    + gradeWindowM);
        }
        if (!(gradeWindowMinPixels >= 0 && gradeWindowMinPixels <= 10)) {
            throw new DataException(where + ": road_grade_window_min_dem_pixels must be between 0 and 10, not "
                    + gradeWindowMinPixels);
        }
        if (!(crossSlopeMaxPixelM >= 0 && crossSlopeMaxPixelM <= 1000)) {
            throw new DataException(where + ": road_cross_slope_max_dem_pixel_m must be between 0 and 1000 metres, not "
                    + crossSlopeMaxPixelM);
        }
        return new TerrainParams(spacing, neighbours, buildable, water, known, order, linkMax, radius, cacheBytes,
                gradeWindowM, gradeWindowMinPixels, crossSlopeMaxPixelM, bbox);
    }

    private static boolean contains(int[] a, int v) {
        for (int x : a) {
            if (x == v) {
                return true;
            }
        }
        return false;
    }

    /** @return grid spacing, metres */
    public double spacingM() {
        return spacingM;
    }

    /** @return 8 or 16 */
    public int neighbours() {
        return neighbours;
    }

    /** @return the explicit study area, or null to use the road graph's box intersected with the rasters */
    public BBox bbox() {
        return bbox;
    }

    /** @return memory for decoded raster blocks per raster file, bytes */
    public long cacheBytes() {
        return cacheBytes;
    }

    /** @return most link edges (pairs) per road node */
    public int linkMax() {
        return linkMax;
    }

    /** @return link search radius, metres */
    public double linkRadiusM() {
        return linkRadiusDiagonals * spacingM * Math.sqrt(2);
    }

    /** @return true when any vehicle may cross the class */
    public boolean isBuildable(int code) {
        return code >= 0 && code < 256 && buildable[code];
    }

    /** @return true for water classes */
    public boolean isWater(int code) {
        return code >= 0 && code < 256 && water[code];
    }

    /** @return true when the code is a class the rasters may hold */
    public boolean isKnown(int code) {
        return code >= 0 && code < 256 && known[code];
    }

    /** @return position in the restrictiveness order (higher = more restrictive), -1 when not listed */
    public int restrictiveness(int code) {
        return code >= 0 && code < 256 ? rank[code] : -1;
    }

    private int[] codesOf(boolean[] set) {
        return java.util.stream.IntStream.range(0, 256).filter(i -> set[i]).toArray();
    }

    /** @return a copy with another grid spacing, metres */
    public TerrainParams withSpacing(double metres) {
        return create(metres, neighbours, codesOf(buildable), codesOf(water), codesOf(known), order, linkMax,
                linkRadiusDiagonals, cacheBytes, roadGradeWindowM, roadGradeWindowMinPixels,
                roadCrossSlopeMaxDemPixelM, bbox, "spacing");
    }

    /** @return a copy with 8 or 16 neighbours */
    public TerrainParams withNeighbours(int n) {
        return create(spacingM, n, codesOf(buildable), codesOf(water), codesOf(known), order, linkMax,
                linkRadiusDiagonals, cacheBytes, roadGradeWindowM, roadGradeWindowMinPixels,
                roadCrossSlopeMaxDemPixelM, bbox, "neighbours");
    }

    /** @return a copy restricted to an explicit area (null: the road graph's box intersected with the rasters) */
    public TerrainParams withBbox(BBox box) {
        return new TerrainParams(spacingM, neighbours, codesOf(buildable), codesOf(water), codesOf(known), order,
                linkMax, linkRadiusDiagonals, cacheBytes, roadGradeWindowM, roadGradeWindowMinPixels,
                roadCrossSlopeMaxDemPixelM, box);
    }

    /** @return a copy with another block cache size per raster, bytes */
    public TerrainParams withCacheBytes(long bytes) {
        return create(spacingM, neighbours, codesOf(buildable), codesOf(water), codesOf(known), order, linkMax,
                linkRadiusDiagonals, bytes, roadGradeWindowM, roadGradeWindowMinPixels,
                roadCrossSlopeMaxDemPixelM, bbox, "cache");
    }

    /** @return a copy with another road grade window, metres (1 to 10 000) */
    public TerrainParams withRoadGradeWindow(double metres) {
        return create(spacingM, neighbours, codesOf(buildable), codesOf(water), codesOf(known), order, linkMax,
                linkRadiusDiagonals, cacheBytes, metres, roadGradeWindowMinPixels,
                roadCrossSlopeMaxDemPixelM, bbox, "road grade window");
    }

    /**
     * @return the window over which a road's sustained grade is taken ({@code road_grade_window_m} in
     * terrain.yaml; MODELS.md section 3), metres
     */
    public double roadGradeWindowM() {
        return roadGradeWindowM;
    }

    /**
     * @return the shortest grade window in DEM pixels ({@code road_grade_window_min_dem_pixels}): the window is
     * widened to this many of the DEM's largest pixel sides, since a DEM cannot resolve a grade over less
     */
    public double roadGradeWindowMinPixels() {
        return roadGradeWindowMinPixels;
    }

    /** @return a copy that reads road cross-slopes from DEMs with pixels up to this size, metres (0: never) */
    public TerrainParams withRoadCrossSlopeMaxDemPixel(double metres) {
        return create(spacingM, neighbours, codesOf(buildable), codesOf(water), codesOf(known), order, linkMax,
                linkRadiusDiagonals, cacheBytes, roadGradeWindowM, roadGradeWindowMinPixels, metres, bbox,
                "road cross-slope pixel");
    }

    /**
     * @return the largest DEM pixel side, metres, at which road edges read their cross-slope from the DEM
     * ({@code road_cross_slope_max_dem_pixel_m}; MODELS.md section 3): a coarser DEM shows the hillside, not the
     * road, which is built level across
     */
    public double roadCrossSlopeMaxDemPixelM() {
        return roadCrossSlopeMaxDemPixelM;
    }
}
