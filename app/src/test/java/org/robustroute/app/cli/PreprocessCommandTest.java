package org.robustroute.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.graph.EdgeKind;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphFile;
import org.robustroute.graph.NodeKind;
import org.robustroute.graph.Surface;
import org.robustroute.terrain.GeoTiffWriter;

/** {@code robustroute preprocess} end to end on a tiny OSM file and generated rasters. */
class PreprocessCommandTest {
    @TempDir
    Path dir;

    private Path osm() throws Exception {
        String xml = "<?xml version='1.0' encoding='UTF-8'?>\n<osm version='0.6'>\n"
                + "<node id='1' version='1' lat='50.0010' lon='11.5010'/>\n"
                + "<node id='2' version='1' lat='50.0010' lon='11.5050'/>\n"
                + "<node id='3' version='1' lat='50.0030' lon='11.5050'/>\n"
                + "<node id='4' version='1' lat='50.0020' lon='11.5020'/>\n"
                + "<node id='5' version='1' lat='50.0020' lon='11.5024'/>\n"
                + "<node id='6' version='1' lat='50.0024' lon='11.5024'/>\n"
                + "<node id='7' version='1' lat='50.0024' lon='11.5020'/>\n"
                + "<way id='10' version='1'><nd ref='1'/><nd ref='2'/><nd ref='3'/>"
                + "<tag k='highway' v='residential'/></way>\n"
                + "<way id='11' version='1'><nd ref='4'/><nd ref='5'/><nd ref='6'/><nd ref='7'/><nd ref='4'/>"
                + "<tag k='building' v='yes'/></way>\n"
                + "</osm>\n";
        Path f = dir.resolve("tiny.osm");
        Files.writeString(f, xml);
        return f;
    }

    private Path dem() {
        int w = 60;
        int h = 50;
        double[] v = new double[w * h];
        for (int i = 0; i < v.length; i++) {
            v[i] = 300 + (i % w);
        }
        Path f = dir.resolve("dem.tif");
        new GeoTiffWriter(w, h, GeoTiffWriter.SampleType.INT16).georeference(4326, 11.499, 50.004, 0.0001)
                .nodata(-32768).write(f, v);
        return f;
    }

    private Path classes() {
        int w = 60;
        int h = 50;
        double[] v = new double[w * h];
        java.util.Arrays.fill(v, 2);
        Path f = dir.resolve("classes.tif");
        new GeoTiffWriter(w, h, GeoTiffWriter.SampleType.UINT8).georeference(4326, 11.499, 50.004, 0.0001)
                .write(f, v);
        return f;
    }


    static CliRun.Run run(String... args) {
        return CliRun.run(args);
    }

    @Test
    void theImportReadsTheSurfaceMappingOfTheConfigFolder() throws Exception {
        // way 10 paved with cobblestone: asphalt in the packaged roads.yaml, gravel in the user's
        Path osm = dir.resolve("cobbled.osm");
        Files.writeString(osm, Files.readString(osm()).replace("<tag k='highway' v='residential'/>",
                "<tag k='highway' v='residential'/><tag k='surface' v='cobblestone'/>"));
        Path config = dir.resolve("my-config");
        Files.createDirectories(config);
        String roads = Files.readString(Path.of(System.getProperty("robustroute.root", ".."), "config", "roads.yaml"));
        Files.writeString(config.resolve("roads.yaml"), roads.replace(" sett, cobblestone,", " sett,")
                .replace("gravel:   [gravel,", "gravel:   [cobblestone, gravel,"));
        Path out = dir.resolve("cobbled.rrg");
        CliRun.Run r = run("preprocess", "--osm", osm.toString(), "--dem", dem().toString(), "--classes",
                classes().toString(), "--spacing", "25", "--bbox", "11.5000,50.0000,11.5060,50.0035", "--out",
                out.toString(), "--config", config.toString());
        assertThat(r.exit()).as(r.err()).isZero();
        Graph g = GraphFile.read(out);
        int roadEdges = 0;
        for (int e = 0; e < g.edgeCount(); e++) {
            if (g.isEdge(e) && g.edgeKind(e) == EdgeKind.ROAD) {
                assertThat(g.surface(e)).as("road edge %d", e).isEqualTo(Surface.GRAVEL);
                roadEdges++;
            }
        }
        assertThat(roadEdges).isPositive();
    }

