package org.robustroute.app.export;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Files;
import java.util.List;
import java.util.stream.Stream;
import javax.xml.parsers.DocumentBuilderFactory;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.graph.DataException;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.routing.EdgePath;
import org.w3c.dom.Document;
import org.w3c.dom.Element;
import org.w3c.dom.NodeList;

class GpxWriterTest {
    private static final String NS = "http://www.topografix.com/GPX/1/1";

    @TempDir
    java.nio.file.Path dir;

    private static Document parse(java.nio.file.Path file) throws Exception {
        DocumentBuilderFactory f = DocumentBuilderFactory.newInstance();
        f.setNamespaceAware(true);
        return f.newDocumentBuilder().parse(file.toFile());
    }

    @Test
    void routesBecomeGpx11TracksWithEscapedNamesAndElevationWhereKnown() throws Exception {
        Graph g = ExportFixtures.graph();
        Weighting w = ExportFixtures.tenMetresPerSecondNoTerrain(g);
        int e01 = g.findEdge(0, 1);
        int e12 = g.findEdge(1, 2);
        int e23 = g.findEdge(2, 3);
        EdgePath first = EdgePath.of(w, List.of(new EdgePath.Segment(e01, 0.25, 1), new EdgePath.Segment(e12, 0, 1)), 0);
        EdgePath toTerrain = EdgePath.ofEdges(w, new int[]{e12, e23}, 0);
        java.nio.file.Path out = dir.resolve("routes.gpx");
        GpxWriter.write(List.of(ExportRoute.of(first, ExportFixtures.TRICKY_NAME), ExportRoute.of(toTerrain, null)),
                "North <Bayreuth> & more", out);

        Document doc = parse(out);
        Element gpx = doc.getDocumentElement();
        assertThat(gpx.getNamespaceURI()).isEqualTo(NS);
        assertThat(gpx.getLocalName()).isEqualTo("gpx");
        assertThat(gpx.getAttribute("version")).isEqualTo("1.1");
        assertThat(gpx.getAttribute("creator")).isEqualTo("RobustRoute");
        Element meta = (Element) gpx.getElementsByTagNameNS(NS, "metadata").item(0);
        assertThat(meta.getElementsByTagNameNS(NS, "name").item(0).getTextContent())
                .isEqualTo("North <Bayreuth> & more");
        NodeList tracks = gpx.getElementsByTagNameNS(NS, "trk");
        assertThat(tracks.getLength()).isEqualTo(2);

        Element t0 = (Element) tracks.item(0);
        // the control character cannot be held by XML and is dropped; everything else survives escaping
        assertThat(t0.getElementsByTagNameNS(NS, "name").item(0).getTextContent())
                .isEqualTo(ExportFixtures.TRICKY_NAME.replace("\u0001", ""));
        NodeList pts = t0.getElementsByTagNameNS(NS, "trkpt");
        double[][] line = first.polyline();
        assertThat(pts.getLength()).isEqualTo(line[0].length);
        for (int i = 0; i < pts.getLength(); i++) {
            Element p = (Element) pts.item(i);
            assertThat(Double.parseDouble(p.getAttribute("lat"))).isCloseTo(line[0][i], within(1e-7));
            assertThat(Double.parseDouble(p.getAttribute("lon"))).isCloseTo(line[1][i], within(1e-7));
            assertThat(p.getElementsByTagNameNS(NS, "ele").getLength()).as("nodes 0, 1, 2 have elevations")
                    .isEqualTo(1);
        }
        Element last = (Element) pts.item(pts.getLength() - 1);
        assertThat(Double.parseDouble(last.getElementsByTagNameNS(NS, "ele").item(0).getTextContent()))
                .isEqualTo(360.0);

        Element t1 = (Element) tracks.item(1);
        assertThat(t1.getElementsByTagNameNS(NS, "name").getLength()).isZero();
        NodeList pts1 = t1.getElementsByTagNameNS(NS, "trkpt");
        assertThat(pts1.getLength()).isEqualTo(3);
        assertThat(((Element) pts1.item(1)).getElementsByTagNameNS(NS, "ele").getLength()).isEqualTo(1);
        assertThat(((Element) pts1.item(2)).getElementsByTagNameNS(NS, "ele").getLength())
                .as("terrain node 3 has no elevation").isZero();
        assertThat(t1.getElementsByTagNameNS(NS, "desc").item(0).getTextContent()).endsWith(" km");
    }

    @Test
    void writingIntoMissingDirectoryFailsClearlyAndLeavesNothing() throws Exception {
        Graph g = ExportFixtures.graph();
        EdgePath p = EdgePath.ofEdges(ExportFixtures.tenMetresPerSecondNoTerrain(g), new int[]{g.findEdge(0, 1)}, 0);
        java.nio.file.Path out = dir.resolve("nope/r.gpx");
        assertThatThrownBy(() -> GpxWriter.write(List.of(ExportRoute.of(p, "a")), null, out))
                .isInstanceOf(DataException.class)
                .hasMessage("GPX file " + out + ": cannot write it, directory " + dir.resolve("nope")
                        + " does not exist; create it first or choose another output path");
        try (Stream<java.nio.file.Path> s = Files.list(dir)) {
            assertThat(s).isEmpty();
        }
    }

    @Test
    void xmlSafeDropsOnlyCharactersXmlCannotHold() {
        assertThat(GpxWriter.xmlSafe("a\u0000b\tc\u001Fd\uD834\uDD1Ee\uD800")).isEqualTo("ab\tcd\uD834\uDD1Ee");
    }
}
