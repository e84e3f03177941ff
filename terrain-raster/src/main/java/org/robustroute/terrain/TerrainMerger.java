package org.robustroute.terrain;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import java.util.concurrent.atomic.AtomicInteger;
import org.robustroute.graph.DataException;
import org.robustroute.graph.EdgeKind;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphBuilder;
import org.robustroute.graph.NodeKind;
import org.robustroute.graph.Progress;
import org.robustroute.graph.TerrainCells;
import org.robustroute.graph.util.Checksums;
import org.robustroute.graph.util.TaskFailures;

/**
 * Merges a road graph with an off-road terrain grid built from an elevation raster and a land-class raster.
 * <ul>
 *   <li>The grid lies in a local metric frame (equirectangular about the area's centre latitude) with the
 *   configured spacing, over the road graph's box intersected with the rasters (or an explicit box).</li>
 *   <li>A grid position becomes a terrain node when the class pixel under it is buildable and the DEM has a
 *   height there.</li>
 *   <li>Neighbouring nodes (8 or 16) are joined when every class pixel the straight segment crosses (a
 *   supercover walk over the class raster's own pixels, corners included) is buildable and the DEM has data
 *   along it. The edge stores the most restrictive class crossed, the WATER flag when it crosses water, the
 *   signed grade between its end heights and the largest cross-slope sampled at the DEM's pixel spacing.</li>
 *   <li>Road nodes get heights, road edges grades ({@link RoadGrades}: the largest grade sustained over
 *   {@code road_grade_window_m} along the geometry; nodes inside a bridge or tunnel on the straight line between
 *   its ends, not on the DEM), road edges their cross-slope where the DEM is fine enough to show the road
 *   ({@link RoadCrossSlopes}); each road node that is not only on bridge or tunnel edges is
 *   linked both ways to its nearest terrain nodes (up to the configured number within the link radius), each
 *   link validated like a terrain edge.</li>
 * </ul>
 * Rasters are read through their block caches in row order, so memory stays bounded by the caches plus the
 * graph itself. An implicit grid's edges are checked on two threads where there are two cores: after all its
 * nodes are made, so the rasters are read twice in row order, and with the same result bit for bit. Elevation and classes may have different grids and CRSs: every position is transformed from
 * longitude/latitude into each raster's own pixel grid.
 */
public final class TerrainMerger {
    /** The merged graph and what the merge did. */
    public record MergeResult(Graph graph, TerrainReport report) {
    }

    /** How the merged graph stores its terrain. */
    public enum Representation {
        /** Per cell, terrain edges generated on the fly ({@link TerrainCells}): a few bytes per cell. */
        GRID,
        /** One record per directed terrain edge, as the first rounds stored them: about 480 bytes per cell. */
        EDGE_RECORDS
    }

    /** What building the grid did: terrain nodes and edges made, refused edges by reason. */
    private record GridEdges(int nodes, long edges, Map<String, Long> rejected) {
    }

    private static final int[][] OFFSETS_8 = TerrainCells.FORWARD_8;
    private static final int[][] OFFSETS_16 = TerrainCells.FORWARD_16;

    private final Graph roads;
    private final ElevationSource dem;
    private final ClassSource classes;
    private final TerrainParams p;
    private final Progress progress;
    private final GraphBuilder builder;
    private final OffroadEdges edges;
    private final Map<Integer, Long> unknownCodes = new TreeMap<>();
    private final Representation representation;
    private TerrainCells cells;
    /** Threads that check the terrain edges of an implicit grid at once (edge records are made on one). */
    private final int threads;
    /** The merge thread's places in the class and DEM block caches, for locating the nodes. */
    private final GridRaster.Cursor[] classCursors;
    private final GridRaster.Cursor[] demCursors;

    private TerrainMerger(Graph roads, ElevationSource dem, ClassSource classes, TerrainParams p, Progress progress,
                          Representation representation, int threads) {
        this.representation = representation;
        this.roads = roads;
        this.dem = dem;
        this.classes = classes;
        this.p = p;
        this.progress = progress == null ? Progress.NONE : progress;
        this.builder = GraphBuilder.from(roads);
        this.edges = new OffroadEdges(builder);
        this.threads = threads;
        this.classCursors = cursors(classes);
        this.demCursors = cursors(dem);
    }

