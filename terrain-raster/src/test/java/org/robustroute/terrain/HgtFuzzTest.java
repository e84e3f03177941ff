package org.robustroute.terrain;

import com.code_intelligence.jazzer.junit.FuzzTest;
import org.junit.jupiter.api.Timeout;
import org.robustroute.graph.DataException;
import org.robustroute.graph.fuzz.FuzzChecks;

/**
 * Coverage-guided fuzzing of SRTM reading from a zipped tile (the zip archive, the size check, the heights):
 * any input yields heights or a one-line refusal, within the time limit and without filling the disk with what a
 * small archive unpacks to. {@code mvn test -Pfuzz -pl terrain-raster -am -Dfuzz.test=HgtFuzzTest} fuzzes.
 */
class HgtFuzzTest {
    @FuzzTest
    @Timeout(30)
    void hgtZipGivesHeightsOrARefusal(byte[] data) {
        try (GridRaster r = Rasters.open(FuzzChecks.file("N49E011.hgt.zip", data), 1 << 20, false)) {
            GeoTiffFuzzTest.readCorner(r);
        } catch (DataException e) {
            FuzzChecks.assertRefusal(e);
        }
    }
}
