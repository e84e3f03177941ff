package org.robustroute.terrain;

import java.util.Arrays;
import java.util.Locale;
import org.robustroute.graph.BBox;
import org.robustroute.graph.DataException;
import org.robustroute.graph.GeoMath;
import org.robustroute.graph.Graph;

/**
 * The off-road grid of a merge: its area, the local metric frame (equirectangular about the area's centre
 * latitude) and, per grid position, the terrain node id, the height and where the position lies in the class and
 * elevation rasters. Positions are indexed {@code j * nx + i}, column i eastwards, row j northwards.
 */
final class TerrainGrid {
    /** Largest grid the merge accepts, positions; the per-position arrays take about 30 bytes each. */
    private static final long MAX_POSITIONS = 60_000_000L;

    final BBox area;
    /** Metres per degree of longitude and of latitude at the centre latitude. */
    final double kx;
    final double ky;
    /** Grid spacing, metres. */
    final double spacingM;
    final int nx;
    final int ny;
    /** Terrain node id per position, -1 where no node was made. */
    final int[] nodeId;
    /** Height per position, metres; NaN without elevation. */
    final float[] elev;
    /** Index of the class raster covering each position (-1: none) and the pixel coordinates in it. */
    final byte[] cIdx;
    final float[] cPx;
    final float[] cPy;
    /** Index of the elevation raster covering each position (-1: none) and the pixel coordinates in it. */
    final byte[] dIdx;
    final float[] dPx;
    final float[] dPy;

    private TerrainGrid(BBox area, double spacingM, int nx, int ny) {
        this.area = area;
        double lat0 = (area.minLat() + area.maxLat()) / 2;
        this.kx = GeoMath.metresPerDegreeLon(lat0);
        this.ky = GeoMath.metresPerDegreeLat();
        this.spacingM = spacingM;
        this.nx = nx;
        this.ny = ny;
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
    }

    /**
     * Lays the grid over the requested box (or the road graph's box) intersected with the rasters.
     *
     * @throws DataException when the rasters do not overlap the area, naming both extents, or the grid is too large
     */
    static TerrainGrid over(Graph roads, ElevationSource dem, ClassSource classes, TerrainParams p) {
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
        BBox cut = intersect(wanted, classes.extent());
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
        double lat0 = (cut.minLat() + cut.maxLat()) / 2;
        double s = p.spacingM();
        long cols = (long) Math.floor((cut.maxLon() - cut.minLon()) * GeoMath.metresPerDegreeLon(lat0) / s) + 1;
        long rows = (long) Math.floor((cut.maxLat() - cut.minLat()) * GeoMath.metresPerDegreeLat() / s) + 1;
        if (cols * rows > MAX_POSITIONS) {
            throw new DataException(String.format(Locale.ROOT, "the terrain grid would have %,d x %,d nodes; use a"
                    + " larger spacing (now %.1f m) or a smaller area (--bbox)", cols, rows, s));
        }
        return new TerrainGrid(cut, s, (int) cols, (int) rows);
    }

    /** @return the longitude of grid column i, degrees */
    double lon(int i) {
        return area.minLon() + i * spacingM / kx;
    }

    /** @return the latitude of grid row j, degrees */
    double lat(int j) {
        return area.minLat() + j * spacingM / ky;
    }

    /**
     * Finds, for each position, the first raster of the layer that covers it between pixel centres (else on its
     * outer half-pixel rim) and the pixel coordinates there.
     *
     * @param lonLat n interleaved longitude/latitude pairs, degrees
     * @param idx    receives the raster index per position, -1 where no raster covers it
     * @param px     receives n interleaved column/row pixel coordinates
     */
    static void locate(RasterLayer layer, double[] lonLat, int n, int[] idx, double[] px) {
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

    private static BBox intersect(BBox a, BBox b) {
        return new BBox(Math.max(a.minLon(), b.minLon()), Math.max(a.minLat(), b.minLat()),
                Math.min(a.maxLon(), b.maxLon()), Math.min(a.maxLat(), b.maxLat()));
    }

    private static String describe(BBox b) {
        return String.format(Locale.ROOT, "lon %.5f..%.5f, lat %.5f..%.5f", b.minLon(), b.maxLon(), b.minLat(),
                b.maxLat());
    }
}
