package org.robustroute.graph;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Graph files of graphs with an implicit terrain grid: round trip and refusals of damaged grid sections. */
class GraphFileGridTest {
    @TempDir
    Path dir;

    static void assertSameEverywhere(Graph a, Graph b) {
        assertThat(b.nodeCount()).isEqualTo(a.nodeCount());
        assertThat(b.edgeCount()).isEqualTo(a.edgeCount());
        assertThat(b.liveNodeCount()).isEqualTo(a.liveNodeCount());
        assertThat(b.liveEdgeCount()).isEqualTo(a.liveEdgeCount());
        assertThat(b.maxDegree()).isEqualTo(a.maxDegree());
        assertThat(b.bounds()).isEqualTo(a.bounds());
        int[] ba = new int[a.maxDegree()];
        int[] bb = new int[b.maxDegree()];
        for (int n = 0; n < a.nodeCount(); n++) {
            assertThat(b.isNode(n)).isEqualTo(a.isNode(n));
            assertThat(b.lat(n)).isEqualTo(a.lat(n));
            assertThat(b.lon(n)).isEqualTo(a.lon(n));
            assertThat(Float.floatToIntBits(b.elevation(n))).isEqualTo(Float.floatToIntBits(a.elevation(n)));
            int k = a.outEdges(n, ba);
            assertThat(b.outEdges(n, bb)).isEqualTo(k);
            assertThat(Arrays.copyOf(bb, k)).isEqualTo(Arrays.copyOf(ba, k));
            k = a.inEdges(n, ba);
            assertThat(b.inEdges(n, bb)).isEqualTo(k);
            assertThat(Arrays.copyOf(bb, k)).isEqualTo(Arrays.copyOf(ba, k));
        }
        for (int e = 0; e < a.edgeCount(); e++) {
            assertThat(b.isEdge(e)).isEqualTo(a.isEdge(e));
            if (!a.isEdge(e)) {
                continue;
            }
            assertThat(b.target(e)).isEqualTo(a.target(e));
            assertThat(b.length(e)).isEqualTo(a.length(e));
            assertThat(Float.floatToIntBits(b.grade(e))).isEqualTo(Float.floatToIntBits(a.grade(e)));
            assertThat(Float.floatToIntBits(b.crossSlope(e))).isEqualTo(Float.floatToIntBits(a.crossSlope(e)));
            assertThat(b.landClass(e)).isEqualTo(a.landClass(e));
            assertThat(b.flags(e)).isEqualTo(a.flags(e));
        }
    }

    @Test
    void roundTripKeepsTheGridItsNodesAndItsEdges() {
        for (int neighbours : new int[]{8, 16}) {
            Graph g = TestGraphs.randomGrid(3, 120, 50, 56, neighbours);
            assertThat(g.terrainCells()).isNotNull();
            assertThat(g.liveNodeCount()).isLessThan(g.nodeCount());
            Path f = dir.resolve("grid" + neighbours + ".rrg");
            GraphFile.write(g, f);
            Graph back = GraphFile.read(f);
            assertSameEverywhere(g, back);
            assertThat(GraphFile.readHeader(f).nodeCount()).isEqualTo(g.nodeCount());
        }
    }

    @Test
    void gridEdgesAreTheEdgeRecordsOfTheSameGraphMaterialised() {
        Graph g = TestGraphs.randomGrid(5, 80, 40, 40, 8);
        Graph records = GraphBuilder.from(g).build();
        assertThat(records.terrainCells()).isNull();
        assertThat(records.nodeCount()).isEqualTo(g.liveNodeCount());
        assertThat(records.edgeCount()).isEqualTo(g.liveEdgeCount());
        assertThat(records.countEdges(EdgeKind.TERRAIN)).isEqualTo(g.countEdges(EdgeKind.TERRAIN)).isPositive();
        assertThat(records.countNodes(NodeKind.TERRAIN)).isEqualTo(g.countNodes(NodeKind.TERRAIN)).isPositive();
        // every grid edge runs both ways over the same length, with opposite grades
        for (int e = 0; e < g.edgeCount(); e++) {
            if (g.isEdge(e)) {
                int r = g.reverseEdge(e);
                if (r < 0) {
                    assertThat(e).as("only one-way roads lack a reverse").isLessThan(g.explicitEdgeCount());
                    continue;
                }
                assertThat(g.source(r)).isEqualTo(g.target(e));
                assertThat(g.target(r)).isEqualTo(g.source(e));
                assertThat(g.length(r)).isEqualTo(g.length(e));
                if (e >= g.explicitEdgeCount()) {
                    assertThat(g.grade(r)).isEqualTo(-g.grade(e));
                }
            }
        }
    }

