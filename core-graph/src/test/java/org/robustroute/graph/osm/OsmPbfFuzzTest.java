package org.robustroute.graph.osm;

import com.code_intelligence.jazzer.junit.DictionaryEntries;
import com.code_intelligence.jazzer.junit.FuzzTest;
import org.junit.jupiter.api.Timeout;
import org.robustroute.graph.DataException;
import org.robustroute.graph.Progress;
import org.robustroute.graph.RoadSpeeds;
import org.robustroute.graph.fuzz.FuzzChecks;

/**
 * Coverage-guided fuzzing of the OSM PBF import: any input gives a routable graph or a one-line refusal, within
 * the time limit. The seeds are small extracts written by osmosis, with zlib blobs and with raw (uncompressed)
 * blobs so that mutations reach the protobuf decoding; {@code mvn test -Pfuzz -Dfuzz.test=OsmPbfFuzzTest} fuzzes.
 */
class OsmPbfFuzzTest {
    private static final RoadSpeeds SPEEDS = RoadConfig.load();

    @FuzzTest
    @Timeout(30)
    @DictionaryEntries({"OSMHeader", "OSMData", "OsmSchema-V0.6", "DenseNodes", "HistoricalInformation",
        "highway", "residential", "oneway", "maxspeed", "access", "no", "yes"})
    void osmPbfGivesARoutableGraphOrARefusal(byte[] data) {
        try {
            FuzzChecks.assertSaneGraph(OsmImporter.importFile(FuzzChecks.file("fuzz.osm.pbf", data), SPEEDS,
                    Progress.NONE).graph());
        } catch (DataException e) {
            FuzzChecks.assertRefusal(e);
        }
    }
}
