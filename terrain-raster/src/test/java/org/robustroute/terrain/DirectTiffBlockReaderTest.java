package org.robustroute.terrain;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The direct decoder gives exactly what Apache SIS decodes, for every layout it claims. */
class DirectTiffBlockReaderTest {
    @TempDir
    Path dir;

    static void assertSameAsSis(Path f) {
        TiffInfo info = TiffInfo.read(f);
        assertThat(DirectTiffBlockReader.supports(info)).as(info.toString()).isTrue();
        try (SisBlockReader sis = SisBlockReader.open(f, info);
             DirectTiffBlockReader direct = DirectTiffBlockReader.open(f, info)) {
            int bw = direct.blockWidth();
            int bh = direct.blockHeight();
            for (int y = 0; y < info.height; y += bh) {
                for (int x = 0; x < info.width; x += bw) {
                    int w = Math.min(bw, info.width - x);
                    int h = Math.min(bh, info.height - y);
                    float[] a = new float[w * h];
                    float[] b = new float[w * h];
                    sis.read(x, y, w, h, a);
                    direct.read(x, y, w, h, b);
                    assertThat(b).as("%s block at %d,%d", f.getFileName(), x, y).containsExactly(a);
                }
            }
        }
    }

    @Test
    void sharedRastersDecodeAsSisDoes() {
        assertSameAsSis(TestData.shared("north-bayreuth_srtm3_dem.tif"));
        assertSameAsSis(TestData.shared("north-bayreuth_landclass_las.tif"));
    }

    @Test
    void generatedLayoutsDecodeAsSisDoes() {
        int w = 200;
        int h = 150;
        double[] v = new double[w * h];
        for (int i = 0; i < v.length; i++) {
            v[i] = ((i * 7919L) % 2000) - 1000;
        }
        double[] u = v.clone();
        for (int i = 0; i < u.length; i++) {
            u[i] = Math.abs(u[i]) % 256;
        }
        new GeoTiffWriter(w, h, GeoTiffWriter.SampleType.INT16).georeference(4326, 11, 50, 0.001).tiles(64)
                .predictor(2).write(dir.resolve("a.tif"), v);
        new GeoTiffWriter(w, h, GeoTiffWriter.SampleType.INT16).georeference(4326, 11, 50, 0.001).rowsPerStrip(7)
                .deflate(false).write(dir.resolve("b.tif"), v);
        new GeoTiffWriter(w, h, GeoTiffWriter.SampleType.FLOAT32).georeference(32632, 6e5, 5.5e6, 5).tiles(32)
                .write(dir.resolve("c.tif"), v);
        new GeoTiffWriter(w, h, GeoTiffWriter.SampleType.UINT8).georeference(3006, 3e5, 6.4e6, 5).rowsPerStrip(3)
                .predictor(2).write(dir.resolve("d.tif"), u);
        for (String n : new String[]{"a.tif", "b.tif", "c.tif", "d.tif"}) {
            assertSameAsSis(dir.resolve(n));
        }
    }
}
