package org.robustroute.terrain;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.awt.image.Raster;
import java.io.OutputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.zip.ZipEntry;
import java.util.zip.ZipOutputStream;
import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.stream.ImageInputStream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.graph.BBox;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.graph.EdgeAttributes;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphBuilder;
import org.robustroute.graph.NodeKind;
import org.robustroute.graph.Progress;

/** Opening rasters: values read by windows match an independent reader; bad files are refused clearly. */
class RastersTest {
    @TempDir
    Path dir;

    private Path writeFloat(String name, GeoTiffWriter w) {
        Path f = dir.resolve(name);
        double[] v = new double[40 * 30];
        for (int i = 0; i < v.length; i++) {
            v[i] = 300 + i * 0.25;
        }
        w.write(f, v);
        return f;
    }

    private static GeoTiffWriter floats() {
        return new GeoTiffWriter(40, 30, GeoTiffWriter.SampleType.FLOAT32).georeference(4326, 11.5, 50.0, 0.001);
    }

    @Test
    void plainTiffWithoutGeoreferencingIsRefusedNamingTheFile() {
        Path f = writeFloat("plain.tif", floats().withoutGeoreference());
        assertThatThrownBy(() -> Rasters.openElevation(f)).isInstanceOf(DataException.class)
                .hasMessageContaining(f.toString()).hasMessageContaining("no georeferencing")
                .hasMessageContaining("gdal_translate -a_srs");
    }

    @Test
    void floatRasterWithHorizontalPredictorIsRefusedNamingTheGdalFix() {
        Path f = writeFloat("pred2.tif", floats().predictor(2));
        assertThatThrownBy(() -> Rasters.openElevation(f)).isInstanceOf(DataException.class)
                .hasMessageContaining(f.toString()).hasMessageContaining("Predictor=2")
                .hasMessageContaining("gdal_translate -co PREDICTOR=1 in.tif out.tif");
    }

    @Test
    void floatingPointPredictorIsRefusedNamingTheGdalFix() {
        Path f = writeFloat("pred3.tif", floats().predictorTagOnly(3));
        assertThatThrownBy(() -> Rasters.openElevation(f)).isInstanceOf(DataException.class)
                .hasMessageContaining(f.toString()).hasMessageContaining("Predictor=3")
                .hasMessageContaining("gdal_translate -co PREDICTOR=1 in.tif out.tif");
    }

    @Test
    void int16WithHorizontalPredictorIsReadExactly() {
        Path f = dir.resolve("int16pred.tif");
        double[] v = new double[50 * 20];
        for (int i = 0; i < v.length; i++) {
            v[i] = (i * 37) % 900 - 100;
        }
        new GeoTiffWriter(50, 20, GeoTiffWriter.SampleType.INT16).georeference(4326, 11.5, 50.0, 0.001)
                .predictor(2).write(f, v);
        try (ElevationSource e = Rasters.openElevation(f)) {
            GridRaster r = e.rasters.get(0);
            for (int row = 0; row < 20; row++) {
                for (int col = 0; col < 50; col++) {
                    assertThat(r.value(col, row)).isEqualTo((float) v[row * 50 + col]);
                }
            }
        }
    }

    @Test
    void tiledRasterWithPartialEdgeTilesReadsBackEveryPixel() {
        Path f = dir.resolve("tiled.tif");
        int w = 300;
        int h = 170;
        double[] v = new double[w * h];
        for (int i = 0; i < v.length; i++) {
            v[i] = Math.sin(i * 0.01) * 100;
        }
        new GeoTiffWriter(w, h, GeoTiffWriter.SampleType.FLOAT32).georeference(32632, 650_000, 5_540_000, 2)
                .tiles(64).nodata(-9999).write(f, v);
        try (ElevationSource e = Rasters.openElevation(f)) {
            GridRaster r = e.rasters.get(0);
            for (int row = 0; row < h; row += 7) {
                for (int col = 0; col < w; col += 3) {
                    assertThat(r.value(col, row)).isEqualTo((float) v[row * w + col]);
                }
            }
            assertThat(r.value(w, 0)).isNaN();
        }
    }