    private static GridRaster.Cursor[] cursors(RasterLayer layer) {
        GridRaster.Cursor[] c = new GridRaster.Cursor[layer == null ? 0 : layer.rasters.size()];
        for (int i = 0; i < c.length; i++) {
            c[i] = new GridRaster.Cursor();
        }
        return c;
    }

    /**
     * Builds the merged graph.
     *
     * @param roads    the road graph (its nodes keep their ids; they come first)
     * @param dem      elevation rasters, or null for a graph without heights (grades NaN)
     * @param classes  land-class rasters (see {@link OsmLandcover} to derive them from the OSM file)
     * @param params   grid settings
     * @param progress receives "terrain rows", "terrain edges" (an implicit grid's, checked on two threads), "links"
     *                 and "assembling graph" progress; may cancel
     * @return the merged graph and a report
     * @throws DataException when the rasters do not overlap the area, naming both extents
     */
    public static MergeResult merge(Graph roads, ElevationSource dem, ClassSource classes, TerrainParams params,
                                    Progress progress) {
        return merge(roads, dem, classes, params, progress, Representation.GRID);
    }

    /**
     * As {@link #merge(Graph, ElevationSource, ClassSource, TerrainParams, Progress)}, storing the terrain as
     * asked; both give the same nodes, edges and attributes in the same order ({@link GraphBuilder#from(Graph)}
     * turns the grid into the edge records).
     */
    public static MergeResult merge(Graph roads, ElevationSource dem, ClassSource classes, TerrainParams params,
                                    Progress progress, Representation representation) {
        return merge(roads, dem, classes, params, progress, representation,
                Math.max(1, Math.min(2, Runtime.getRuntime().availableProcessors())));
    }

    /**
     * As {@link #merge(Graph, ElevationSource, ClassSource, TerrainParams, Progress, Representation)}, checking
     * an implicit grid's edges on the given number of threads (1: interleaved with the rows' nodes, the reference
     * the tests compare the threaded merge with).
     */
    static MergeResult merge(Graph roads, ElevationSource dem, ClassSource classes, TerrainParams params,
                             Progress progress, Representation representation, int threads) {
        if (classes == null) {
            throw new IllegalArgumentException("a class source is required; derive one with OsmLandcover");
        }
        return new TerrainMerger(roads, dem, classes, params, progress, representation, threads).run();
    }

    private MergeResult run() {
        long t0 = System.nanoTime();
        long pixels0 = classes.pixelsDecoded() + (dem == null ? 0 : dem.pixelsDecoded());
        for (GridRaster r : classes.rasters) {
            r.setBlockListener(this::countUnknown);
        }
        TerrainGrid grid;
        GridEdges terrain;
        RoadTerrainLinker.Links links;
        try {
            grid = TerrainGrid.over(roads, dem, classes, p);
            if (representation == Representation.GRID) {
                cells = TerrainCells.create(grid.nx, grid.ny, p.neighbours(), grid.area.minLon(), grid.area.minLat(),
                        grid.spacingM, grid.kx, grid.ky);
                builder.attachCells(cells);
            }
            SegmentValidator validator = new SegmentValidator(grid, dem, classes, p);
            roadHeights();
            terrain = buildGrid(grid, validator);
            links = new RoadTerrainLinker(roads, grid, dem, classes, p, validator, edges, builder).link(progress);
        } finally {
            for (GridRaster r : classes.rasters) {
                r.setBlockListener(null);
            }
        }
        List<String> warnings = new ArrayList<>();
        if (!unknownCodes.isEmpty()) {
            long total = unknownCodes.values().stream().mapToLong(Long::longValue).sum();
            StringBuilder codes = new StringBuilder();
            unknownCodes.forEach((c, n) -> codes.append(codes.length() == 0 ? "" : ", ").append(c).append(": ")
                    .append(n));
            warnings.add(String.format(Locale.ROOT, "%s: %,d pixels hold class codes that are not in known_classes"
                            + " of %s (%s); they were treated as impassable", String.join(", ", classes.names()),
                    total, TerrainParams.FILE, codes));
        }
        metadata(grid);
        int nx = grid.nx;
        int ny = grid.ny;
        grid = null;            // its per-position arrays are not needed while the graph's arrays are made
        progress.update("assembling graph", 0, 1);
        Graph g = builder.buildOnce();
        progress.update("assembling graph", 1, 1);
        double seconds = (System.nanoTime() - t0) / 1e9;
        long pixels = classes.pixelsDecoded() + (dem == null ? 0 : dem.pixelsDecoded()) - pixels0;
        TerrainReport report = new TerrainReport(roads.nodeCount(), terrain.nodes(), terrain.edges(),
                links.linkEdges(), Map.copyOf(terrain.rejected()), Map.copyOf(links.rejected()),
                List.copyOf(warnings), nx, ny, pixels, seconds);
        return new MergeResult(g, report);
    }

