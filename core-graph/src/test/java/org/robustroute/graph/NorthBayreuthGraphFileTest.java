package org.robustroute.graph;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.graph.index.NorthBayreuth;

/** The graph file on the real North Bayreuth road graph. */
class NorthBayreuthGraphFileTest {
    @TempDir
    Path dir;

    @Test
    void realGraphRoundTripsIdenticallyWithItsImportMetadata() {
        Graph g = NorthBayreuth.graph();
        Path f = dir.resolve("north-bayreuth.rrg");
        GraphFile.write(g, f);
        Graph back = GraphFile.read(f);
        GraphFileTest.assertSameGraph(g, back);
        assertThat(back.metadata()).containsEntry("source.osm.sha256",
                "ff9ef030cd5d2eeef466496e93668599024399721aa847a1bb2f9fd010439391");
        GraphFile.Header h = GraphFile.readHeader(f);
        assertThat(h.nodeCount()).isEqualTo(g.nodeCount());
        assertThat(h.edgeCount()).isEqualTo(g.edgeCount());
        // the road rules travel with the file: limits, barriers and turn-state copies
        assertThat(back.rules().ruleCount()).isGreaterThan(10);
        assertThat(back.turnCopyCount()).isEqualTo(g.turnCopyCount()).isPositive();
    }
}
