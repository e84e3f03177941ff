package org.robustroute.graph.osm;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Progress;
import org.robustroute.graph.RoadSpeeds;
import org.robustroute.graph.util.Checksums;

class OsmImporterTest {
    static final RoadSpeeds SPEEDS = RoadConfig.load();

    @TempDir
    Path dir;

    static Path fixture(String name) {
        return Path.of(System.getProperty("robustroute.root"), "testdata", "osm", name);
    }

    static Path realData(String name) {
        Path p = Path.of(System.getProperty("robustroute.root"), "..", "shared", "data", name).normalize();
        assertThat(p).as("real data file (see PROVENANCE.md)").exists();
        return p;
    }

    @Test
    void keepsTheLargestStronglyConnectedComponentAndReportsWhatWasDropped() {
        ImportResult r = OsmImporter.importFile(fixture("islands.osm"), SPEEDS, Progress.NONE);
        Graph g = r.graph();
        // nodes 1, 3, 4 (junctions), 21 (middle of the loop); 2, 20, 22 stay geometry; 5, 10, 11 dropped
        assertThat(g.nodeCount()).isEqualTo(4);
        // 800, 801, 802 and the two halves of 805, each both ways
        assertThat(g.edgeCount()).isEqualTo(10);
        assertThat(r.report().droppedNodes()).isEqualTo(3);
        assertThat(r.report().droppedEdges()).as("3->5 and the island's two edges").isEqualTo(3);
        assertThat(r.report().roadWaysKept()).isEqualTo(6);
        assertThat(r.report().waysRead()).isEqualTo(6);
        for (int e = 0; e < g.edgeCount(); e++) {
            assertThat(g.source(e)).as("no self-loop").isNotEqualTo(g.target(e));
            assertThat(g.osmWayId(e)).isIn(800L, 801L, 802L, 805L);
        }
    }

    @Test
    void summaryListsCountsDropsAndWarnings() {
        ImportResult r = OsmImporter.importFile(fixture("missing-node.osm"), SPEEDS, Progress.NONE);
        String s = r.report().summary();
        assertThat(s).contains("Imported missing-node.osm (OSM XML) in ")
                .contains("ways read 2, road ways kept 1")
                .contains("graph: 2 nodes, 2 directed edges")
                .contains("dropped outside the largest strongly connected component: 2 nodes, 2 edges")
                .contains("warnings: 4")
                .contains("way 600 refers to node 99, which is not in the file");
        assertThat(r.report().warningCount()).isEqualTo(4);
        assertThat(r.graph().metadata()).containsEntry("import.warnings", "4");
    }

    @Test
    void progressGoesThroughTheStagesInOrder() {
        Set<String> stages = Collections.synchronizedSet(new LinkedHashSet<>());
        Progress p = (stage, done, total) -> stages.add(stage);
        OsmImporter.importFile(fixture("junction-split.osm"), SPEEDS, p);
        assertThat(new ArrayList<>(stages)).containsExactly("reading OSM ways", "reading OSM nodes",
                "building edges", "building graph", "connectivity");
    }

    @Test
    void cancellingStopsTheImportOfTheRealExtract() {
        List<String> seen = Collections.synchronizedList(new ArrayList<>());
        Progress p = new Progress() {
            @Override
            public void update(String stage, long done, long total) {
                seen.add(stage + " " + done + " " + total);
            }

            @Override
            public boolean isCancelled() {
                return seen.size() > 2;
            }
        };
        assertThatThrownBy(() -> OsmImporter.importFile(realData("north-bayreuth.osm.pbf"), SPEEDS, p))
                .isInstanceOf(Progress.CancelledException.class);
        assertThat(seen).first().isEqualTo("reading OSM ways 0 -1");
        assertThatThrownBy(() -> OsmImporter.importFile(realData("north-bayreuth.osm.gz"), SPEEDS, p))
                .isInstanceOf(Progress.CancelledException.class);
    }

