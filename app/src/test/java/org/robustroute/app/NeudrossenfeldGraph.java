package org.robustroute.app;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.robustroute.graph.BBox;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.GeoMath;
import org.robustroute.graph.Graph;
import org.robustroute.graph.NodeKind;
import org.robustroute.graph.Progress;
import org.robustroute.graph.RoadSpeeds;
import org.robustroute.graph.osm.OsmImporter;
import org.robustroute.graph.osm.RoadConfig;
import org.robustroute.terrain.TerrainMerger;
import org.robustroute.terrain.TerrainParams;
import org.robustroute.terrain.TerrainPreprocessor;

/**
 * The real merged road + terrain graph of a 2.9 km x 3.3 km part of North Bayreuth east of Neudrossenfeld
 * (20 m terrain grid from the SRTM DEM and the LAS class raster), built once per test JVM and shared by the
 * tests that compare weathers on it.
 */
public final class NeudrossenfeldGraph {
    public static final Path ROOT = Path.of(System.getProperty("robustroute.root", "."));
    public static final Path DATA = ROOT.resolve("../shared/data").normalize();
    public static final BBox AREA = BBox.parse("11.52,49.99,11.56,50.02");
    /** Two road points whose dry fastest route cuts across fields, degrees. */
    public static final double[] FROM = {50.00682, 11.55284};
    public static final double[] TO = {50.01682, 11.52331};

    private static NeudrossenfeldGraph instance;

    public final ConfigSource config;
    public final RoadSpeeds speeds;
    public final Graph graph;
    private final Graph roads;
    private final TerrainParams params;
    private Graph records;

    private NeudrossenfeldGraph() {
        Path osm = DATA.resolve("north-bayreuth.osm.pbf");
        Path dem = DATA.resolve("north-bayreuth_srtm3_dem.tif");
        Path las = DATA.resolve("north-bayreuth_landclass_las.tif");
        for (Path p : List.of(osm, dem, las)) {
            assertThat(Files.isRegularFile(p)).as("North Bayreuth data file missing: %s", p).isTrue();
        }
        config = new ConfigSource(ROOT.resolve("config"));
        speeds = RoadConfig.load(config);
        roads = OsmImporter.importFile(osm, speeds, Progress.NONE).graph();
        params = TerrainParams.load(config).withBbox(AREA);
        graph = TerrainPreprocessor.run(roads, osm, List.of(dem), List.of(las), params, Double.NaN, config,
                Progress.NONE).graph();
    }

    /** @return the shared graph, built on first use */
    public static synchronized NeudrossenfeldGraph get() {
        if (instance == null) {
            instance = new NeudrossenfeldGraph();
        }
        return instance;
    }

    /**
     * @return the same merge with the terrain stored as edge records
     * ({@link TerrainMerger.Representation#EDGE_RECORDS}, as the first rounds stored it): its nodes are the live
     * nodes of {@link #graph} in id order; built on first use
     */
    public synchronized Graph records() {
        if (records == null) {
            records = TerrainPreprocessor.run(roads, DATA.resolve("north-bayreuth.osm.pbf"),
                    List.of(DATA.resolve("north-bayreuth_srtm3_dem.tif")),
                    List.of(DATA.resolve("north-bayreuth_landclass_las.tif")), params, Double.NaN, null,
                    TerrainPreprocessor.NO_DEFAULT_CLASS, config, Progress.NONE,
                    TerrainMerger.Representation.EDGE_RECORDS).merge().graph();
        }
        return records;
    }

    /** @return the road node nearest to {lat, lon} */
    public int nearestRoadNode(double[] ll) {
        int best = -1;
        double bestD = Double.MAX_VALUE;
        for (int n = 0; n < graph.nodeCount(); n++) {
            if (!graph.isNode(n) || graph.nodeKind(n) != NodeKind.ROAD) {
                continue;
            }
            double d = GeoMath.haversine(ll[0], ll[1], graph.lat(n), graph.lon(n));
            if (d < bestD) {
                bestD = d;
                best = n;
            }
        }
        assertThat(bestD).as("road node near %s,%s", ll[0], ll[1]).isLessThan(50);
        return best;
    }
}
