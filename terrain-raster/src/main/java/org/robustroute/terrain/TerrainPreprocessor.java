package org.robustroute.terrain;

import java.nio.file.Path;
import java.util.List;
import org.robustroute.graph.BBox;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Progress;
import org.robustroute.graph.routing.LandmarkConfig;
import org.robustroute.graph.routing.Landmarks;

/**
 * The whole terrain step from files, for the command line and the preprocessing wizard: opens the elevation and
 * class rasters (or derives the classes from the OSM file), merges them with the road graph and closes them.
 */
public final class TerrainPreprocessor {
    private TerrainPreprocessor() {
    }

    /**
     * @param roads          the road graph imported from {@code osm}
     * @param osm            the OSM file (used when {@code classFiles} is empty, to derive the classes)
     * @param demFiles       elevation rasters; empty for a graph without heights
     * @param classFiles     class rasters; empty to derive the classes from the OSM file
     * @param params         grid settings (spacing, neighbours, area)
     * @param classPixelM    pixel size of classes derived from OSM, metres; NaN for the landcover.yaml default
     * @param config         where landcover.yaml is found
     * @param progress       progress and cancel
     * @return the merged graph and the report; metadata records where the classes came from
     */
    public static TerrainMerger.MergeResult run(Graph roads, Path osm, List<Path> demFiles, List<Path> classFiles,
                                                TerrainParams params, double classPixelM, ConfigSource config,
                                                Progress progress) {
        return run(roads, osm, demFiles, classFiles, params, classPixelM, null, config, progress);
    }

    /**
     * As {@link #run(Graph, Path, List, List, TerrainParams, double, ConfigSource, Progress)}; classes derived
     * from OSM are also written to {@code writeClasses} (a GeoTIFF) when it is not null.
     */
    public static TerrainMerger.MergeResult run(Graph roads, Path osm, List<Path> demFiles, List<Path> classFiles,
                                                TerrainParams params, double classPixelM, Path writeClasses,
                                                ConfigSource config, Progress progress) {
        return run(roads, osm, demFiles, classFiles, params, classPixelM, writeClasses, NO_DEFAULT_CLASS, config,
                progress).merge();
    }

    /**
     * Computes the ALT landmarks of {@code routing.yaml} ({@link LandmarkConfig}) for the merged graph and attaches
     * them, so that the graph file carries them; nothing when the count is 0.
     */
    static void prepareLandmarks(Graph g, ConfigSource config, Progress progress) {
        LandmarkConfig lc = LandmarkConfig.load(config);
        if (lc.count() > 0 && g.liveNodeCount() > 0) {
            g.attachLandmarks(Landmarks.compute(g, lc.speeds(), lc.count(), progress));
        }
    }

    /** {@code defaultClass} value for "no default class": uncovered ground stays impassable. */
    public static final int NO_DEFAULT_CLASS = -1;

    /** The merge and the share of the area that got the default class (0 without one). */
    public record Outcome(TerrainMerger.MergeResult merge, double defaultClassShare) {
    }

    /**
     * As {@link #run(Graph, Path, List, List, TerrainParams, double, Path, ConfigSource, Progress)}, and the
     * ground no class raster or OSM landcover covers gets {@code defaultClass} (see {@link DefaultClasses});
     * {@link #NO_DEFAULT_CLASS} leaves it impassable.
     */
    public static Outcome run(Graph roads, Path osm, List<Path> demFiles, List<Path> classFiles,
                              TerrainParams params, double classPixelM, Path writeClasses, int defaultClass,
                              ConfigSource config, Progress progress) {
        return run(roads, osm, demFiles, classFiles, params, classPixelM, writeClasses, defaultClass, config,
                progress, TerrainMerger.Representation.GRID);
    }

    /**
     * As {@link #run(Graph, Path, List, List, TerrainParams, double, Path, int, ConfigSource, Progress)}, storing
     * the terrain as asked (the implicit grid, or the edge records of the first rounds for comparison).
     */
    public static Outcome run(Graph roads, Path osm, List<Path> demFiles, List<Path> classFiles,
                              TerrainParams params, double classPixelM, Path writeClasses, int defaultClass,
                              ConfigSource config, Progress progress, TerrainMerger.Representation representation) {
        long cache = params.cacheBytes();
        ElevationSource dem = demFiles.isEmpty() ? null : Rasters.openElevation(cache, demFiles.toArray(Path[]::new));
        ClassSource classes = null;
        double share = 0;
        try {
            BBox area = params.bbox() != null ? params.bbox() : roads.bounds();
            // classes made here (derived from OSM, or the default) cover only where the DEM has heights
            if (dem != null && (classFiles.isEmpty() || defaultClass != NO_DEFAULT_CLASS)) {
                BBox e = dem.extent();
                area = new BBox(Math.max(area.minLon(), e.minLon()), Math.max(area.minLat(), e.minLat()),
                        Math.min(area.maxLon(), e.maxLon()), Math.min(area.maxLat(), e.maxLat()));
                if (area.isEmpty()) {
                    throw new DataException("the elevation raster " + String.join(", ", dem.names())
                            + " (" + dem.describeExtent() + ") does not overlap the OSM area " + roads.bounds());
                }
            }
            if (classFiles.isEmpty()) {
                if (osm == null) {
                    throw new DataException("no class raster given and no OSM file to derive the classes from");
                }
                OsmLandcover lc = OsmLandcover.load(config);
                double px = Double.isNaN(classPixelM) ? lc.pixelM() : classPixelM;
                classes = writeClasses == null ? lc.derive(osm, area, px, progress)
                        : lc.deriveAndWrite(osm, area, px, writeClasses, progress);
            } else {
                classes = Rasters.openClasses(cache, classFiles.toArray(Path[]::new));
            }
            if (defaultClass != NO_DEFAULT_CLASS) {
                ClassSource given = classes;
                classes = null;
                DefaultClasses.Result d = DefaultClasses.apply(given, defaultClass, area, params);
                classes = d.classes();
                share = d.defaultShare();
            }
            TerrainMerger.MergeResult merged = TerrainMerger.merge(roads, dem, classes, params, progress,
                    representation);
            prepareLandmarks(merged.graph(), config, progress);
            return new Outcome(merged, share);
        } finally {
            if (classes != null) {
                classes.close();
            }
            if (dem != null) {
                dem.close();
            }
        }
    }
}