    @Test
    void secondPassReportsItsTotalFromTheFirst() {
        List<long[]> nodesPass = Collections.synchronizedList(new ArrayList<>());
        Progress p = (stage, done, total) -> {
            if (stage.equals("reading OSM nodes")) {
                nodesPass.add(new long[] {done, total});
            }
        };
        OsmImporter.importFile(realData("north-bayreuth.osm.pbf"), SPEEDS, p);
        // 58 631 nodes + 7 801 ways + 179 relations (PROVENANCE.md), and the header bounds
        long entities = 58_631 + 7_801 + 179 + 1;
        assertThat(nodesPass).hasSizeGreaterThan(2).allSatisfy(u -> assertThat(u[1]).isEqualTo(entities));
        assertThat(nodesPass.get(nodesPass.size() - 1)[0]).isEqualTo(entities);
    }

    @Test
    void formatComesFromTheContentNotTheName() throws IOException {
        Path gzNamedOsm = Files.copy(fixture("junction-split.osm.bz2"), dir.resolve("renamed.osm"));
        ImportResult r = OsmImporter.importFile(gzNamedOsm, SPEEDS, Progress.NONE);
        assertThat(r.report().format()).isEqualTo(OsmFormat.XML_BZIP2);
        GraphAssertions.assertSameGraph(r.graph(),
                OsmImporter.importFile(fixture("junction-split.osm"), SPEEDS, Progress.NONE).graph());
    }

    @Test
    void pbfIsRecognisedWithoutItsExtension() throws IOException {
        Path p = Files.copy(realData("north-bayreuth.osm.pbf"), dir.resolve("extract.dat"));
        assertThat(OsmFormat.detect(p)).isEqualTo(OsmFormat.PBF);
        assertThat(OsmFormat.detect(realData("north-bayreuth.osm.gz"))).isEqualTo(OsmFormat.XML_GZIP);
        assertThat(OsmFormat.detect(fixture("junction-split.osm"))).isEqualTo(OsmFormat.XML);
    }

    @Test
    void metadataRecordsSourceChecksumAndReader() throws IOException {
        ImportResult r = OsmImporter.importFile(fixture("junction-split.osm"), SPEEDS, Progress.NONE);
        assertThat(r.graph().metadata())
                .containsEntry("source.osm", "junction-split.osm")
                .containsEntry("source.osm.sha256", Checksums.sha256(fixture("junction-split.osm"), "OSM file"))
                .containsEntry("import.ways.read", "2")
                .containsEntry("import.ways.kept", "2")
                .containsKey("import.seconds");
        assertThat(r.graph().metadata().get("reader")).isEqualTo("robustroute-osm 3, osmosis 0.49.2, OSM XML");
        assertThat(Checksums.sha256(fixture("junction-split.osm"), "OSM file")).hasSize(64).matches("[0-9a-f]+");
    }

    @Test
    void configSourceOverloadTakesSpeedsAndSurfacesFromThatDirectory() throws IOException {
        Files.writeString(dir.resolve("roads.yaml"), "highways:\n  primary: { speed_kmh: 50 }\n"
                + "  track: { speed_kmh: 10, default_surface: gravel }\n"
                + "osm_surfaces:\n  offroad: [asphalt]\n");
        Graph g = OsmImporter.importFile(fixture("attributes.osm"), new org.robustroute.graph.ConfigSource(dir),
                Progress.NONE).graph();
        Set<Long> ways = new java.util.TreeSet<>();
        for (int e = 0; e < g.edgeCount(); e++) {
            ways.add(g.osmWayId(e));
            if (g.osmWayId(e) == 700) {
                assertThat(g.surface(e)).as("asphalt mapped to offroad")
                        .isEqualTo(org.robustroute.graph.Surface.OFFROAD);
            }
            if (g.osmWayId(e) == 703) {
                assertThat(g.surface(e)).as("track default").isEqualTo(org.robustroute.graph.Surface.GRAVEL);
            }
        }
        assertThat(ways).as("only primary and track are drivable here").containsExactly(700L, 701L, 702L, 703L);
    }
}
