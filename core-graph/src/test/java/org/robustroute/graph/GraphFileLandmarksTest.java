package org.robustroute.graph;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.graph.routing.Landmarks;
import org.robustroute.graph.routing.LowerBoundSpeeds;

/** The ALT landmarks travel with the graph file. */
class GraphFileLandmarksTest {
    @TempDir
    Path dir;

    private static Graph withLandmarks() {
        Graph g = TestGraphs.random(3, 120, 3);
        g.attachLandmarks(Landmarks.compute(g, LowerBoundSpeeds.of(90, 35, TestGraphs.speeds(), java.util.Map.of(3, 31.5)), 5, null));
        return g;
    }

    @Test
    void landmarksSurviveTheRoundTripAndStayOutOfTheMetadata() {
        Graph g = withLandmarks();
        Path f = dir.resolve("g.rrg");
        GraphFile.write(g, f);
        Graph back = GraphFile.read(f);
        GraphFileTest.assertSameGraph(g, back);
        assertThat(back.landmarks()).isNotNull();
        assertThat(back.landmarks().nodes()).containsExactly(g.landmarks().nodes());
        assertThat(back.landmarks().distances()).isEqualTo(g.landmarks().distances());
        assertThat(back.landmarks().speeds()).isEqualTo(LowerBoundSpeeds.of(90, 35, TestGraphs.speeds(), java.util.Map.of(3, 31.5)));
        assertThat(back.metadata()).doesNotContainKey("landmarks.count");
        assertThat(GraphFile.readHeader(f).metadata()).containsEntry("landmarks.count", "5");
        // written again, the file is the same
        Path f2 = dir.resolve("g2.rrg");
        GraphFile.write(back, f2);
        assertThat(f2).hasSameBinaryContentAs(f);
    }

    @Test
    void mappedLandmarksGiveTheSameDistancesAndRoutes() {
        Graph g = withLandmarks();
        Path f = dir.resolve("g.rrg");
        GraphFile.write(g, f);
        Graph mapped = GraphFile.read(f, 0);
        assertThat(mapped.landmarks().distances().isDirect()).as("mapped, not read").isTrue();
        assertThat(mapped.landmarks().distances()).isEqualTo(g.landmarks().distances());
        FastestWeighting w = TestGraphs.fastest(mapped);
        assertThat(mapped.landmarks().admits(w)).isTrue();
        for (int s = 0; s < 20; s++) {
            int t = (s * 37 + 11) % mapped.nodeCount();
            org.robustroute.graph.routing.EdgePath p = new org.robustroute.graph.routing.Router(w,
                    org.robustroute.graph.routing.AlgorithmKind.BIALT).route(s, t);
            double ref = org.robustroute.graph.routing.ReferenceDijkstra.cost(w, s, t);
            assertThat(p == null ? Double.POSITIVE_INFINITY : p.weight()).isCloseTo(ref,
                    org.assertj.core.api.Assertions.within(1e-9));
        }
        // written again from the mapping, the file is the same
        Path f2 = dir.resolve("g2.rrg");
        GraphFile.write(mapped, f2);
        assertThat(f2).hasSameBinaryContentAs(f);
    }

    @Test
    void damagedMappedLandmarksLoadButNoSearchUsesThem() throws IOException {
        Path f = dir.resolve("g.rrg");
        GraphFile.write(withLandmarks(), f);
        byte[] bytes = Files.readAllBytes(f);
        bytes[GraphFileTest.dataOffset(bytes, "landmarkDistances") + 17] ^= 0x04;
        Files.write(f, bytes);
        Graph g = GraphFile.read(f, 0);
        FastestWeighting w = TestGraphs.fastest(g);
        assertThatThrownBy(() -> g.landmarks().admits(w)).isInstanceOf(DataException.class)
                .hasMessage("graph file " + f + ": section 'landmarkDistances' fails its checksum (file damaged);"
                        + " rebuild it with robustroute import");
        assertThatThrownBy(() -> new org.robustroute.graph.routing.Router(w,
                org.robustroute.graph.routing.AlgorithmKind.ALT).route(0, 1)).isInstanceOf(DataException.class);
    }

    @Test
    void aGraphWithoutLandmarksLoadsWithout() {
        Path f = dir.resolve("plain.rrg");
        GraphFile.write(TestGraphs.random(4, 50, 2), f);
        assertThat(GraphFile.read(f).landmarks()).isNull();
    }

    @Test
    void damagedLandmarkDistancesAreNamed() throws IOException {
        Path f = dir.resolve("g.rrg");
        GraphFile.write(withLandmarks(), f);
        byte[] bytes = Files.readAllBytes(f);
        byte[] name = "landmarkDistances".getBytes(StandardCharsets.US_ASCII);
        int at = -1;
        for (int i = 0; i + name.length < bytes.length && at < 0; i++) {
            if ((bytes[i] & 0xFF) == name.length && Arrays.equals(bytes, i + 1, i + 1 + name.length, name, 0,
                    name.length)) {
                at = i + 1 + name.length + 1 + 8;
            }
        }
        bytes[at + 17] ^= 0x04;
        Files.write(f, bytes);
        assertThatThrownBy(() -> GraphFile.read(f)).isInstanceOf(DataException.class)
                .hasMessage("graph file " + f + ": section 'landmarkDistances' fails its checksum (file damaged);"
                        + " rebuild it with robustroute import");
    }
}