    @Test
    void sharedDemReadByWindowsEqualsTheJdkTiffReader() throws Exception {
        Path f = TestData.shared("north-bayreuth_srtm3_dem.tif");
        Raster ref = readWithImageIo(f);
        try (ElevationSource e = Rasters.openElevation(f)) {
            GridRaster r = e.rasters.get(0);
            assertThat(r.width).isEqualTo(355);
            assertThat(r.height).isEqualTo(277);
            for (int row = 0; row < 277; row++) {
                for (int col = 0; col < 355; col++) {
                    assertThat(r.value(col, row)).as("pixel %d,%d", col, row).isEqualTo(ref.getSample(col, row, 0));
                }
            }
            // pixel centre (10, 20) lies at lon 11.389583 + 10.5/1200, lat 50.105417 - 20.5/1200
            double lon = 11.389583333333334 + 10.5 / 1200;
            double lat = 50.105416666666663 - 20.5 / 1200;
            assertThat(e.elevation(lon, lat)).isCloseTo(ref.getSample(10, 20, 0), within(1e-6));
        }
    }

    static Raster readWithImageIo(Path f) throws Exception {
        try (ImageInputStream in = ImageIO.createImageInputStream(f.toFile())) {
            ImageReader reader = ImageIO.getImageReaders(in).next();
            reader.setInput(in);
            Raster r = reader.read(0).getRaster();
            reader.dispose();
            return r;
        }
    }

    @Test
    void srtmTileMatchesTheGeoTiffCutFromIt() throws Exception {
        Path zip = TestData.shared("N50E011.hgt.zip");
        Path tif = TestData.shared("north-bayreuth_srtm3_dem.tif");
        try (ElevationSource hgt = Rasters.openElevation(zip); ElevationSource dem = Rasters.openElevation(tif)) {
            // the GeoTIFF's pixel centres are SRTM posts: the two agree exactly at posts north of 50 N
            for (int k = 0; k < 50; k++) {
                double lon = 11.4 + k * 5 / 1200.0;
                double lat = 50.0 + (k % 9 + 1) * 11 / 1200.0;
                assertThat(hgt.elevation(lon, lat)).as("post %f %f", lon, lat)
                        .isCloseTo(dem.elevation(lon, lat), within(1e-3));
            }
            assertThat(hgt.elevation(11.5, 49.5)).isNaN();
        }
    }

    @Test
    void srtmVoidsHaveNoElevationAndTheNameGivesTheCorner() throws Exception {
        Path f = dir.resolve("S01W002.hgt");
        ByteBuffer b = ByteBuffer.allocate(1201 * 1201 * 2).order(ByteOrder.BIG_ENDIAN);
        for (int row = 0; row < 1201; row++) {
            for (int col = 0; col < 1201; col++) {
                b.putShort((short) (row == 600 && col == 600 ? -32768 : row + col));
            }
        }
        Files.write(f, b.array());
        Path z = dir.resolve("S01W002.hgt.zip");
        try (OutputStream out = Files.newOutputStream(z); ZipOutputStream zo = new ZipOutputStream(out)) {
            zo.putNextEntry(new ZipEntry("S01W002.hgt"));
            zo.write(b.array());
            zo.closeEntry();
        }
        for (Path p : new Path[]{f, z}) {
            try (ElevationSource e = Rasters.openElevation(p)) {
                // row 0 is the northern edge (lat 0), column 0 the western edge (lon -2)
                assertThat(e.elevation(-2.0, 0.0)).isEqualTo(0.0);
                assertThat(e.elevation(-2.0 + 10 / 1200.0, -3 / 1200.0)).isCloseTo(13.0, within(1e-9));
                assertThat(e.elevation(-1.5, -0.5)).isNaN();
                assertThat(e.elevation(-1.5 + 0.5 / 1200, -0.5)).isNaN();
                assertThat(e.elevation(-1.5 + 2 / 1200.0, -0.5)).isCloseTo(1202.0, within(1e-9));
                assertThat(e.extent().minLat()).isCloseTo(-1 - 0.5 / 1200, within(1e-9));
            }
        }
    }

