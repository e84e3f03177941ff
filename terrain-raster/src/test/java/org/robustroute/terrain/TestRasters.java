package org.robustroute.terrain;

import java.nio.file.Path;
import org.apache.sis.referencing.CRS;
import org.apache.sis.referencing.CommonCRS;
import org.opengis.referencing.operation.MathTransform;
import org.robustroute.graph.BBox;

/**
 * Writes tiny GeoTIFFs of a "ground" given as functions of longitude and latitude, in WGS84 or in a projected
 * CRS, so that tests can compare what the merge makes of the same ground in different grids.
 */
final class TestRasters {
    /** A quantity of the ground at a position (degrees). */
    interface Ground {
        double at(double lon, double lat);
    }

    private TestRasters() {
    }

    /**
     * Writes the ground over the box (plus a margin) in EPSG:4326 at the given pixel size in degrees.
     */
    static Path wgs84(Path dir, String name, GeoTiffWriter.SampleType type, BBox box, double pixelDeg,
                      double nodata, Ground g) {
        double margin = 4 * pixelDeg;
        double west = box.minLon() - margin;
        double north = box.maxLat() + margin;
        int w = (int) Math.ceil((box.maxLon() - box.minLon() + 2 * margin) / pixelDeg);
        int h = (int) Math.ceil((box.maxLat() - box.minLat() + 2 * margin) / pixelDeg);
        double[] v = new double[w * h];
        for (int r = 0; r < h; r++) {
            for (int c = 0; c < w; c++) {
                v[r * w + c] = g.at(west + (c + 0.5) * pixelDeg, north - (r + 0.5) * pixelDeg);
            }
        }
        Path out = dir.resolve(name);
        GeoTiffWriter wr = new GeoTiffWriter(w, h, type).georeference(4326, west, north, pixelDeg);
        if (!Double.isNaN(nodata)) {
            wr.nodata(nodata);
        }
        wr.write(out, v);
        return out;
    }

    /** Writes the ground over the box (plus a margin) in a projected EPSG CRS at the given pixel size, metres. */
    static Path projected(Path dir, String name, int epsg, GeoTiffWriter.SampleType type, BBox box,
                          double pixelM, double nodata, Ground g) throws Exception {
        // GeoTIFF stores easting before northing whatever the EPSG axis order (SWEREF 99 TM is northing first)
        var crs = org.apache.sis.referencing.crs.AbstractCRS.castOrCopy(CRS.forCode("EPSG:" + epsg))
                .forConvention(org.apache.sis.referencing.cs.AxesConvention.RIGHT_HANDED);
        MathTransform toProj = CRS.findOperation(CommonCRS.WGS84.normalizedGeographic(), crs, null)
                .getMathTransform();
        MathTransform toGeo = toProj.inverse();
        double[] corners = {box.minLon(), box.minLat(), box.maxLon(), box.minLat(), box.minLon(), box.maxLat(),
                box.maxLon(), box.maxLat()};
        toProj.transform(corners, 0, corners, 0, 4);
        double minX = Double.MAX_VALUE;
        double minY = Double.MAX_VALUE;
        double maxX = -Double.MAX_VALUE;
        double maxY = -Double.MAX_VALUE;
        for (int i = 0; i < 4; i++) {
            minX = Math.min(minX, corners[2 * i]);
            maxX = Math.max(maxX, corners[2 * i]);
            minY = Math.min(minY, corners[2 * i + 1]);
            maxY = Math.max(maxY, corners[2 * i + 1]);
        }
        double margin = 4 * pixelM;
        double west = Math.floor(minX - margin);
        double north = Math.ceil(maxY + margin);
        int w = (int) Math.ceil((maxX + margin - west) / pixelM);
        int h = (int) Math.ceil((north - (minY - margin)) / pixelM);
        double[] pts = new double[2 * w * h];
        for (int r = 0; r < h; r++) {
            for (int c = 0; c < w; c++) {
                pts[2 * (r * w + c)] = west + (c + 0.5) * pixelM;
                pts[2 * (r * w + c) + 1] = north - (r + 0.5) * pixelM;
            }
        }
        toGeo.transform(pts, 0, pts, 0, w * h);
        double[] v = new double[w * h];
        for (int i = 0; i < w * h; i++) {
            v[i] = g.at(pts[2 * i], pts[2 * i + 1]);
        }
        Path out = dir.resolve(name);
        GeoTiffWriter wr = new GeoTiffWriter(w, h, type).georeference(epsg, west, north, pixelM).tiles(64);
        if (!Double.isNaN(nodata)) {
            wr.nodata(nodata);
        }
        wr.write(out, v);
        return out;
    }
}
