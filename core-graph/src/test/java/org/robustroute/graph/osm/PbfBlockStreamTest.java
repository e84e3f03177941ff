package org.robustroute.graph.osm;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import crosby.binary.Osmformat;
import crosby.binary.file.BlockInputStream;
import crosby.binary.file.BlockReaderAdapter;
import crosby.binary.file.FileBlock;
import crosby.binary.file.FileBlockPosition;
import java.io.BufferedInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.graph.DataException;
import org.robustroute.graph.Progress;

/** The PBF blocks decoded on a thread pool: same entities, damage refused naming the block, cancellation. */
class PbfBlockStreamTest {
    @TempDir
    Path dir;

    static Path northBayreuth() {
        return OsmImporterMalformedInputTest.realData("north-bayreuth.osm.pbf");
    }

    /** @return the decompressed blocks of the file, in order */
    static List<FileBlock> blocks(Path pbf) throws IOException {
        List<FileBlock> out = new ArrayList<>();
        try (InputStream in = new BufferedInputStream(Files.newInputStream(pbf))) {
            new BlockInputStream(in, new BlockReaderAdapter() {
                @Override
                public boolean skipBlock(FileBlockPosition block) {
                    return false;
                }

                @Override
                public void handleBlock(FileBlock block) {
                    out.add(block);
                }

                @Override
                public void complete() {
                }
            }).process();
        }
        return out;
    }

    @Test
    void denseOnlyCountsTheNodesOfNodeBlocksAndDeclinesTheOthers() throws IOException {
        int nodeBlocks = 0;
        int otherBlocks = 0;
        for (FileBlock b : blocks(northBayreuth())) {
            if (!b.getType().equals("OSMData")) {
                continue;
            }
            Osmformat.PrimitiveBlock pb = Osmformat.PrimitiveBlock.parseFrom(b.getData());
            long dense = 0;
            boolean other = false;
            for (Osmformat.PrimitiveGroup g : pb.getPrimitivegroupList()) {
                dense += g.getDense().getIdCount();
                other |= g.getWaysCount() + g.getRelationsCount() + g.getNodesCount() + g.getChangesetsCount() > 0;
            }
            if (other) {
                assertThat(DenseOnly.nodes(b.getData())).isEqualTo(-1);
                otherBlocks++;
            } else {
                assertThat(DenseOnly.nodes(b.getData())).isEqualTo(dense).isPositive();
                nodeBlocks++;
            }
        }
        // 58 631 nodes in blocks of 8 000, one block of ways and one of relations
        assertThat(nodeBlocks).isEqualTo(8);
        assertThat(otherBlocks).isEqualTo(2);
    }

    @Test
    void nodePassCountsEveryNodeOfTheFileThoughItBuildsOnlyTheWantedOnes() {
        OsmRoadReader r = new OsmRoadReader(RoadConfig.load(), new ImportWarnings(), Progress.NONE);
        r.read(northBayreuth());
        // PROVENANCE.md: 58 631 nodes, 7 801 ways
        assertThat(r.nodesRead()).isEqualTo(58_631);
        assertThat(r.waysRead()).isEqualTo(7_801);
    }

    @Test
    @Timeout(value = 30, unit = TimeUnit.SECONDS)
    void damagedDataBlockIsRefusedInOneLineNamingTheBlockAndItsOffset() throws IOException {
        byte[] pbf = Files.readAllBytes(northBayreuth());
        long[] starts = PbfStructure.check(northBayreuth());
        // block 9 holds the ways; damage the middle of its zlib data (the frame stays intact)
        int mid = (int) ((starts[9] + starts[10]) / 2);
        for (int i = mid; i < mid + 64; i++) {
            pbf[i] ^= 0x5A;
        }
        Path p = Files.write(dir.resolve("damaged.osm.pbf"), pbf);
        assertThatThrownBy(() -> OsmImporter.importFile(p, RoadConfig.load(), Progress.NONE))
                .isInstanceOf(DataException.class)
                .hasMessageContaining("OSM file " + p)
                .hasMessageContaining("PBF block 9 at byte " + starts[9])
                .hasMessageContaining("download or export it again")
                .satisfies(e -> assertThat(e.getMessage()).doesNotContain("\n"));
    }

    @Test
    @Timeout(value = 30, unit = TimeUnit.SECONDS)
    void cancellingInTheNodePassStopsTheImport() {
        List<String> stages = new ArrayList<>();
        Progress p = new Progress() {
            @Override
            public synchronized void update(String stage, long done, long total) {
                stages.add(stage);
            }

            @Override
            public synchronized boolean isCancelled() {
                return stages.contains("reading OSM nodes");
            }
        };
        assertThatThrownBy(() -> OsmImporter.importFile(northBayreuth(), RoadConfig.load(), p))
                .isInstanceOf(Progress.CancelledException.class);
        assertThat(stages).contains("reading OSM ways").doesNotContain("building edges");
    }

    @Test
    void repeatedImportsGiveTheSameGraph() {
        ImportResult a = OsmImporter.importFile(northBayreuth(), RoadConfig.load(), Progress.NONE);
        ImportResult b = OsmImporter.importFile(northBayreuth(), RoadConfig.load(), Progress.NONE);
        GraphAssertions.assertSameGraph(a.graph(), b.graph());
    }
}