    private synchronized void countUnknown(GridRaster r, float[] values, int count) {
        for (int i = 0; i < count; i++) {
            float v = values[i];
            if (!Float.isNaN(v) && !p.isKnown((int) v)) {
                unknownCodes.merge((int) v, 1L, Long::sum);
            }
        }
    }

    // ---------------------------------------------------------------- roads

    private void roadHeights() {
        if (dem == null) {
            return;
        }
        RoadGrades grades = new RoadGrades(roads, dem, p.roadGradeWindowM(), p.roadGradeWindowMinPixels());
        float[] z = grades.nodeHeights();
        for (int n = 0; n < z.length; n++) {
            builder.setElevation(n, z[n]);
        }
        RoadCrossSlopes cross = new RoadCrossSlopes(roads, dem, p.roadCrossSlopeMaxDemPixelM());
        for (int e = 0; e < roads.edgeCount(); e++) {
            float g = grades.grade(e, z);
            if (!Float.isNaN(g)) {
                builder.setGrade(e, g);
            }
            float c = cross.crossSlope(e);
            if (!Float.isNaN(c)) {
                builder.setCrossSlope(e, c);
            }
        }
    }

    // ---------------------------------------------------------------- grid

    /** Makes the terrain nodes row by row and the edges of each row once the rows they reach are made. */
    private GridEdges buildGrid(TerrainGrid grid, SegmentValidator validator) {
        int nx = grid.nx;
        int ny = grid.ny;
        int lag = p.neighbours() == 16 ? 2 : 1;
        int[][] offsets = p.neighbours() == 16 ? OFFSETS_16 : OFFSETS_8;
        double[] row = new double[2 * nx];
        int[] idx = new int[nx];
        double[] px = new double[2 * nx];
        if (cells != null && threads > 1) {
            return buildGridInParallel(grid, validator, offsets, row, idx, px);
        }
        Map<String, Long> rejected = new TreeMap<>();
        int nodes = 0;
        long made = 0;
        for (int j = 0; j < ny + lag; j++) {
            progress.checkCancelled();
            if (j < ny) {
                nodes += computeRow(grid, j, row, idx, px);
            }
            int ej = j - lag;
            if (ej >= 0) {
                made += edgesFromRow(grid, validator, ej, offsets, rejected);
            }
            progress.update("terrain rows", Math.min(j + 1, ny), ny);
        }
        return new GridEdges(nodes, made, rejected);
    }

