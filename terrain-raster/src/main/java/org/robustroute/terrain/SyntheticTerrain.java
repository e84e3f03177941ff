package org.robustroute.terrain;

import java.nio.file.Path;
import org.apache.sis.referencing.CRS;
import org.apache.sis.referencing.CommonCRS;
import org.opengis.referencing.operation.MathTransform;
import org.opengis.referencing.operation.TransformException;
import org.opengis.util.FactoryException;
import org.robustroute.graph.BBox;
import org.robustroute.graph.EdgeAttributes;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphBuilder;
import org.robustroute.graph.LasClass;
import org.robustroute.graph.NodeKind;
import org.robustroute.graph.Progress;
import org.robustroute.graph.RoadClass;

/**
 * A generated test landscape for streaming benchmarks: a square elevation raster (float32) and class raster
 * (uint8) of the same size in UTM zone 32N (EPSG:32632), both tiled 256 x 256 and Deflate-compressed, written
 * block by block so that rasters far larger than the heap can be made; plus a road grid over it. Heights are
 * rolling hills; classes are ground with forest patches, a river band and a regular pattern of buildings.
 */
public final class SyntheticTerrain {
    /**
     * @param dem     the elevation GeoTIFF
     * @param classes the class GeoTIFF
     * @param area    a longitude/latitude box inside both rasters, degrees
     * @param roads   a grid of roads every kilometre over the area
     */
    public record Result(Path dem, Path classes, BBox area, Graph roads) {
    }

    private static final double EAST0 = 650_000;
    private static final double NORTH0 = 5_545_000;

    private SyntheticTerrain() {
    }

    /**
     * @param dir    where to write {@code synthetic-dem.tif} and {@code synthetic-classes.tif}
     * @param size   raster width and height, pixels
     * @param pixelM pixel size, metres
     */
    public static Result write(Path dir, int size, double pixelM, Progress progress) {
        return write(dir, size, pixelM, progress, false);
    }

    /**
     * As {@link #write(Path, int, double, Progress)}; with {@code reuse}, rasters of the right size already in
     * the folder (from an earlier run with the same size and pixel) are kept instead of written again.
     */
    public static Result write(Path dir, int size, double pixelM, Progress progress, boolean reuse) {
        Progress pr = progress == null ? Progress.NONE : progress;
        Path dem = dir.resolve("synthetic-dem.tif");
        Path cls = dir.resolve("synthetic-classes.tif");
        if (reuse && sized(dem, size) && sized(cls, size)) {
            return finish(dem, cls, size, pixelM);
        }
        long blocks = (long) Math.ceil(size / 256.0) * (long) Math.ceil(size / 256.0);
        long[] done = {0};
        new GeoTiffWriter(size, size, GeoTiffWriter.SampleType.FLOAT32).georeference(32632, EAST0, NORTH0, pixelM)
                .tiles(256).deflateLevel(1).nodata(-9999).write(dem, (x0, y0, w, h, out) -> {
                    double[] sx = new double[w];
                    double[] fx = new double[w];
                    for (int c = 0; c < w; c++) {
                        double x = (x0 + c) * pixelM;
                        sx[c] = Math.sin(x / 300);
                        fx[c] = 5 * Math.sin(x / 37);
                    }
                    for (int r = 0; r < h; r++) {
                        double y = (y0 + r) * pixelM;
                        double cy = 30 * Math.cos(y / 400);
                        double fy = 4 * Math.sin(y / 53);
                        for (int c = 0; c < w; c++) {
                            // whole sixteenths of a metre: exact in float32, and the file compresses
                            out[r * w + c] = Math.rint((400 + sx[c] * cy + fx[c] + fy) * 16) / 16;
                        }
                    }
                    pr.update("writing synthetic DEM tiles", ++done[0], blocks);
                });
        done[0] = 0;
        new GeoTiffWriter(size, size, GeoTiffWriter.SampleType.UINT8).georeference(32632, EAST0, NORTH0, pixelM)
                .tiles(256).deflateLevel(1).write(cls, (x0, y0, w, h, out) -> {
                    double[] sx = new double[w];
                    for (int c = 0; c < w; c++) {
                        sx[c] = Math.sin((x0 + c) * pixelM / 300);
                    }
                    for (int r = 0; r < h; r++) {
                        double y = (y0 + r) * pixelM;
                        double cy = Math.cos(y / 400);
                        for (int c = 0; c < w; c++) {
                            out[r * w + c] = classAt((x0 + c) * pixelM, y, sx[c] * cy);
                        }
                    }
                    pr.update("writing synthetic class tiles", ++done[0], blocks);
                });
        return finish(dem, cls, size, pixelM);
    }

