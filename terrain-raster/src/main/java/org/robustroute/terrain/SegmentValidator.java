package org.robustroute.terrain;

/**
 * Decides whether a straight segment between two grid positions (or a road node and a grid position) may become
 * an off-road edge, at full raster resolution: every class pixel it crosses must be buildable and the DEM must
 * have data along it. Gives the most restrictive class crossed, whether it crosses water and the largest
 * cross-slope sampled at the DEM's pixel spacing.
 * <p>
 * An instance reads the rasters through cursors of its own ({@link GridRaster.Cursor}): threads that check
 * segments at once each use their own instance ({@link #forAnotherThread()}).
 */
final class SegmentValidator {
    /**
     * The outcome of one check.
     *
     * @param refusal    why the segment is refused ("impassable class 80", "no elevation"), or null when accepted
     * @param landClass  the most restrictive class code crossed, -1 when none was read
     * @param water      whether a crossed class is water
     * @param crossSlope the largest absolute cross-slope along the segment, rise over run; NaN when unknown
     */
    record Segment(String refusal, int landClass, boolean water, float crossSlope) {
        boolean accepted() {
            return refusal == null;
        }
    }

    private final ElevationSource dem;
    private final ClassSource classes;
    private final TerrainParams p;
    private final double kx;
    private final double ky;
    /** Per DEM raster: {dcol/dx, drow/dx, dcol/dy, drow/dy}, pixels per metre. */
    private final double[][] demJacobian;
    /** Smallest pixel size of the class rasters and of the DEM rasters, metres. */
    private final double classStepM;
    private final double demStepM;
    /** This instance's places in the block caches of the class rasters and of the DEM rasters. */
    private final GridRaster.Cursor[] classCursors;
    private final GridRaster.Cursor[] demCursors;

    SegmentValidator(TerrainGrid grid, ElevationSource dem, ClassSource classes, TerrainParams p) {
        this.dem = dem;
        this.classes = classes;
        this.p = p;
        this.kx = grid.kx;
        this.ky = grid.ky;
        this.classStepM = minPixelM(classes);
        this.demStepM = dem == null ? Double.NaN : minPixelM(dem);
        this.classCursors = cursors(classes);
        this.demCursors = cursors(dem);
        if (dem == null) {
            demJacobian = null;
        } else {
            demJacobian = new double[dem.rasters.size()][];
            double cLon = (grid.area.minLon() + grid.area.maxLon()) / 2;
            double cLat = (grid.area.minLat() + grid.area.maxLat()) / 2;
            double d = 10;
            for (int i = 0; i < dem.rasters.size(); i++) {
                double[] pts = {cLon, cLat, cLon + d / kx, cLat, cLon, cLat + d / ky};
                dem.rasters.get(i).toPixel(pts, 3);
                demJacobian[i] = new double[]{(pts[2] - pts[0]) / d, (pts[3] - pts[1]) / d,
                        (pts[4] - pts[0]) / d, (pts[5] - pts[1]) / d};
            }
        }
    }

    private SegmentValidator(SegmentValidator v) {
        this.dem = v.dem;
        this.classes = v.classes;
        this.p = v.p;
        this.kx = v.kx;
        this.ky = v.ky;
        this.demJacobian = v.demJacobian;
        this.classStepM = v.classStepM;
        this.demStepM = v.demStepM;
        this.classCursors = cursors(classes);
        this.demCursors = cursors(dem);
    }

    /** @return a validator giving the same answers, with cursors of its own, for use on another thread */
    SegmentValidator forAnotherThread() {
        return new SegmentValidator(this);
    }

    private static GridRaster.Cursor[] cursors(RasterLayer layer) {
        GridRaster.Cursor[] c = new GridRaster.Cursor[layer == null ? 0 : layer.rasters.size()];
        for (int i = 0; i < c.length; i++) {
            c[i] = new GridRaster.Cursor();
        }
        return c;
    }

    /** @return the largest pixel side of the layer's rasters, metres (1 when unknown) */
    static double maxPixelM(RasterLayer layer) {
        double m = 0;
        for (GridRaster r : layer.rasters) {
            double[] px = r.pixelSizeMetres();
            m = Math.max(m, Math.max(px[0], px[1]));
        }
        return Double.isFinite(m) && m > 0 ? m : 1;
    }

    /** @return the smallest pixel size of the layer's rasters, metres (1 when unknown) */
    static double minPixelM(RasterLayer layer) {
        double m = Double.POSITIVE_INFINITY;
        for (GridRaster r : layer.rasters) {
            double[] px = r.pixelSizeMetres();
            m = Math.min(m, Math.min(px[0], px[1]));
        }
        return Double.isFinite(m) && m > 0 ? m : 1;
    }

