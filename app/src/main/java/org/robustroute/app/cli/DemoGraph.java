package org.robustroute.app.cli;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphFile;
import org.robustroute.graph.RoadSpeeds;
import org.robustroute.graph.osm.ImportResult;
import org.robustroute.graph.osm.OsmImporter;
import org.robustroute.graph.routing.LandmarkConfig;
import org.robustroute.graph.routing.Landmarks;
import org.robustroute.graph.util.Checksums;
import org.robustroute.terrain.TerrainMerger;
import org.robustroute.terrain.TerrainParams;
import org.robustroute.terrain.TerrainPreprocessor;

/**
 * The demo's merged road + terrain graph of North Bayreuth: reused from the output folder when it was built from
 * the same OSM file, rasters, grid spacing and road grade window under the current OSM reading rules
 * ({@link OsmImporter#READER_VERSION}), otherwise imported, merged and written.
 */
final class DemoGraph {
    private DemoGraph() {
    }

    static Graph loadOrBuild(Path dataDir, Path graphFile, RoadSpeeds speeds, ConfigSource cs,
                             ConsoleProgress progress) {
        Path osm = dataDir.resolve(DataLocator.OSM);
        Path dem = dataDir.resolve(DataLocator.DEM);
        Path classes = dataDir.resolve(DataLocator.CLASSES);
        for (Path p : List.of(dem, classes)) {
            if (!Files.isRegularFile(p)) {
                throw new DataException("the demo needs " + p + " beside " + osm.getFileName() + " in " + dataDir);
            }
        }
        TerrainParams params = TerrainParams.load(cs);
        Map<String, String> want = Map.of(
                "source.osm.sha256", Checksums.sha256(osm, "OSM file"),
                "terrain.dem.sha256", Checksums.sha256(dem, "elevation raster"),
                "terrain.classes.sha256", Checksums.sha256(classes, "class raster"),
                "terrain.spacing_m", spacing(params.spacingM()),
                "terrain.road_grade_window_m", spacing(params.roadGradeWindowM()),
                "terrain.road_grade_window_min_dem_pixels", spacing(params.roadGradeWindowMinPixels()),
                "terrain.road_cross_slope_max_dem_pixel_m", spacing(params.roadCrossSlopeMaxDemPixelM()),
                // a graph whose terrain is edge records (kept from before the grid) takes twice the file and memory
                "terrain.representation", "grid");
        if (Files.isRegularFile(graphFile)) {
            try {
                Graph g = GraphFile.read(graphFile);
                // the reading rules too: a graph imported under older ones (no incline, grade3 as gravel) is stale
                String reader = g.metadata().getOrDefault("reader", "");
                if (want.entrySet().stream().allMatch(e -> e.getValue().equals(g.metadata().get(e.getKey())))
                        && reader.startsWith("robustroute-osm " + OsmImporter.READER_VERSION + ",")) {
                    System.err.println("reusing " + graphFile
                            + " (built from the same data, spacing and grade window)");
                    refreshLandmarks(g, graphFile, cs, progress);
                    return g;
                }
                System.err.println(graphFile
                        + " was built from other data, spacing, grade window or terrain storage; rebuilding");
            } catch (DataException e) {
                System.err.println("cannot reuse " + graphFile + " (" + e.getMessage() + "); rebuilding");
            }
        }
        ImportResult roads = OsmImporter.importFile(osm, cs, progress);
        progress.finishLine();
        System.err.println(roads.report().summary());
        TerrainMerger.MergeResult merged = TerrainPreprocessor.run(roads.graph(), osm, List.of(dem), List.of(classes),
                params, Double.NaN, cs, progress);
        progress.finishLine();
        System.err.println(merged.report().summary());
        GraphFile.write(merged.graph(), graphFile, progress);
        progress.finishLine();
        return merged.graph();
    }

    /**
     * Landmarks are the one part of the graph that routing.yaml, not the data, decides: a reused graph whose
     * landmarks differ from it gets them computed again (seconds, not the minutes of a rebuild) and is written back.
     */
    private static void refreshLandmarks(Graph g, Path graphFile, ConfigSource cs, ConsoleProgress progress) {
        LandmarkConfig want = LandmarkConfig.load(cs);
        String why = landmarkMismatch(g.landmarks(), want);
        if (why == null) {
            return;
        }
        System.err.println(graphFile + ": " + why + "; computing them again");
        g.attachLandmarks(want.count() == 0 || g.liveNodeCount() == 0 ? null
                : Landmarks.compute(g, want.speeds(), want.count(), progress));
        progress.finishLine();
        GraphFile.write(g, graphFile, progress);
        progress.finishLine();
    }

    /** @return why the graph's landmarks are not those routing.yaml asks for, or null when they are */
    static String landmarkMismatch(Landmarks have, LandmarkConfig want) {
        int count = have == null ? 0 : have.count();
        if (count != want.count()) {
            return "its graph has " + count + " landmarks, routing.yaml asks for " + want.count();
        }
        if (have != null && !have.speeds().equals(want.speeds())) {
            return "its landmarks were computed on another lower-bound metric than routing.yaml's";
        }
        return null;
    }

    private static String spacing(double v) {
        return v == Math.rint(v) ? String.valueOf((long) v) : String.valueOf(v);
    }
}
