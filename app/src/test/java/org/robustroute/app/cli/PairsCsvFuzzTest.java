package org.robustroute.app.cli;

import com.code_intelligence.jazzer.junit.DictionaryEntries;
import com.code_intelligence.jazzer.junit.FuzzTest;
import java.nio.file.Path;
import org.junit.jupiter.api.Timeout;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.graph.FastestWeighting;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Progress;
import org.robustroute.graph.fuzz.FuzzChecks;
import org.robustroute.graph.osm.OsmImporter;
import org.robustroute.graph.osm.RoadConfig;
import org.robustroute.graph.routing.RoutingConfig;

/**
 * Coverage-guided fuzzing of the benchmark pairs file ({@code id,lat1,lon1,lat2,lon2}) on a small road graph:
 * any input gives snapped pairs or a one-line refusal, within the time limit.
 * {@code mvn test -Pfuzz -pl app -am -Dfuzz.test=PairsCsvFuzzTest} fuzzes.
 */
class PairsCsvFuzzTest {
    private static final ConfigSource CONFIG = ConfigSource.defaults();
    private static final RoutingConfig ROUTING = RoutingConfig.load(CONFIG);
    private static final FastestWeighting WEIGHTING = weighting();

    private static FastestWeighting weighting() {
        Path osm = Path.of(System.getProperty("robustroute.root"), "testdata", "osm", "junction-split.osm");
        Graph g = OsmImporter.importFile(osm, CONFIG, Progress.NONE).graph();
        return new FastestWeighting(g, RoadConfig.load(CONFIG), ROUTING.topSpeedKmh(), ROUTING.offRoadSpeedKmh());
    }

    @FuzzTest
    @Timeout(30)
    @DictionaryEntries({"id,lat1,lon1,lat2,lon2", "50.0000", "11.5010", ",", "NaN", "Infinity", "-0", "1e400",
        "\u00ef\u00bb\u00bf"})
    void pairsFileGivesPairsOrARefusal(byte[] data) {
        try {
            BenchPairs.read(FuzzChecks.file("fuzz-pairs.csv", data), WEIGHTING, ROUTING);
        } catch (DataException e) {
            FuzzChecks.assertRefusal(e);
        }
    }
}