    /**
     * The implicit grid's nodes, then its edges on {@link #threads} threads: all rows' nodes first, on this thread
     * (ids and heights in row order), then the rows' edges, handed out in order so that the threads read the same
     * part of the rasters; each thread checks with a validator of its own. A cell's edge slots belong to the row it
     * is in, so the threads write apart, and the grid is the same as the one-thread merge's bit for bit.
     */
    private GridEdges buildGridInParallel(TerrainGrid grid, SegmentValidator validator, int[][] offsets,
                                          double[] row, int[] idx, double[] px) {
        int ny = grid.ny;
        int nodes = 0;
        for (int j = 0; j < ny; j++) {
            progress.checkCancelled();
            nodes += computeRow(grid, j, row, idx, px);
            progress.update("terrain rows", j + 1, ny);
        }
        AtomicInteger next = new AtomicInteger();
        AtomicInteger done = new AtomicInteger();
        ExecutorService pool = Executors.newFixedThreadPool(threads, r -> {
            Thread t = new Thread(r, "terrain edges");
            t.setDaemon(true);
            return t;
        });
        List<Future<GridEdges>> parts = new ArrayList<>();
        try {
            for (int t = 0; t < threads; t++) {
                SegmentValidator v = t == 0 ? validator : validator.forAnotherThread();
                parts.add(pool.submit(() -> {
                    Map<String, Long> rejected = new TreeMap<>();
                    long made = 0;
                    for (int j = next.getAndIncrement(); j < ny && !progress.isCancelled();
                         j = next.getAndIncrement()) {
                        made += edgesFromRow(grid, v, j, offsets, rejected);
                        done.incrementAndGet();
                    }
                    return new GridEdges(0, made, rejected);
                }));
            }
            long made = 0;
            Map<String, Long> rejected = new TreeMap<>();
            for (Future<GridEdges> f : parts) {
                GridEdges e = waitFor(f, done, ny);
                made += e.edges();
                e.rejected().forEach((k, n) -> rejected.merge(k, n, Long::sum));
            }
            progress.checkCancelled();
            return new GridEdges(nodes, made, rejected);
        } finally {
            pool.shutdownNow();
        }
    }