    @Test
    void srtmFileOfTheWrongSizeIsRefused() throws Exception {
        Path f = dir.resolve("N49E011.hgt");
        Files.write(f, new byte[1000]);
        assertThatThrownBy(() -> Rasters.openElevation(f)).isInstanceOf(DataException.class)
                .hasMessageContaining(f.toString()).hasMessageContaining("1000 bytes")
                .hasMessageContaining("truncated or not an SRTM tile");
        Path zip = dir.resolve("N49E012.hgt.zip");
        Files.writeString(zip, "this is no zip");
        assertThatThrownBy(() -> Rasters.openElevation(zip)).isInstanceOf(DataException.class)
                .hasMessageContaining(zip.toString()).hasMessageContaining("contains no .hgt file");
        Path bad = dir.resolve("heights.hgt");
        Files.write(bad, new byte[1201 * 1201 * 2]);
        assertThatThrownBy(() -> Rasters.openElevation(bad)).isInstanceOf(DataException.class)
                .hasMessageContaining("named after its south-west corner");
    }

    @Test
    void srtmZipThatUnpacksToMoreThanAnyTileIsRefusedWithoutUnpackingAllOfIt() throws Exception {
        Path zip = dir.resolve("N49E011.hgt.zip");
        try (ZipOutputStream zo = new ZipOutputStream(Files.newOutputStream(zip))) {
            zo.putNextEntry(new ZipEntry("N49E011.hgt"));
            byte[] zeros = new byte[1 << 20];
            for (int i = 0; i < 64; i++) {
                zo.write(zeros);            // 64 MiB of heights; a 1 arc-second tile has 25.9 MB
            }
            zo.closeEntry();
        }
        assertThatThrownBy(() -> Rasters.openElevation(zip)).isInstanceOf(DataException.class)
                .hasMessage(zip + ": N49E011.hgt unpacks to more than 25934402 bytes, the size of the largest SRTM"
                        + " tile (1 arc-second, 3601 x 3601 heights); the archive is damaged or holds no SRTM tile");
    }

    @Test
    void truncatedTiffIsRefusedNamingTheFile() throws Exception {
        Path f = writeFloat("whole.tif", floats().deflate(false).rowsPerStrip(5));
        byte[] all = Files.readAllBytes(f);
        // keep the header and the directory (at the end) but cut out the data: rewrite with the data cut short
        Path cut = dir.resolve("cut.tif");
        Files.write(cut, java.util.Arrays.copyOf(all, all.length / 2));
        assertThatThrownBy(() -> Rasters.openElevation(cut)).isInstanceOf(DataException.class)
                .hasMessageContaining(cut.toString()).hasMessageContaining("truncated");
    }

    @Test
    void corruptTiffIsRefusedNamingTheFile() throws Exception {
        Path f = writeFloat("ok.tif", floats().deflate(true));
        byte[] all = Files.readAllBytes(f);
        // damage the compressed pixel data (the directory stays intact)
        for (int i = 8; i < 200; i++) {
            all[i] = (byte) (i * 31);
        }
        Path bad = dir.resolve("damaged.tif");
        Files.write(bad, all);
        assertThatThrownBy(() -> {
            try (ElevationSource e = Rasters.openElevation(bad)) {
                e.rasters.get(0).value(0, 0);
            }
        }).isInstanceOf(DataException.class).hasMessageContaining(bad.toString()).hasMessageContaining("corrupt");
        Path junk = dir.resolve("junk.tif");
        Files.write(junk, new byte[]{'I', 'I', 42, 0, (byte) 0xF0, 0x7F, 0, 0, 1, 2, 3});
        assertThatThrownBy(() -> Rasters.openElevation(junk)).isInstanceOf(DataException.class)
                .hasMessageContaining(junk.toString()).hasMessageContaining("truncated or corrupt");
        Path text = dir.resolve("notes.tif");
        Files.writeString(text, "hello, this is not a raster");
        assertThatThrownBy(() -> Rasters.openElevation(text)).isInstanceOf(DataException.class)
                .hasMessageContaining("neither a GeoTIFF nor an SRTM");
    }

    @Test
    void floatClassRasterIsRefused() {
        Path f = writeFloat("classes.tif", floats());
        assertThatThrownBy(() -> Rasters.openClasses(f)).isInstanceOf(DataException.class)
                .hasMessageContaining("integer LAS class codes");
    }