    @Test
    void preprocessWritesAMergedGraphWithTerrainAndLinks() throws Exception {
        Path out = dir.resolve("merged.rrg");
        CliRun.Run r = run("preprocess", "--osm", osm().toString(), "--dem", dem().toString(), "--classes",
                classes().toString(), "--spacing", "25", "--bbox", "11.5000,50.0000,11.5060,50.0035", "--out",
                out.toString());
        assertThat(r.exit()).as(r.err()).isZero();
        assertThat(r.out()).contains("terrain nodes").contains("link edges").contains("wrote " + out);
        assertThat(r.err()).contains("terrain rows");
        Graph g = GraphFile.read(out);
        assertThat(g.countNodes(NodeKind.TERRAIN)).isGreaterThan(200);
        assertThat(g.countEdges(EdgeKind.LINK)).isPositive();
        assertThat(g.countEdges(EdgeKind.TERRAIN)).isPositive();
        assertThat(g.metadata()).containsEntry("terrain.spacing_m", "25");
    }

    @Test
    void classesFromOsmKeepTerrainOutOfTheBuilding() throws Exception {
        Path out = dir.resolve("derived.rrg");
        CliRun.Run r = run("preprocess", "--osm", osm().toString(), "--dem", dem().toString(), "--classes-from-osm",
                "--class-pixel", "4", "--spacing", "10", "--bbox", "11.5000,50.0000,11.5060,50.0035", "--out",
                out.toString());
        assertThat(r.exit()).as(r.err()).isZero();
        assertThat(r.out()).contains("impassable class 6");
        Graph g = GraphFile.read(out);
        for (int n = 0; n < g.nodeCount(); n++) {
            if (!g.isNode(n)) {
                continue;
            }
            boolean inBuilding = g.lat(n) > 50.00203 && g.lat(n) < 50.00237 && g.lon(n) > 11.50203
                    && g.lon(n) < 11.50237;
            assertThat(inBuilding && g.nodeKind(n) == NodeKind.TERRAIN).as("terrain node in the building").isFalse();
        }
        assertThat(g.metadata().get("terrain.classes.files")).isEqualTo("classes derived from tiny.osm");
    }

    @Test
    void derivedClassesCanBeWrittenAsAGeoTiffThatTheGraphNames() throws Exception {
        Path out = dir.resolve("written.rrg");
        Path tif = dir.resolve("tiny-classes.tif");
        CliRun.Run r = run("preprocess", "--osm", osm().toString(), "--classes-from-osm", "--write-classes", tif.toString(),
                "--class-pixel", "4", "--spacing", "10", "--bbox", "11.5000,50.0000,11.5060,50.0035", "--out",
                out.toString());
        assertThat(r.exit()).as(r.err()).isZero();
        assertThat(r.out()).contains("wrote " + tif);
        Graph g = GraphFile.read(out);
        assertThat(g.metadata()).containsEntry("terrain.classes.files", "tiny-classes.tif");
        assertThat(g.metadata().get("terrain.classes.sha256")).hasSize(64);
        CliRun.Run bad = run("preprocess", "--osm", osm().toString(), "--classes", classes().toString(), "--write-classes",
                tif.toString(), "--out", out.toString());
        assertThat(bad.exit()).isEqualTo(2);
        assertThat(bad.err()).contains("--write-classes needs --classes-from-osm");
    }

    @Test
    void missingClassesAndBadRastersGiveOneLineErrors() throws Exception {
        Path out = dir.resolve("x.rrg");
        CliRun.Run none = run("preprocess", "--osm", osm().toString(), "--out", out.toString());
        assertThat(none.exit()).isEqualTo(2);
        assertThat(none.err()).contains("error: give land classes: --classes FILE... or --classes-from-osm")
                .doesNotContain("Exception");
        Path plain = dir.resolve("plain.tif");
        new GeoTiffWriter(10, 10, GeoTiffWriter.SampleType.FLOAT32).withoutGeoreference()
                .write(plain, new double[100]);
        CliRun.Run bad = run("preprocess", "--osm", osm().toString(), "--dem", plain.toString(), "--classes",
                classes().toString(), "--out", out.toString());
        assertThat(bad.exit()).isEqualTo(2);
        assertThat(bad.err()).contains("error: " + plain + " has no georeferencing").doesNotContain("\tat ");
        assertThat(Files.exists(out)).isFalse();
    }
}