    private static boolean sized(Path f, int size) {
        if (!java.nio.file.Files.isRegularFile(f)) {
            return false;
        }
        try {
            TiffInfo t = TiffInfo.read(f);
            return t.width == size && t.height == size;
        } catch (RuntimeException e) {
            return false;
        }
    }

    private static Result finish(Path dem, Path cls, int size, double pixelM) {
        double extent = size * pixelM;
        try {
            MathTransform toGeo = CRS.findOperation(CRS.forCode("EPSG:32632"), CommonCRS.WGS84.normalizedGeographic(),
                    null).getMathTransform();
            double m = 50;
            double[] c = {EAST0 + m, NORTH0 - m, EAST0 + extent - m, NORTH0 - m, EAST0 + m, NORTH0 - extent + m,
                    EAST0 + extent - m, NORTH0 - extent + m};
            toGeo.transform(c, 0, c, 0, 4);
            BBox area = new BBox(Math.max(c[0], c[4]), Math.max(c[5], c[7]), Math.min(c[2], c[6]),
                    Math.min(c[1], c[3]));
            GraphBuilder b = new GraphBuilder();
            int n = (int) Math.floor(extent / 1000) - 1;
            int[] id = new int[(n + 1) * (n + 1)];
            double[] pt = new double[2];
            for (int j = 0; j <= n; j++) {
                for (int i = 0; i <= n; i++) {
                    pt[0] = EAST0 + 500 + i * 1000;
                    pt[1] = NORTH0 - 500 - j * 1000;
                    toGeo.transform(pt, 0, pt, 0, 1);
                    id[j * (n + 1) + i] = b.addNode(pt[1], pt[0], Float.NaN, NodeKind.ROAD);
                }
            }
            EdgeAttributes a = new EdgeAttributes();
            a.roadClass = RoadClass.TERTIARY;
            for (int j = 0; j <= n; j++) {
                for (int i = 0; i <= n; i++) {
                    int here = id[j * (n + 1) + i];
                    if (i < n) {
                        b.addEdge(here, id[j * (n + 1) + i + 1], a, null);
                        b.addEdge(id[j * (n + 1) + i + 1], here, a, null);
                    }
                    if (j < n) {
                        b.addEdge(here, id[(j + 1) * (n + 1) + i], a, null);
                        b.addEdge(id[(j + 1) * (n + 1) + i], here, a, null);
                    }
                }
            }
            return new Result(dem, cls, area, b.build());
        } catch (FactoryException | TransformException e) {
            throw new IllegalStateException("UTM 32N must be available", e);
        }
    }

    /**
     * The class at a position in metres from the raster's upper-left corner (x east, y south).
     *
     * @param hill sin(x / 300) * cos(y / 400), the hill shape (forest where it is high)
     */
    static int classAt(double x, double y, double hill) {
        // buildings: 16 m squares on a 250 m lattice, offset from the 1 km road grid
        double bx = (x + 70) % 250;
        double by = (y + 70) % 250;
        if (bx < 16 && by < 16) {
            return LasClass.BUILDING;
        }
        // a river 12 m wide running diagonally
        if (Math.abs((x - y * 0.7) % 3000) < 12) {
            return LasClass.WATER;
        }
        // forest where the hills are high
        if (hill > 0.6) {
            return LasClass.HIGH_VEGETATION;
        }
        return (int) (x / 2000) % 2 == 0 ? LasClass.GROUND : LasClass.LOW_VEGETATION;
    }
}
