package org.robustroute.graph.index;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Progress;
import org.robustroute.graph.osm.OsmImporter;
import org.robustroute.graph.osm.RoadConfig;

/** The real North Bayreuth road graph (../shared/data), imported once per test JVM. Fails when the data is absent. */
public final class NorthBayreuth {
    private static Graph graph;

    private NorthBayreuth() {
    }

    /** @return the extract's file; fails the test, naming the path, when it is missing */
    public static Path pbf() {
        String root = System.getProperty("robustroute.root");
        assertThat(root).as("system property robustroute.root (set by surefire)").isNotNull();
        Path p = Path.of(root).resolve("../shared/data/north-bayreuth.osm.pbf").normalize();
        assertThat(p).as("real data file %s (see ../shared/data/PROVENANCE.md)", p).exists();
        return p;
    }

    /** @return the imported road graph */
    public static synchronized Graph graph() {
        if (graph == null) {
            graph = OsmImporter.importFile(pbf(), RoadConfig.load(), Progress.NONE).graph();
        }
        return graph;
    }
}