    private byte[] bytes(Graph g) throws IOException {
        Path f = dir.resolve("g.rrg");
        GraphFile.write(g, f);
        return Files.readAllBytes(f);
    }

    private Path damaged(byte[] b) throws IOException {
        Path f = dir.resolve("bad.rrg");
        Files.write(f, GraphFileFuzzTest.withValidChecksums(b, false));
        return f;
    }

    @Test
    void gridEdgeToACellThatIsNoNodeIsRefused() throws IOException {
        Graph g = TestGraphs.randomGrid(7, 60, 30, 30, 8);
        TerrainCells c = g.terrainCells();
        int cell = 0;
        while (c.isPresent(cell) || cell % c.nx() == 0) {
            cell++;
        }
        // the cell west of a hole claims an edge east into it
        int west = cell - 1;
        byte[] b = bytes(g);
        int at = GraphFileTest.dataOffset(b, "cellAccepted") + west;
        b[at] |= 1;
        Path f = damaged(b);
        assertThatThrownBy(() -> GraphFile.read(f)).isInstanceOf(DataException.class)
                .hasMessage("graph file " + f + ": section 'cellAccepted' gives cell " + west + " an edge in"
                        + " direction 0 that does not join two grid nodes (file damaged); rebuild it with"
                        + " robustroute import");
    }

    @Test
    void negativeCrossSlopeIsRefused() throws IOException {
        byte[] b = bytes(TestGraphs.randomGrid(7, 60, 30, 30, 8));
        ByteBuffer.wrap(b).order(ByteOrder.LITTLE_ENDIAN).putFloat(GraphFileTest.dataOffset(b, "cellCross") + 4 * 5, -0.25f);
        Path f = damaged(b);
        assertThatThrownBy(() -> GraphFile.read(f)).isInstanceOf(DataException.class)
                .hasMessage("graph file " + f + ": section 'cellCross' holds -0.25 at index 5, not a cross-slope"
                        + " (rise over run, 0 or more) (file damaged); rebuild it with robustroute import");
    }

    @Test
    void gridOfAnotherNeighbourCountIsRefused() throws IOException {
        byte[] b = bytes(TestGraphs.randomGrid(7, 60, 30, 30, 8));
        // header: 24 fixed bytes, 5 counts, 5 rule sizes, then columns, rows, neighbours
        ByteBuffer.wrap(b).order(ByteOrder.LITTLE_ENDIAN).putInt(24 + 40 + 8, 6);
        Path f = damaged(b);
        assertThatThrownBy(() -> GraphFile.read(f)).isInstanceOf(DataException.class)
                .hasMessage("graph file " + f + ": header gives a terrain grid of 30 x 30 cells with 6 neighbours,"
                        + " expected positive sizes and 8 or 16 (file damaged); rebuild it with robustroute import");
    }

    @Test
    void linkToACellThatIsNoNodeIsRefused() throws IOException {
        Graph g = TestGraphs.randomGrid(7, 60, 30, 30, 8);
        int hole = g.explicitNodeCount();
        while (g.isNode(hole)) {
            hole++;
        }
        byte[] b = bytes(g);
        // the first edge (a road edge) now ends in the hole
        ByteBuffer.wrap(b).order(ByteOrder.LITTLE_ENDIAN).putInt(GraphFileTest.dataOffset(b, "edgeTarget"), hole);
        Path f = damaged(b);
        assertThatThrownBy(() -> GraphFile.read(f)).isInstanceOf(DataException.class)
                .hasMessage("graph file " + f + ": edge 0 joins node " + hole + ", a grid cell that is no node"
                        + " (file damaged); rebuild it with robustroute import");
    }
}