    @Test
    void rastersNotOverlappingTheOsmAreaNameBothExtents() {
        Path dem = writeFloat("faraway.tif", new GeoTiffWriter(40, 30, GeoTiffWriter.SampleType.FLOAT32)
                .georeference(4326, 12.0, 57.8, 0.001));
        Path cls = dir.resolve("faraway-classes.tif");
        new GeoTiffWriter(40, 30, GeoTiffWriter.SampleType.UINT8).georeference(4326, 12.0, 57.8, 0.001)
                .write(cls, new double[40 * 30]);
        GraphBuilder b = new GraphBuilder();
        b.addNode(50.0, 11.5, Float.NaN, NodeKind.ROAD);
        b.addNode(50.01, 11.52, Float.NaN, NodeKind.ROAD);
        b.addEdge(0, 1, new EdgeAttributes(), null);
        Graph roads = b.build();
        try (ElevationSource e = Rasters.openElevation(dem); ClassSource c = Rasters.openClasses(cls)) {
            assertThatThrownBy(() -> TerrainMerger.merge(roads, e, c, TerrainParams.load(ConfigSource.defaults()),
                    Progress.NONE)).isInstanceOf(DataException.class)
                    .hasMessageContaining("do not overlap the OSM road area (lon 11.50000..11.52000, lat"
                            + " 50.00000..50.01000)")
                    .hasMessageContaining("faraway-classes.tif covers lon 12.00000..12.04000, lat 57.77000..57.80000")
                    .hasMessageContaining("faraway.tif covers lon 12.00000..12.04000");
        }
    }

    @Test
    void unknownClassCodesAreCountedAndImpassable() {
        BBox box = new BBox(11.5, 50.0, 11.503, 50.002);
        double pix = 1.0 / 14400;
        // a 10 m strip of code 77 halfway between grid columns 5 and 6
        double kx = org.robustroute.graph.GeoMath.metresPerDegreeLon(50.001);
        double mid = 11.5 + 5.5 * 20 / kx;
        Path cls = TestRasters.wgs84(dir, "codes.tif", GeoTiffWriter.SampleType.UINT8, box, pix, Double.NaN,
                (lo, la) -> Math.abs(lo - mid) * kx < 5 ? 77 : 2);
        try (ClassSource c = Rasters.openClasses(cls)) {
            TerrainMerger.MergeResult r = TerrainMerger.merge(new GraphBuilder().build(), null, c,
                    TerrainParams.load(ConfigSource.defaults()).withBbox(box), Progress.NONE);
            Graph g = r.graph();
            for (int n = 0; n < g.nodeCount(); n++) {
                if (!g.isNode(n)) {
                    continue;
                }
                assertThat(Math.abs(g.lon(n) - mid) * kx).isGreaterThan(5);
            }
            for (int e = 0; e < g.edgeCount(); e++) {
                if (!g.isEdge(e)) {
                    continue;
                }
                assertThat((g.lon(g.source(e)) - mid) * (g.lon(g.target(e)) - mid)).as("edge across the strip")
                        .isPositive();
            }
            assertThat(g.nodeCount()).isGreaterThan(50);
            assertThat(r.report().rejectedEdges()).containsKey("unknown class 77");
            assertThat(r.report().warnings()).singleElement().asString()
                    .contains("codes.tif").contains("not in known_classes").contains("77: ")
                    .contains("treated as impassable");
            long count = Long.parseLong(r.report().warnings().get(0).replaceAll(".*\\(77: (\\d+)\\).*", "$1"));
            assertThat(count).isPositive().isLessThanOrEqualTo((long) c.pixelCount());
        }
    }

    @Test
    void rasterWiderThanTheLimitIsRefusedBeforeItsPixelsAreRead() {
        Path f = writeFloat("wide.tif", floats());
        System.setProperty("robustroute.limit.rasterSidePixels", "3");
        try {
            assertThatThrownBy(() -> Rasters.openElevation(f)).isInstanceOf(DataException.class)
                    .hasMessage(f + " is 40 x 30 pixels, more than the limit of 3; if the file is right, raise the"
                            + " limit with -Drobustroute.limit.rasterSidePixels=N (for the robustroute launcher in"
                            + " ROBUSTROUTE_JAVA_OPTS)");
        } finally {
            System.clearProperty("robustroute.limit.rasterSidePixels");
        }
    }