    /** Waits for a part of the edge rows, reporting "terrain edges" progress meanwhile. */
    private GridEdges waitFor(Future<GridEdges> f, AtomicInteger done, int ny) {
        try {
            while (true) {
                progress.update("terrain edges", done.get(), ny);
                try {
                    return f.get(200, TimeUnit.MILLISECONDS);
                } catch (TimeoutException e) {
                    progress.checkCancelled();
                }
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new Progress.CancelledException();
        } catch (ExecutionException e) {
            throw TaskFailures.unwrap(e);
        } finally {
            progress.update("terrain edges", done.get(), ny);
        }
    }

    /** Locates row j in the rasters and makes its terrain nodes; returns how many. */
    private int computeRow(TerrainGrid grid, int j, double[] row, int[] idx, double[] px) {
        int nx = grid.nx;
        double lat = grid.lat(j);
        for (int i = 0; i < nx; i++) {
            row[2 * i] = grid.lon(i);
            row[2 * i + 1] = lat;
        }
        int base = j * nx;
        TerrainGrid.locate(classes, row, nx, idx, px);
        for (int i = 0; i < nx; i++) {
            grid.cIdx[base + i] = (byte) idx[i];
            grid.cPx[base + i] = (float) px[2 * i];
            grid.cPy[base + i] = (float) px[2 * i + 1];
        }
        if (dem != null) {
            TerrainGrid.locate(dem, row, nx, idx, px);
            for (int i = 0; i < nx; i++) {
                grid.dIdx[base + i] = (byte) idx[i];
                grid.dPx[base + i] = (float) px[2 * i];
                grid.dPy[base + i] = (float) px[2 * i + 1];
            }
        }
        int made = 0;
        for (int i = 0; i < nx; i++) {
            int g = base + i;
            if (grid.cIdx[g] < 0) {
                continue;
            }
            int ci = grid.cIdx[g];
            float v = classes.rasters.get(ci).valueAt(classCursors[ci], grid.cPx[g], grid.cPy[g]);
            if (Float.isNaN(v) || !p.isBuildable((int) v)) {
                continue;
            }
            float z = Float.NaN;
            if (dem != null) {
                if (grid.dIdx[g] < 0) {
                    continue;
                }
                int di = grid.dIdx[g];
                z = (float) dem.rasters.get(di).bilinear(demCursors[di], grid.dPx[g], grid.dPy[g]);
                if (Float.isNaN(z)) {
                    continue;
                }
            }
            grid.elev[g] = z;
            if (cells != null) {
                cells.setNode(g, z);
                grid.nodeId[g] = builder.cellNode(g);
            } else {
                grid.nodeId[g] = builder.addNode(lat, row[2 * i], z, NodeKind.TERRAIN);
            }
            made++;
        }
        return made;
    }

    /** Joins the nodes of row j to their forward neighbours; returns the edges added, counts refusals. */
    private long edgesFromRow(TerrainGrid grid, SegmentValidator validator, int j, int[][] offsets,
                              Map<String, Long> rejected) {
        int nx = grid.nx;
        double s = grid.spacingM;
        long made = 0;
        for (int i = 0; i < nx; i++) {
            int a = j * nx + i;
            if (grid.nodeId[a] < 0) {
                continue;
            }
            for (int f = 0; f < offsets.length; f++) {
                int[] o = offsets[f];
                int ni = i + o[0];
                int nj = j + o[1];
                if (ni < 0 || ni >= nx || nj >= grid.ny) {
                    continue;
                }
                int b = nj * nx + ni;
                if (grid.nodeId[b] < 0) {
                    continue;
                }
                double dx = o[0] * s;
                double dy = o[1] * s;
                double len = Math.sqrt(dx * dx + dy * dy);
                SegmentValidator.Segment seg = validator.validate(grid.cIdx[a], grid.cPx[a], grid.cPy[a],
                        grid.cIdx[b], grid.cPx[b], grid.cPy[b], grid.dIdx[a], grid.dPx[a], grid.dPy[a],
                        grid.dIdx[b], grid.dPx[b], grid.dPy[b],
                        grid.lon(i), grid.lat(j), grid.lon(ni), grid.lat(nj), dx / len, dy / len);
                if (!seg.accepted()) {
                    rejected.merge(seg.refusal(), 1L, Long::sum);
                    continue;
                }
                if (cells != null) {
                    cells.acceptEdge(a, f, seg.landClass(), seg.water(), seg.crossSlope());
                } else {
                    // the length of the row's edge in this direction, as the grid has it
                    double metres = TerrainCells.shortDistance(grid.lat(j), grid.lon(0), grid.lat(nj), grid.lon(o[0]));
                    edges.addPair(grid.nodeId[a], grid.nodeId[b], grid.elev[a], grid.elev[b], metres,
                            EdgeKind.TERRAIN, seg);
                }
                made += 2;
            }
        }
        return made;
    }

    // ---------------------------------------------------------------- metadata

    private void metadata(TerrainGrid grid) {
        builder.putMetadata("terrain.spacing_m", fmt(p.spacingM()));
        builder.putMetadata("terrain.neighbours", String.valueOf(p.neighbours()));
        builder.putMetadata("terrain.area", grid.area.toString());
        builder.putMetadata("terrain.grid", grid.nx + "x" + grid.ny);
        builder.putMetadata("terrain.representation", representation == Representation.GRID ? "grid" : "edges");
        // the road grade rule is part of what the graph was built with: a cache built under another is stale
        builder.putMetadata("terrain.road_grade_window_m", fmt(p.roadGradeWindowM()));
        builder.putMetadata("terrain.road_grade_window_min_dem_pixels", fmt(p.roadGradeWindowMinPixels()));
        builder.putMetadata("terrain.road_cross_slope_max_dem_pixel_m", fmt(p.roadCrossSlopeMaxDemPixelM()));
        putFiles("terrain.classes", classes);
        if (dem != null) {
            putFiles("terrain.dem", dem);
            // the slope factor's sigma_theta grows with the DEM's pixel (MODELS.md 1)
            builder.putMetadata("terrain.dem.pixel_m", String.format(Locale.ROOT, "%.1f",
                    SegmentValidator.maxPixelM(dem)));
        }
    }

    private void putFiles(String key, RasterLayer layer) {
        List<String> names = new ArrayList<>();
        List<String> sums = new ArrayList<>();
        for (GridRaster r : layer.rasters) {
            names.add(r.name);
            Path f = r.file;
            sums.add(f == null ? "-" : Checksums.sha256(f, "raster file"));
        }
        builder.putMetadata(key + ".files", String.join(",", names));
        builder.putMetadata(key + ".sha256", String.join(",", sums));
    }

    private static String fmt(double v) {
        return v == Math.rint(v) ? String.valueOf((long) v) : String.valueOf(v);
    }
}
