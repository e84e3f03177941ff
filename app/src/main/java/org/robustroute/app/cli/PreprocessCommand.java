package org.robustroute.app.cli;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import org.robustroute.graph.BBox;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphFile;
import org.robustroute.graph.osm.ImportResult;
import org.robustroute.graph.osm.OsmImporter;
import org.robustroute.terrain.Rasters;
import org.robustroute.terrain.TerrainMerger;
import org.robustroute.terrain.TerrainParams;
import org.robustroute.terrain.TerrainPreprocessor;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/** {@code robustroute preprocess}: OSM roads merged with the off-road terrain grid into a graph file. */
@Command(name = "preprocess", mixinStandardHelpOptions = true,
        description = "Import the OSM roads, build the off-road terrain grid from elevation and land-class rasters"
                + " (or classes derived from OSM) and write the merged graph (.rrg).")
public final class PreprocessCommand implements Callable<Integer> {
    @Option(names = "--osm", required = true, description = "OSM input file (.osm, .osm.gz, .osm.bz2, .pbf)")
    Path osm;

    @Option(names = "--dem", arity = "1..*", description = "elevation rasters: GeoTIFF (any CRS), SRTM .hgt or .hgt.zip")
    List<Path> dem = new ArrayList<>();

    @Option(names = "--classes", arity = "1..*", description = "land-class rasters (GeoTIFF, LAS class codes)")
    List<Path> classes = new ArrayList<>();

    @Option(names = "--classes-from-osm", description = "derive the land classes from the OSM file (config/landcover.yaml)")
    boolean classesFromOsm;

    @Range(min = 0.5, max = 1000, unit = "m")
    @Option(names = "--class-pixel", description = "pixel size of classes derived from OSM, metres (0.5 .. 1000"
            + " m; default: landcover.yaml)")
    Double classPixel;

    @Option(names = "--write-classes", description = "with --classes-from-osm: also write the derived classes as a GeoTIFF")
    Path writeClasses;

    @Range(min = 1, max = 10_000, unit = "m")
    @Option(names = "--spacing", description = "terrain grid spacing, metres (1 .. 10000 m; default:"
            + " config/terrain.yaml)")
    Double spacing;

    @Range(min = 8, max = 16)
    @Option(names = "--neighbours", description = "8 or 16 neighbours per terrain node (8 .. 16; default:"
            + " config/terrain.yaml)")
    Integer neighbours;

    @Option(names = "--bbox", description = "area MINLON,MINLAT,MAXLON,MAXLAT, degrees (default: the OSM roads' box)")
    String bbox;

    @Range(min = 0, max = 255)
    @Option(names = "--default-class", paramLabel = "CODE",
            description = "LAS class (0 .. 255) for ground no class raster or OSM landcover covers (no data, class"
                    + " 1, outside the rasters); the share of the area it got is reported (default: such ground is"
                    + " impassable)")
    Integer defaultClass;

    @Option(names = "--out", required = true, description = "graph file to write (.rrg)")
    Path out;

    @Mixin
    ConfigOption config;

    @Override
    public Integer call() {
        if (classes.isEmpty() == !classesFromOsm) {
            throw new DataException(classes.isEmpty()
                    ? "give land classes: --classes FILE... or --classes-from-osm"
                    : "give either --classes FILE... or --classes-from-osm, not both");
        }
        if (writeClasses != null && !classesFromOsm) {
            throw new DataException("--write-classes needs --classes-from-osm (it writes the classes derived from OSM)");
        }
        new OutputCheck().input("--osm", osm).inputs("--dem", dem).inputs("--classes", classes)
                .output("--out", out).output("--write-classes", writeClasses).check();
        // a wrong raster is refused now, not after the import and the land-cover work
        dem.forEach(f -> Rasters.check(f, false));
        classes.forEach(f -> Rasters.check(f, true));
        ConfigSource cs = config.source();
        TerrainParams params = TerrainParams.load(cs);
        if (spacing != null) {
            params = params.withSpacing(spacing);
        }
        if (neighbours != null) {
            params = params.withNeighbours(neighbours);
        }
        if (bbox != null) {
            params = params.withBbox(BBox.parse(bbox));
        }
        long t0 = System.nanoTime();
        ConsoleProgress console = new ConsoleProgress(System.err);
        PhaseTimes progress = new PhaseTimes(console);
        ImportResult imported = OsmImporter.importFile(osm, cs, progress);
        console.finishLine();
        TerrainPreprocessor.Outcome outcome = TerrainPreprocessor.run(imported.graph(), osm, dem, classes, params,
                classPixel == null ? Double.NaN : classPixel, writeClasses,
                defaultClass == null ? TerrainPreprocessor.NO_DEFAULT_CLASS : defaultClass, cs, progress);
        TerrainMerger.MergeResult merged = outcome.merge();
        console.finishLine();
        Graph g = merged.graph();
        GraphFile.write(g, out, progress);
        progress.finish();
        console.finishLine();
        System.out.print(merged.report().summary());
        if (defaultClass != null) {
            System.out.printf(java.util.Locale.ROOT, "default class %d: %.1f %% of the area (no class data there)%n",
                    defaultClass, 100 * outcome.defaultClassShare());
        }
        System.out.printf(java.util.Locale.ROOT, "graph: %,d nodes, %,d edges; total %.1f s%n", g.liveNodeCount(),
                g.liveEdgeCount(), (System.nanoTime() - t0) / 1e9);
        System.out.println("phases: " + progress.summary());
        if (writeClasses != null) {
            System.out.println("wrote " + writeClasses);
        }
        System.out.println("wrote " + out);
        return 0;
    }
}