    /**
     * Checks the straight segment A-B. Each end is given by its class raster index and pixel position (index -1:
     * no raster), its DEM raster index and pixel position, and its longitude/latitude for the fallbacks where the
     * two ends lie in different rasters.
     *
     * @param ux unit direction of the segment in the metric frame, east component
     * @param uy unit direction, north component
     */
    Segment validate(int ca, double cax, double cay, int cb, double cbx, double cby,
                     int da, double dax, double day, int db, double dbx, double dby,
                     double lonA, double latA, double lonB, double latB, double ux, double uy) {
        ClassWalk walk = new ClassWalk(p);
        boolean ok = ca >= 0 && ca == cb
                ? walkClasses(walk, classes.rasters.get(ca), classCursors[ca], cax, cay, cbx, cby)
                : sampleClasses(walk, lonA, latA, lonB, latB);
        if (!ok || dem == null) {
            return walk.segment(Float.NaN);
        }
        return da >= 0 && da == db
                ? profile(walk, da, dax, day, dbx, dby, ux, uy)
                : sampleProfile(walk, lonA, latA, lonB, latB, ux, uy);
    }

    /** The classes accepted so far along one segment, and the refusal that ended it. */
    private static final class ClassWalk {
        private final TerrainParams p;
        int landClass = -1;
        boolean water;
        String refusal;

        ClassWalk(TerrainParams p) {
            this.p = p;
        }

        boolean accept(float v) {
            if (Float.isNaN(v)) {
                refusal = "no class data";
                return false;
            }
            int code = (int) v;
            if (!p.isKnown(code)) {
                refusal = "unknown class " + code;
                return false;
            }
            if (!p.isBuildable(code)) {
                refusal = "impassable class " + code;
                return false;
            }
            if (landClass < 0 || p.restrictiveness(code) > p.restrictiveness(landClass)) {
                landClass = code;
            }
            if (p.isWater(code)) {
                water = true;
            }
            return true;
        }

        Segment refuse(String why) {
            refusal = why;
            return segment(Float.NaN);
        }

        Segment segment(float crossSlope) {
            return new Segment(refusal, landClass, water, crossSlope);
        }
    }

    /** Checks every class pixel the segment touches ({@link Supercover}, corners included). */
    private static boolean walkClasses(ClassWalk walk, GridRaster r, GridRaster.Cursor cur, double ax, double ay,
                                       double bx, double by) {
        // shift so that pixel (c, r), centred on integer coordinates, covers [c, c + 1)
        return Supercover.walk(ax + 0.5, ay + 0.5, bx + 0.5, by + 0.5,
                (c, row) -> walk.accept(r.value(cur, c, row)));
    }

    /** Fallback where the two ends lie in different class rasters: samples at a quarter of the pixel size. */
    private boolean sampleClasses(ClassWalk walk, double lonA, double latA, double lonB, double latB) {
        double lenM = Math.hypot((lonB - lonA) * kx, (latB - latA) * ky);
        int n = Math.max(1, (int) Math.ceil(lenM / (classStepM / 4)));
        for (int k = 0; k <= n; k++) {
            double t = (double) k / n;
            int code = classes.classAt(lonA + (lonB - lonA) * t, latA + (latB - latA) * t);
            if (!walk.accept(code == ClassSource.NO_DATA ? Float.NaN : code)) {
                return false;
            }
        }
        return true;
    }

    /** Heights along the segment at the DEM's pixel spacing; cross-slope from the heights one pixel aside. */
    private Segment profile(ClassWalk walk, int ri, double ax, double ay, double bx, double by, double ux, double uy) {
        GridRaster r = dem.rasters.get(ri);
        GridRaster.Cursor cur = demCursors[ri];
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
            double z = r.bilinear(cur, c, rr);
            if (Double.isNaN(z)) {
                return walk.refuse("no elevation");
            }
            double zl = r.bilinear(cur, c + pc, rr + pr);
            double zr = r.bilinear(cur, c - pc, rr - pr);
            if (!Double.isNaN(zl) && !Double.isNaN(zr)) {
                // central difference across the segment: (z_left - z_right) / (2 h)
                maxCross = Math.max(maxCross, Math.abs(zl - zr) / (2 * h));
                anyCross = true;
            }
        }
        return walk.segment(anyCross ? (float) maxCross : Float.NaN);
    }

    /** Fallback where the ends lie in different DEM rasters: samples in longitude/latitude at the pixel size. */
    private Segment sampleProfile(ClassWalk walk, double lonA, double latA, double lonB, double latB, double ux, double uy) {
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
                return walk.refuse("no elevation");
            }
            double zl = dem.elevation(lon + offLon, lat + offLat);
            double zr = dem.elevation(lon - offLon, lat - offLat);
            if (!Double.isNaN(zl) && !Double.isNaN(zr)) {
                maxCross = Math.max(maxCross, Math.abs(zl - zr) / (2 * h));
                anyCross = true;
            }
        }
        return walk.segment(anyCross ? (float) maxCross : Float.NaN);
    }
}
