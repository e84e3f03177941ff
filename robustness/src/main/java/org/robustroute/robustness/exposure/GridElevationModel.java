package org.robustroute.robustness.exposure;

import org.robustroute.graph.GeoMath;
import org.robustroute.graph.Graph;

/**
 * An elevation model from the elevations stored on graph nodes: the nodes are averaged into a regular grid of
 * cells (about the DEM spacing) and looked up bilinearly, so a lookup is constant time. Terrain nodes sit on the
 * DEM-derived grid, so over terrain this reproduces the DEM at the graph's spacing. Cells without a node are NaN,
 * and a NaN never blocks the view.
 */
public final class GridElevationModel implements ElevationModel {
    private final double lat0;
    private final double lon0;
    private final double dLat;
    private final double dLon;
    private final int rows;
    private final int cols;
    private final float[] z;

    private GridElevationModel(double lat0, double lon0, double dLat, double dLon, int rows, int cols, float[] z) {
        this.lat0 = lat0;
        this.lon0 = lon0;
        this.dLat = dLat;
        this.dLon = dLon;
        this.rows = rows;
        this.cols = cols;
        this.z = z;
    }

    /**
     * @param cellM grid cell size, metres
     * @return the model of the graph's node elevations, or null when no node has an elevation
     */
    public static GridElevationModel of(Graph g, double cellM) {
        double minLat = Double.MAX_VALUE;
        double maxLat = -Double.MAX_VALUE;
        double minLon = Double.MAX_VALUE;
        double maxLon = -Double.MAX_VALUE;
        int known = 0;
        for (int n = 0; n < g.nodeCount(); n++) {
            if (!g.isNode(n) || Float.isNaN(g.elevation(n))) {
                continue;
            }
            known++;
            minLat = Math.min(minLat, g.lat(n));
            maxLat = Math.max(maxLat, g.lat(n));
            minLon = Math.min(minLon, g.lon(n));
            maxLon = Math.max(maxLon, g.lon(n));
        }
        if (known == 0) {
            return null;
        }
        double dLat = cellM / GeoMath.metresPerDegreeLat();
        double dLon = cellM / GeoMath.metresPerDegreeLon((minLat + maxLat) / 2);
        int rows = (int) Math.floor((maxLat - minLat) / dLat) + 1;
        int cols = (int) Math.floor((maxLon - minLon) / dLon) + 1;
        double[] sum = new double[rows * cols];
        int[] count = new int[rows * cols];
        for (int n = 0; n < g.nodeCount(); n++) {
            if (!g.isNode(n)) {
                continue;
            }
            float e = g.elevation(n);
            if (Float.isNaN(e)) {
                continue;
            }
            int r = (int) Math.floor((g.lat(n) - minLat) / dLat);
            int c = (int) Math.floor((g.lon(n) - minLon) / dLon);
            sum[r * cols + c] += e;
            count[r * cols + c]++;
        }
        float[] z = new float[rows * cols];
        for (int i = 0; i < z.length; i++) {
            z[i] = count[i] == 0 ? Float.NaN : (float) (sum[i] / count[i]);
        }
        return new GridElevationModel(minLat, minLon, dLat, dLon, rows, cols, z);
    }

    @Override
    public double elevation(double lat, double lon) {
        // cell centres sit at (r + 0.5, c + 0.5); interpolate between the four around the point, skipping NaNs
        double fr = (lat - lat0) / dLat - 0.5;
        double fc = (lon - lon0) / dLon - 0.5;
        int r0 = (int) Math.floor(fr);
        int c0 = (int) Math.floor(fc);
        double tr = fr - r0;
        double tc = fc - c0;
        double acc = 0;
        double wsum = 0;
        for (int i = 0; i <= 1; i++) {
            for (int j = 0; j <= 1; j++) {
                int r = r0 + i;
                int c = c0 + j;
                if (r < 0 || c < 0 || r >= rows || c >= cols) {
                    continue;
                }
                float v = z[r * cols + c];
                if (Float.isNaN(v)) {
                    continue;
                }
                double w = (i == 0 ? 1 - tr : tr) * (j == 0 ? 1 - tc : tc);
                acc += w * v;
                wsum += w;
            }
        }
        return wsum > 1e-12 ? acc / wsum : Double.NaN;
    }
}
