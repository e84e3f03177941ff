package org.robustroute.terrain;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import org.robustroute.graph.BBox;
import org.robustroute.graph.DataException;
import org.robustroute.graph.EdgeAttributes;
import org.robustroute.graph.EdgeFlags;
import org.robustroute.graph.EdgeKind;
import org.robustroute.graph.GeoMath;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphBuilder;
import org.robustroute.graph.NodeKind;
import org.robustroute.graph.Progress;
import org.robustroute.graph.RoadClass;
import org.robustroute.graph.Surface;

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
 *   <li>Road nodes get heights, road edges grades; each road node that is not only on bridge or tunnel edges is
 *   linked both ways to its nearest terrain nodes (up to the configured number within the link radius), each
 *   link validated like a terrain edge.</li>
 * </ul>
 * Rasters are read through their block caches in row order, so memory stays bounded by the caches plus the
 * graph itself. Elevation and classes may have different grids and CRSs: every position is transformed from
 * longitude/latitude into each raster's own pixel grid.
 */
public final class TerrainMerger {
    /** The merged graph and what the merge did. */
    public record MergeResult(Graph graph, TerrainReport report) {
    }

    private static final int[][] OFFSETS_8 = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
    private static final int[][] OFFSETS_16 = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}, {2, 1}, {1, 2}, {-1, 2}, {-2, 1}};

    private final Graph roads;
    private final ElevationSource dem;
    private final ClassSource classes;
    private final TerrainParams p;
    private final Progress progress;
    private final GraphBuilder builder;
    private final EdgeAttributes attr = new EdgeAttributes();

    // grid
    private BBox area;
    private double kx;
    private double ky;
    private int nx;
    private int ny;
    private int[] nodeId;
    private float[] elev;
    private byte[] cIdx;
    private float[] cPx;
    private float[] cPy;
    private byte[] dIdx;
    private float[] dPx;
    private float[] dPy;
    private double[][] demJacobian;     // per DEM raster: {dcol/dx, drow/dx, dcol/dy, drow/dy}, pixels per metre
    private double classStepM;
    private double demStepM;

    // result of the last segment validation
    private String reason;
    private int segClass;
    private boolean segWater;
    private float segCross;

    private final Map<String, Long> rejectedEdges = new TreeMap<>();
    private final Map<String, Long> rejectedLinks = new TreeMap<>();
    private final Map<Integer, Long> unknownCodes = new TreeMap<>();
    private long terrainEdges;
    private long linkEdges;
    private int terrainNodes;

    private TerrainMerger(Graph roads, ElevationSource dem, ClassSource classes, TerrainParams p, Progress progress) {
        this.roads = roads;
        this.dem = dem;
        this.classes = classes;
        this.p = p;
        this.progress = progress == null ? Progress.NONE : progress;
        this.builder = GraphBuilder.from(roads);
    }

    /**
     * Builds the merged graph.
     *
     * @param roads    the road graph (its nodes keep their ids; they come first)
     * @param dem      elevation rasters, or null for a graph without heights (grades NaN)
     * @param classes  land-class rasters (see {@link OsmLandcover} to derive them from the OSM file)
     * @param params   grid settings
     * @param progress receives "terrain rows" and "links" progress; may cancel
     * @return the merged graph and a report
     * @throws DataException when the rasters do not overlap the area, naming both extents
     */
    public static MergeResult merge(Graph roads, ElevationSource dem, ClassSource classes, TerrainParams params,
                                    Progress progress) {
        if (classes == null) {
            throw new IllegalArgumentException("a class source is required; derive one with OsmLandcover");
        }
        return new TerrainMerger(roads, dem, classes, params, progress).run();
    }

    private MergeResult run() {
        long t0 = System.nanoTime();
        long pixels0 = classes.pixelsDecoded() + (dem == null ? 0 : dem.pixelsDecoded());
        for (GridRaster r : classes.rasters) {
            r.setBlockListener(this::countUnknown);
        }
        try {
            setUpGrid();
            roadHeights();
            buildGrid();
            link();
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
        metadata();
        Graph g = builder.build();
        double seconds = (System.nanoTime() - t0) / 1e9;
        long pixels = classes.pixelsDecoded() + (dem == null ? 0 : dem.pixelsDecoded()) - pixels0;
        TerrainReport report = new TerrainReport(roads.nodeCount(), terrainNodes, terrainEdges, linkEdges,
                Map.copyOf(rejectedEdges), Map.copyOf(rejectedLinks), List.copyOf(warnings), nx, ny, pixels,
                seconds);
        return new MergeResult(g, report);
    }

    private void countUnknown(GridRaster r, float[] values, int count) {
        for (int i = 0; i < count; i++) {
            float v = values[i];
            if (!Float.isNaN(v) && !p.isKnown((int) v)) {
                unknownCodes.merge((int) v, 1L, Long::sum);
            }
        }
    }

    // ---------------------------------------------------------------- area and frame

    private void setUpGrid() {
        BBox wanted = p.bbox();
        String wantedName;
        if (wanted == null) {
            if (roads.nodeCount() == 0) {
                throw new DataException("the road graph is empty; give an explicit area (--bbox) for the terrain");
            }
            wanted = roads.bounds();
            wantedName = "the OSM road area";
        } else {
            wantedName = "the requested area";
        }
        BBox ext = classes.extent();
        BBox cut = intersect(wanted, ext);
        if (dem != null) {
            cut = intersect(cut, dem.extent());
        }
        if (cut.isEmpty() || cut.maxLon() <= cut.minLon() || cut.maxLat() <= cut.minLat()) {
            StringBuilder msg = new StringBuilder("the rasters do not overlap ").append(wantedName).append(" (")
                    .append(describe(wanted)).append("): class raster ").append(String.join(", ", classes.names()))
                    .append(" covers ").append(classes.describeExtent());
            if (dem != null) {
                msg.append(", elevation raster ").append(String.join(", ", dem.names())).append(" covers ")
                        .append(dem.describeExtent());
            }
            msg.append(". Give rasters of the same region as the OSM file");
            throw new DataException(msg.toString());
        }
        area = cut;
        double lat0 = (area.minLat() + area.maxLat()) / 2;
        kx = GeoMath.metresPerDegreeLon(lat0);
        ky = GeoMath.metresPerDegreeLat();
        double s = p.spacingM();
        long cols = (long) Math.floor((area.maxLon() - area.minLon()) * kx / s) + 1;
        long rows = (long) Math.floor((area.maxLat() - area.minLat()) * ky / s) + 1;
        if (cols * rows > 60_000_000L) {
            throw new DataException(String.format(Locale.ROOT, "the terrain grid would have %,d x %,d nodes; use a"
                    + " larger spacing (now %.1f m) or a smaller area (--bbox)", cols, rows, s));
        }
        nx = (int) cols;
        ny = (int) rows;
        int n = nx * ny;
        nodeId = new int[n];
        Arrays.fill(nodeId, -1);
        elev = new float[n];
        cIdx = new byte[n];
        cPx = new float[n];
        cPy = new float[n];
        dIdx = new byte[n];
        dPx = new float[n];
        dPy = new float[n];
        classStepM = minPixelM(classes);
        demStepM = dem == null ? Double.NaN : minPixelM(dem);
        if (dem != null) {
            demJacobian = new double[dem.rasters.size()][];
            double cLon = (area.minLon() + area.maxLon()) / 2;
            double cLat = lat0;
            double d = 10;
            for (int i = 0; i < dem.rasters.size(); i++) {
                double[] pts = {cLon, cLat, cLon + d / kx, cLat, cLon, cLat + d / ky};
                dem.rasters.get(i).toPixel(pts, 3);
                demJacobian[i] = new double[]{(pts[2] - pts[0]) / d, (pts[3] - pts[1]) / d,
                        (pts[4] - pts[0]) / d, (pts[5] - pts[1]) / d};
            }
        }
    }

    private static double minPixelM(RasterLayer layer) {
        double m = Double.POSITIVE_INFINITY;
        for (GridRaster r : layer.rasters) {
            double[] px = r.pixelSizeMetres();
            m = Math.min(m, Math.min(px[0], px[1]));
        }
        return Double.isFinite(m) && m > 0 ? m : 1;
    }

    private static BBox intersect(BBox a, BBox b) {
        return new BBox(Math.max(a.minLon(), b.minLon()), Math.max(a.minLat(), b.minLat()),
                Math.min(a.maxLon(), b.maxLon()), Math.min(a.maxLat(), b.maxLat()));
    }

    private static String describe(BBox b) {
        return String.format(Locale.ROOT, "lon %.5f..%.5f, lat %.5f..%.5f", b.minLon(), b.maxLon(), b.minLat(),
                b.maxLat());
    }

    private double gridLon(int i) {
        return area.minLon() + i * p.spacingM() / kx;
    }

    private double gridLat(int j) {
        return area.minLat() + j * p.spacingM() / ky;
    }

    // ---------------------------------------------------------------- roads

    private void roadHeights() {
        if (dem == null) {
            return;
        }
        for (int n = 0; n < roads.nodeCount(); n++) {
            builder.setElevation(n, (float) dem.elevation(roads.lon(n), roads.lat(n)));
        }
        for (int e = 0; e < roads.edgeCount(); e++) {
            float zs = builder.elevation(roads.source(e));
            float zt = builder.elevation(roads.target(e));
            double len = roads.length(e);
            if (Float.isFinite(zs) && Float.isFinite(zt) && len > 0) {
                // net rise over the length along the road's geometry
                builder.setGrade(e, (float) ((zt - zs) / len));
            }
        }
    }

    // ---------------------------------------------------------------- grid

    private void buildGrid() {
        int lag = p.neighbours() == 16 ? 2 : 1;
        int[][] offsets = p.neighbours() == 16 ? OFFSETS_16 : OFFSETS_8;
        double[] row = new double[2 * nx];
        int[] idx = new int[nx];
        double[] px = new double[2 * nx];
        for (int j = 0; j < ny + lag; j++) {
            progress.checkCancelled();
            if (j < ny) {
                computeRow(j, row, idx, px);
            }
            int ej = j - lag;
            if (ej >= 0) {
                edgesFromRow(ej, offsets);
            }
            progress.update("terrain rows", Math.min(j + 1, ny), ny);
        }
    }

    private void computeRow(int j, double[] row, int[] idx, double[] px) {
        double lat = gridLat(j);
        for (int i = 0; i < nx; i++) {
            row[2 * i] = gridLon(i);
            row[2 * i + 1] = lat;
        }
        int base = j * nx;
        locate(classes, row, nx, idx, px);
        for (int i = 0; i < nx; i++) {
            cIdx[base + i] = (byte) idx[i];
            cPx[base + i] = (float) px[2 * i];
            cPy[base + i] = (float) px[2 * i + 1];
        }
        if (dem != null) {
            locate(dem, row, nx, idx, px);
            for (int i = 0; i < nx; i++) {
                dIdx[base + i] = (byte) idx[i];
                dPx[base + i] = (float) px[2 * i];
                dPy[base + i] = (float) px[2 * i + 1];
            }
        }
        for (int i = 0; i < nx; i++) {
            int g = base + i;
            if (cIdx[g] < 0) {
                continue;
            }
            float v = classes.rasters.get(cIdx[g]).valueAt(cPx[g], cPy[g]);
            if (Float.isNaN(v) || !p.isBuildable((int) v)) {
                continue;
            }
            float z = Float.NaN;
            if (dem != null) {
                if (dIdx[g] < 0) {
                    continue;
                }
                z = (float) dem.rasters.get(dIdx[g]).bilinear(dPx[g], dPy[g]);
                if (Float.isNaN(z)) {
                    continue;
                }
            }
            elev[g] = z;
            nodeId[g] = builder.addNode(lat, row[2 * i], z, NodeKind.TERRAIN);
            terrainNodes++;
        }
    }

    /**
     * Finds, for each position, the first raster of the layer that covers it between pixel centres (else on its
     * outer half-pixel rim) and the pixel coordinates there.
     */
    private static void locate(RasterLayer layer, double[] lonLat, int n, int[] idx, double[] px) {
        Arrays.fill(idx, 0, n, -1);
        boolean[] interior = new boolean[n];
        for (int r = 0; r < layer.rasters.size(); r++) {
            GridRaster raster = layer.rasters.get(r);
            double[] tmp = Arrays.copyOf(lonLat, 2 * n);
            raster.toPixel(tmp, n);
            boolean all = true;
            for (int i = 0; i < n; i++) {
                if (interior[i]) {
                    continue;
                }
                double c = tmp[2 * i];
                double row = tmp[2 * i + 1];
                if (raster.containsInterior(c, row) || idx[i] < 0 && raster.containsPixel(c, row)) {
                    idx[i] = r;
                    px[2 * i] = c;
                    px[2 * i + 1] = row;
                    interior[i] = raster.containsInterior(c, row);
                }
                all &= interior[i];
            }
            if (all) {
                return;
            }
        }
    }

    private void edgesFromRow(int j, int[][] offsets) {
        double s = p.spacingM();
        for (int i = 0; i < nx; i++) {
            int a = j * nx + i;
            if (nodeId[a] < 0) {
                continue;
            }
            for (int[] o : offsets) {
                int ni = i + o[0];
                int nj = j + o[1];
                if (ni < 0 || ni >= nx || nj >= ny) {
                    continue;
                }
                int b = nj * nx + ni;
                if (nodeId[b] < 0) {
                    continue;
                }
                double dx = o[0] * s;
                double dy = o[1] * s;
                double len = Math.sqrt(dx * dx + dy * dy);
                if (!validate(cIdx[a], cPx[a], cPy[a], cIdx[b], cPx[b], cPy[b],
                        dIdx[a], dPx[a], dPy[a], dIdx[b], dPx[b], dPy[b],
                        gridLon(i), gridLat(j), gridLon(ni), gridLat(nj), dx / len, dy / len)) {
                    rejectedEdges.merge(reason, 1L, Long::sum);
                    continue;
                }
                double metres = shortDistance(gridLat(j), gridLon(i), gridLat(nj), gridLon(ni));
                addPair(nodeId[a], nodeId[b], elev[a], elev[b], metres, EdgeKind.TERRAIN);
                terrainEdges += 2;
            }
        }
    }

    private void addPair(int a, int b, float za, float zb, double metres, EdgeKind kind) {
        float grade = Float.isFinite(za) && Float.isFinite(zb) ? (float) ((zb - za) / metres) : Float.NaN;
        attr.reset();
        attr.kind = kind;
        attr.roadClass = RoadClass.NONE;
        attr.surface = Surface.OFFROAD;
        attr.lengthM = metres;
        attr.landClass = segClass;
        attr.flags = segWater ? EdgeFlags.WATER : 0;
        attr.crossSlope = segCross;
        attr.grade = grade;
        builder.addEdge(a, b, attr, null);
        attr.grade = -grade;
        builder.addEdge(b, a, attr, null);
    }

    /** WGS84 semi-major axis, metres, and first eccentricity squared. */
    private static final double WGS84_A = 6_378_137.0;
    private static final double WGS84_E2 = 6.69437999014e-3;

    /**
     * Ellipsoidal distance of a short segment (up to a few hundred metres), metres: the local meridian radius
     * M = a(1 - e^2) / W^3 and prime-vertical radius N = a / W, W = sqrt(1 - e^2 sin^2 phi), at the mid
     * latitude; it agrees with the geodesic to well below a millimetre at grid spacings, at a fraction of the cost.
     */
    static double shortDistance(double lat1, double lon1, double lat2, double lon2) {
        double phi = Math.toRadians((lat1 + lat2) / 2);
        double sin = Math.sin(phi);
        double w2 = 1 - WGS84_E2 * sin * sin;
        double w = Math.sqrt(w2);
        double n = WGS84_A / w;
        double m = WGS84_A * (1 - WGS84_E2) / (w2 * w);
        double dy = m * Math.toRadians(lat2 - lat1);
        double dx = n * Math.cos(phi) * Math.toRadians(lon2 - lon1);
        return Math.sqrt(dx * dx + dy * dy);
    }

    // ---------------------------------------------------------------- segment validation

    /**
     * Checks the straight segment A-B at full raster resolution and leaves the class, water flag and cross-slope
     * in the seg* fields, or the refusal in {@link #reason}.
     *
     * @param ux unit direction of the segment in the metric frame, east component
     * @param uy unit direction, north component
     */
    private boolean validate(int ca, double cax, double cay, int cb, double cbx, double cby,
                             int da, double dax, double day, int db, double dbx, double dby,
                             double lonA, double latA, double lonB, double latB, double ux, double uy) {
        segClass = -1;
        segWater = false;
        segCross = Float.NaN;
        reason = null;
        boolean ok = ca >= 0 && ca == cb
                ? walkClasses(classes.rasters.get(ca), cax, cay, cbx, cby)
                : sampleClasses(lonA, latA, lonB, latB);
        if (!ok) {
            return false;
        }
        if (dem == null) {
            return true;
        }
        return da >= 0 && da == db
                ? profile(da, dax, day, dbx, dby, ux, uy)
                : sampleProfile(lonA, latA, lonB, latB, ux, uy);
    }

    private boolean acceptPixel(float v) {
        if (Float.isNaN(v)) {
            reason = "no class data";
            return false;
        }
        int code = (int) v;
        if (!p.isKnown(code)) {
            reason = "unknown class " + code;
            return false;
        }
        if (!p.isBuildable(code)) {
            reason = "impassable class " + code;
            return false;
        }
        if (segClass < 0 || p.restrictiveness(code) > p.restrictiveness(segClass)) {
            segClass = code;
        }
        if (p.isWater(code)) {
            segWater = true;
        }
        return true;
    }

    /**
     * Visits every pixel the segment touches (Amanatides-Woo traversal; where the segment passes exactly through
     * a pixel corner both side pixels are visited too, so it cannot slip between two diagonal blocked pixels).
     */
    private boolean walkClasses(GridRaster r, double ax, double ay, double bx, double by) {
        // shift so that pixel (c, r) covers [c, c + 1)
        double x = ax + 0.5;
        double y = ay + 0.5;
        double ex = bx + 0.5;
        double ey = by + 0.5;
        int cx = (int) Math.floor(x);
        int cy = (int) Math.floor(y);
        int endX = (int) Math.floor(ex);
        int endY = (int) Math.floor(ey);
        double dx = ex - x;
        double dy = ey - y;
        int stepX = dx > 0 ? 1 : -1;
        int stepY = dy > 0 ? 1 : -1;
        double tDeltaX = dx != 0 ? 1 / Math.abs(dx) : Double.POSITIVE_INFINITY;
        double tDeltaY = dy != 0 ? 1 / Math.abs(dy) : Double.POSITIVE_INFINITY;
        double tMaxX = dx > 0 ? (cx + 1 - x) / dx : dx < 0 ? (x - cx) / -dx : Double.POSITIVE_INFINITY;
        double tMaxY = dy > 0 ? (cy + 1 - y) / dy : dy < 0 ? (y - cy) / -dy : Double.POSITIVE_INFINITY;
        int guard = Math.abs(endX - cx) + Math.abs(endY - cy) + 4;
        while (true) {
            if (!acceptPixel(r.value(cx, cy))) {
                return false;
            }
            if ((cx == endX && cy == endY) || guard-- <= 0) {
                return true;
            }
            double diff = tMaxX - tMaxY;
            if (Math.abs(diff) < 1e-12) {
                if (tMaxX > 1) {
                    return true;
                }
                if (!acceptPixel(r.value(cx + stepX, cy)) || !acceptPixel(r.value(cx, cy + stepY))) {
                    return false;
                }
                cx += stepX;
                cy += stepY;
                tMaxX += tDeltaX;
                tMaxY += tDeltaY;
            } else if (diff < 0) {
                if (tMaxX > 1) {
                    return true;
                }
                cx += stepX;
                tMaxX += tDeltaX;
            } else {
                if (tMaxY > 1) {
                    return true;
                }
                cy += stepY;
                tMaxY += tDeltaY;
            }
        }
    }

    /** Fallback where the two ends lie in different class rasters: samples at a quarter of the pixel size. */
    private boolean sampleClasses(double lonA, double latA, double lonB, double latB) {
        double lenM = Math.hypot((lonB - lonA) * kx, (latB - latA) * ky);
        int n = Math.max(1, (int) Math.ceil(lenM / (classStepM / 4)));
        for (int k = 0; k <= n; k++) {
            double t = (double) k / n;
            int code = classes.classAt(lonA + (lonB - lonA) * t, latA + (latB - latA) * t);
            if (!acceptPixel(code == ClassSource.NO_DATA ? Float.NaN : code)) {
                return false;
            }
        }
        return true;
    }

    /** Heights along the segment at the DEM's pixel spacing; cross-slope from the heights one pixel aside. */
    private boolean profile(int ri, double ax, double ay, double bx, double by, double ux, double uy) {
        GridRaster r = dem.rasters.get(ri);
        double[] jac = demJacobian[ri];
        // perpendicular (left) of the direction in the metric frame, mapped to pixel space
        double nxm = -uy;
        double nym = ux;
        double pc = jac[0] * nxm + jac[2] * nym;
        double pr = jac[1] * nxm + jac[3] * nym;
        double perLen = Math.hypot(pc, pr);     // pixels per metre across the segment
        double h = 1 / perLen;                   // metres for a one-pixel step aside
        pc *= h;
        pr *= h;
        int n = Math.max(1, (int) Math.ceil(Math.max(Math.abs(bx - ax), Math.abs(by - ay))));
        double maxCross = 0;
        boolean anyCross = false;
        for (int k = 0; k <= n; k++) {
            double t = (double) k / n;
            double c = ax + (bx - ax) * t;
            double rr = ay + (by - ay) * t;
            double z = r.bilinear(c, rr);
            if (Double.isNaN(z)) {
                reason = "no elevation";
                return false;
            }
            double zl = r.bilinear(c + pc, rr + pr);
            double zr = r.bilinear(c - pc, rr - pr);
            if (!Double.isNaN(zl) && !Double.isNaN(zr)) {
                // central difference across the segment: (z_left - z_right) / (2 h)
                maxCross = Math.max(maxCross, Math.abs(zl - zr) / (2 * h));
                anyCross = true;
            }
        }
        segCross = anyCross ? (float) maxCross : Float.NaN;
        return true;
    }

    /** Fallback where the ends lie in different DEM rasters: samples in longitude/latitude at the pixel size. */
    private boolean sampleProfile(double lonA, double latA, double lonB, double latB, double ux, double uy) {
        double lenM = Math.hypot((lonB - lonA) * kx, (latB - latA) * ky);
        int n = Math.max(1, (int) Math.ceil(lenM / demStepM));
        double h = demStepM;
        double offLon = -uy * h / kx;
        double offLat = ux * h / ky;
        double maxCross = 0;
        boolean anyCross = false;
        for (int k = 0; k <= n; k++) {
            double t = (double) k / n;
            double lon = lonA + (lonB - lonA) * t;
            double lat = latA + (latB - latA) * t;
            if (Double.isNaN(dem.elevation(lon, lat))) {
                reason = "no elevation";
                return false;
            }
            double zl = dem.elevation(lon + offLon, lat + offLat);
            double zr = dem.elevation(lon - offLon, lat - offLat);
            if (!Double.isNaN(zl) && !Double.isNaN(zr)) {
                maxCross = Math.max(maxCross, Math.abs(zl - zr) / (2 * h));
                anyCross = true;
            }
        }
        segCross = anyCross ? (float) maxCross : Float.NaN;
        return true;
    }

    // ---------------------------------------------------------------- links

    private void link() {
        int roadCount = roads.nodeCount();
        boolean[] linkable = new boolean[roadCount];
        for (int e = 0; e < roads.edgeCount(); e++) {
            if (roads.edgeKind(e) == EdgeKind.ROAD
                    && (roads.flags(e) & (EdgeFlags.BRIDGE | EdgeFlags.TUNNEL)) == 0) {
                linkable[roads.source(e)] = true;
                linkable[roads.target(e)] = true;
            }
        }
        double s = p.spacingM();
        double radius = p.linkRadiusM();
        int reach = (int) Math.ceil(radius / s);
        double[] one = new double[2];
        int[] idx = new int[1];
        List<double[]> cand = new ArrayList<>();
        for (int n = 0; n < roadCount; n++) {
            if ((n & 1023) == 0) {
                progress.checkCancelled();
                progress.update("links", n, roadCount);
            }
            if (!linkable[n] || p.linkMax() == 0) {
                continue;
            }
            double lon = roads.lon(n);
            double lat = roads.lat(n);
            double fx = (lon - area.minLon()) * kx / s;
            double fy = (lat - area.minLat()) * ky / s;
            if (fx < -reach || fy < -reach || fx > nx - 1 + reach || fy > ny - 1 + reach) {
                continue;
            }
            cand.clear();
            int i0 = Math.max(0, (int) Math.floor(fx) - reach);
            int i1 = Math.min(nx - 1, (int) Math.ceil(fx) + reach);
            int j0 = Math.max(0, (int) Math.floor(fy) - reach);
            int j1 = Math.min(ny - 1, (int) Math.ceil(fy) + reach);
            for (int j = j0; j <= j1; j++) {
                for (int i = i0; i <= i1; i++) {
                    int g = j * nx + i;
                    if (nodeId[g] < 0) {
                        continue;
                    }
                    double d = Math.hypot((i - fx) * s, (j - fy) * s);
                    if (d <= radius) {
                        cand.add(new double[]{d, g});
                    }
                }
            }
            if (cand.isEmpty()) {
                continue;
            }
            cand.sort((a, b) -> Double.compare(a[0], b[0]));
            one[0] = lon;
            one[1] = lat;
            double[] cp = new double[2];
            locate(classes, one, 1, idx, cp);
            int rc = idx[0];
            double[] dp = new double[2];
            int rd = -1;
            if (dem != null) {
                locate(dem, one, 1, idx, dp);
                rd = idx[0];
            }
            float zRoad = builder.elevation(n);
            int made = 0;
            for (double[] c : cand) {
                if (made >= p.linkMax()) {
                    break;
                }
                int g = (int) c[1];
                int gi = g % nx;
                int gj = g / nx;
                double dx = (gi - fx) * s;
                double dy = (gj - fy) * s;
                double len = Math.hypot(dx, dy);
                double ux = len > 0 ? dx / len : 1;
                double uy = len > 0 ? dy / len : 0;
                if (!validate(rc, cp[0], cp[1], cIdx[g], cPx[g], cPy[g], rd, dp[0], dp[1], dIdx[g], dPx[g], dPy[g],
                        lon, lat, gridLon(gi), gridLat(gj), ux, uy)) {
                    rejectedLinks.merge(reason, 1L, Long::sum);
                    continue;
                }
                double metres = Math.max(0.01, shortDistance(lat, lon, gridLat(gj), gridLon(gi)));
                addPair(n, nodeId[g], zRoad, elev[g], metres, EdgeKind.LINK);
                linkEdges += 2;
                made++;
            }
        }
        progress.update("links", roadCount, roadCount);
    }

    // ---------------------------------------------------------------- metadata

    private void metadata() {
        builder.putMetadata("terrain.spacing_m", fmt(p.spacingM()));
        builder.putMetadata("terrain.neighbours", String.valueOf(p.neighbours()));
        builder.putMetadata("terrain.area", area.toString());
        builder.putMetadata("terrain.grid", nx + "x" + ny);
        putFiles("terrain.classes", classes);
        if (dem != null) {
            putFiles("terrain.dem", dem);
        }
    }

    private void putFiles(String key, RasterLayer layer) {
        List<String> names = new ArrayList<>();
        List<String> sums = new ArrayList<>();
        for (GridRaster r : layer.rasters) {
            names.add(r.name);
            Path f = r.file;
            sums.add(f == null ? "-" : Checksums.sha256(f));
        }
        builder.putMetadata(key + ".files", String.join(",", names));
        builder.putMetadata(key + ".sha256", String.join(",", sums));
    }

    private static String fmt(double v) {
        return v == Math.rint(v) ? String.valueOf((long) v) : String.valueOf(v);
    }
}