    @Test
    void stripLargerThanTheLimitIsRefusedBeforeItIsAllocated() {
        Path f = dir.resolve("strips.tif");
        new GeoTiffWriter(600, 600, GeoTiffWriter.SampleType.FLOAT32).georeference(4326, 11.5, 50.0, 0.0001)
                .rowsPerStrip(600).write(f, new double[600 * 600]);
        System.setProperty("robustroute.limit.tiffBlockMb", "1");
        try {
            assertThatThrownBy(() -> Rasters.openElevation(f)).isInstanceOf(DataException.class)
                    .hasMessage(f + " has strips of 600 x 600 pixels, 1.4 MiB decoded, more than the limit of 1 MiB;"
                            + " if the file is right, raise the limit with -Drobustroute.limit.tiffBlockMb=N (for the"
                            + " robustroute launcher in ROBUSTROUTE_JAVA_OPTS)");
        } finally {
            System.clearProperty("robustroute.limit.tiffBlockMb");
        }
    }

    @Test
    void georeferencingOffTheEarthIsRefusedBeforeAnyProjection() {
        // a damaged tiepoint: UTM easting 1e48 m (Jazzer's finding; SIS's Transverse Mercator fails an assertion)
        Path f = dir.resolve("far.tif");
        new GeoTiffWriter(4, 4, GeoTiffWriter.SampleType.FLOAT32).georeference(32632, 1e48, 5_500_000, 10)
                .write(f, new double[16]);
        assertThatThrownBy(() -> Rasters.openElevation(f)).isInstanceOf(DataException.class)
                .hasMessage(f + ": its georeferencing places pixel corner (0, 0) at 1.00000e+48, 5.50000e+06 in"
                        + " WGS 84 / UTM zone 32N, off the earth; the tiepoint or pixel scale is damaged. Georeference"
                        + " it again, for example with `gdal_translate -a_srs EPSG:4326 -a_ullr WEST NORTH EAST SOUTH"
                        + " in.tif out.tif`");
    }

    @Test
    @Timeout(60)
    void predictorStripsShortOfTheirSamplesAreRefusedInsteadOfHangingTheReader() throws Exception {
        // a Deflate strip with the horizontal predictor that decompresses to less than the header says it holds:
        // one band written, 33 samples per pixel claimed. Apache SIS 1.6 waits for the missing bytes forever
        Path f = dir.resolve("bands33.tif");
        new GeoTiffWriter(16, 16, GeoTiffWriter.SampleType.UINT8).georeference(4326, 11.5, 50.0, 0.001)
                .rowsPerStrip(4).predictor(2).write(f, new double[16 * 16]);
        setShortTag(f, 277, 33);
        try (GridRaster r = Rasters.open(f, 1 << 20, true)) {
            assertThatThrownBy(() -> r.value(0, 0)).isInstanceOf(DataException.class)
                    .hasMessage(f + " is corrupt: decoding pixels 0..15 x 0..3 stalled (a strip or tile holds less"
                            + " data than the image needs once decompressed). Download or export the file again, for"
                            + " example with `gdal_translate in.tif out.tif`");
            // the reading thread is left without the watchdog's interrupt
            assertThat(Thread.currentThread().isInterrupted()).isFalse();
        }
    }

    /** Sets the inline SHORT value of a tag in the first directory of a little-endian classic TIFF. */
    private static void setShortTag(Path f, int tag, int value) throws java.io.IOException {
        byte[] b = Files.readAllBytes(f);
        ByteBuffer bb = ByteBuffer.wrap(b).order(ByteOrder.LITTLE_ENDIAN);
        int ifd = bb.getInt(4);
        int n = bb.getShort(ifd) & 0xFFFF;
        for (int i = 0; i < n; i++) {
            int at = ifd + 2 + 12 * i;
            if ((bb.getShort(at) & 0xFFFF) == tag) {
                bb.putShort(at + 8, (short) value);
                Files.write(f, b);
                return;
            }
        }
        throw new AssertionError("no tag " + tag + " in " + f);
    }
}
