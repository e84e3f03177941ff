package org.robustroute.robustness.exposure;

import com.code_intelligence.jazzer.junit.DictionaryEntries;
import com.code_intelligence.jazzer.junit.FuzzTest;
import org.junit.jupiter.api.Timeout;
import org.robustroute.graph.DataException;
import org.robustroute.graph.fuzz.FuzzChecks;

/**
 * Coverage-guided fuzzing of the threat GeoJSON reader: any input gives threats or a one-line refusal, within the
 * time limit. {@code mvn test -Pfuzz -pl robustness -am -Dfuzz.test=ThreatGeoJsonFuzzTest} fuzzes.
 */
class ThreatGeoJsonFuzzTest {
    @FuzzTest
    @Timeout(30)
    @DictionaryEntries({"\"FeatureCollection\"", "\"features\"", "\"Feature\"", "\"geometry\"", "\"type\"",
        "\"Point\"", "\"Polygon\"", "\"MultiPolygon\"", "\"coordinates\"", "\"properties\"", "\"kind\"",
        "\"radar\"", "\"eye-linear\"", "\"range_m\"", "\"rate_per_min\"", "\"height_m\"", "\"mode\"", "\"no-go\"",
        "\"penalty\"", "\"penalty_s_per_s\"", "NaN", "1e400", "-0.0", "null"})
    void threatGeoJsonGivesThreatsOrARefusal(byte[] data) {
        try {
            new ThreatReader(2).read(FuzzChecks.file("fuzz.geojson", data));
        } catch (DataException e) {
            FuzzChecks.assertRefusal(e);
        }
    }
}
