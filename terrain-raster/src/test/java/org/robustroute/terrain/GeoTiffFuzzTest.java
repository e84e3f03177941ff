package org.robustroute.terrain;

import com.code_intelligence.jazzer.junit.DictionaryEntries;
import com.code_intelligence.jazzer.junit.FuzzTest;
import org.junit.jupiter.api.Timeout;
import org.robustroute.graph.DataException;
import org.robustroute.graph.fuzz.FuzzChecks;

/**
 * Coverage-guided fuzzing of the GeoTIFF reading (header checks, georeferencing through Apache SIS, direct strip
 * and tile decoding): any input opens and yields pixel values, or is refused in one line, within the time limit
 * and the test heap. Inputs of odd length are opened as land-class rasters, the others as elevation.
 * {@code mvn test -Pfuzz -pl terrain-raster -am -Dfuzz.test=GeoTiffFuzzTest} fuzzes.
 */
class GeoTiffFuzzTest {
    /** Pixels read per input at most: enough to touch every block of the small seeds. */
    private static final int READ_SIDE = 64;

    @FuzzTest
    @Timeout(30)
    @DictionaryEntries({"II*\u0000", "MM\u0000*", "II+\u0000\u0008\u0000\u0000\u0000"})
    void geoTiffGivesHeightsOrARefusal(byte[] data) {
        try (GridRaster r = Rasters.open(FuzzChecks.file("fuzz.tif", data), 1 << 20, data.length % 2 == 1)) {
            readCorner(r);
        } catch (DataException e) {
            FuzzChecks.assertRefusal(e);
        }
    }

    /** Reads the top-left pixels and the last row and column, which exercise partial blocks. */
    static void readCorner(GridRaster r) {
        for (int row = 0; row < Math.min(READ_SIDE, r.height); row++) {
            for (int col = 0; col < Math.min(READ_SIDE, r.width); col++) {
                r.value(col, row);
            }
        }
        r.value(r.width - 1, r.height - 1);
        r.value(r.width - 1, 0);
        r.value(0, r.height - 1);
    }
}
