package org.robustroute.graph.osm;

import com.code_intelligence.jazzer.junit.DictionaryEntries;
import com.code_intelligence.jazzer.junit.FuzzTest;
import org.junit.jupiter.api.Timeout;
import org.robustroute.graph.DataException;
import org.robustroute.graph.Progress;
import org.robustroute.graph.RoadSpeeds;
import org.robustroute.graph.fuzz.FuzzChecks;

/**
 * Coverage-guided fuzzing of the OSM XML import (plain, and gzip or bzip2 when the mutated bytes start so): any
 * input gives a routable graph or a one-line refusal, within the time limit. The normal test run replays the
 * seed corpus in {@code OsmXmlFuzzTestInputs/}; {@code mvn test -Pfuzz -Dfuzz.test=OsmXmlFuzzTest} fuzzes.
 */
class OsmXmlFuzzTest {
    private static final RoadSpeeds SPEEDS = RoadConfig.load();

    @FuzzTest
    @Timeout(30)
    @DictionaryEntries({"<osm version=\"0.6\">", "</osm>", "<node id=\"", "\" version=\"1\" lat=\"", "\" lon=\"",
        "<way id=\"", "</way>", "<nd ref=\"", "<tag k=\"", "\" v=\"", "highway", "oneway", "maxspeed",
        "motorcar", "access", "surface", "residential", "primary", "track", "yes", "-1", "no", "<relation id=\"",
        "<member type=\"way\" ref=\"", "<bounds minlat=\"", "NaN", "Infinity", "1e308", "999", "-0", "&amp;",
        "<![CDATA[", "<!DOCTYPE osm [<!ENTITY a \"aaaa\">]>"})
    void osmXmlGivesARoutableGraphOrARefusal(byte[] data) {
        try {
            FuzzChecks.assertSaneGraph(OsmImporter.importFile(FuzzChecks.file("fuzz.osm", data), SPEEDS,
                    Progress.NONE).graph());
        } catch (DataException e) {
            FuzzChecks.assertRefusal(e);
        }
    }
}
