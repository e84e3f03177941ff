package org.robustroute.terrain;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.graph.BBox;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.graph.LasClass;
import org.robustroute.graph.Progress;

/** Land classes derived from OSM features. */
class OsmLandcoverTest {
    static final BBox NB = new BBox(11.4807, 49.9721, 11.6053, 50.0470);

    @TempDir
    Path dir;

    static String osm(String body) {
        return "<?xml version='1.0' encoding='UTF-8'?>\n<osm version='0.6'>\n" + body + "</osm>\n";
    }

    static String node(long id, double lat, double lon) {
        return "<node id='" + id + "' version='1' lat='" + lat + "' lon='" + lon + "'/>\n";
    }

    @Test
    void laterStepsOverwriteEarlierOnesAndHolesStayOpen() throws Exception {
        // a forest square 11.500..11.504 x 50.000..50.004 with a hole (multipolygon inner) 11.5015..11.5025, and a
        // building square inside the forest, and a river line across it
        StringBuilder b = new StringBuilder();
        b.append(node(1, 50.000, 11.500)).append(node(2, 50.000, 11.504)).append(node(3, 50.004, 11.504))
                .append(node(4, 50.004, 11.500));
        b.append(node(5, 50.0015, 11.5015)).append(node(6, 50.0015, 11.5025)).append(node(7, 50.0025, 11.5025))
                .append(node(8, 50.0025, 11.5015));
        b.append(node(9, 50.0032, 11.5005)).append(node(10, 50.0032, 11.5010)).append(node(11, 50.0036, 11.5010))
                .append(node(12, 50.0036, 11.5005));
        b.append(node(13, 50.0005, 11.4995)).append(node(14, 50.0005, 11.5045));
        b.append("<way id='100' version='1'><nd ref='1'/><nd ref='2'/><nd ref='3'/><nd ref='4'/><nd ref='1'/></way>\n");
        b.append("<way id='101' version='1'><nd ref='5'/><nd ref='6'/><nd ref='7'/><nd ref='8'/><nd ref='5'/></way>\n");
        b.append("<way id='102' version='1'><nd ref='9'/><nd ref='10'/><nd ref='11'/><nd ref='12'/><nd ref='9'/>"
                + "<tag k='building' v='yes'/></way>\n");
        b.append("<way id='103' version='1'><nd ref='13'/><nd ref='14'/><tag k='waterway' v='river'/></way>\n");
        b.append("<relation id='200' version='1'><member type='way' ref='100' role='outer'/>"
                + "<member type='way' ref='101' role='inner'/><tag k='type' v='multipolygon'/>"
                + "<tag k='landuse' v='forest'/></relation>\n");
        Path f = dir.resolve("forest.osm");
        Files.writeString(f, osm(b.toString()));
        OsmLandcover lc = OsmLandcover.load(ConfigSource.defaults());
        try (ClassSource c = lc.derive(f, new BBox(11.499, 49.999, 11.505, 50.005), 5, Progress.NONE)) {
            assertThat(c.classAt(11.5005, 50.0015)).as("forest").isEqualTo(LasClass.HIGH_VEGETATION);
            assertThat(c.classAt(11.5020, 50.0020)).as("hole in the forest").isEqualTo(LasClass.GROUND);
            assertThat(c.classAt(11.49950, 50.0020)).as("outside").isEqualTo(LasClass.GROUND);
            assertThat(c.classAt(11.50075, 50.0034)).as("building").isEqualTo(LasClass.BUILDING);
            assertThat(c.classAt(11.5030, 50.0005)).as("river").isEqualTo(LasClass.WATER);
            assertThat(c.classAt(11.5030, 50.0010)).as("beside the river").isEqualTo(LasClass.HIGH_VEGETATION);
        }
    }

    @Test
    void derivedClassesWrittenToGeoTiffReadBackTheSame() throws Exception {
        OsmLandcover lc = OsmLandcover.load(ConfigSource.defaults());
        BBox box = new BBox(11.52, 50.00, 11.54, 50.015);
        Path tif = dir.resolve("derived.tif");
        try (ClassSource mem = lc.derive(TestData.shared("north-bayreuth.osm.pbf"), box, 15, Progress.NONE);
             ClassSource file = lc.deriveAndWrite(TestData.shared("north-bayreuth.osm.pbf"), box, 15, tif,
                     Progress.NONE)) {
            assertThat(file.files()).containsExactly(tif);
            java.awt.image.Raster jdk = RastersTest.readWithImageIo(tif);
            GridRaster m = mem.rasters.get(0);
            assertThat(jdk.getWidth()).isEqualTo(m.width);
            for (int r = 0; r < m.height; r++) {
                for (int c = 0; c < m.width; c++) {
                    assertThat(jdk.getSample(c, r, 0)).isEqualTo((int) m.value(c, r));
                }
            }
            for (double lat = box.minLat() + 0.0001; lat < box.maxLat(); lat += 0.0007) {
                for (double lon = box.minLon() + 0.0001; lon < box.maxLon(); lon += 0.0009) {
                    assertThat(file.classAt(lon, lat)).isEqualTo(mem.classAt(lon, lat));
                }
            }
        }
    }

    @Test
    void derivedNorthBayreuthClassesAgreeWithTheShippedRaster() {
        OsmLandcover lc = OsmLandcover.load(ConfigSource.defaults());
        try (ClassSource mine = lc.derive(TestData.shared("north-bayreuth.osm.pbf"), NB, 20, Progress.NONE);
             ClassSource shipped = Rasters.openClasses(TestData.shared("north-bayreuth_landclass_las.tif"))) {
            long same = 0;
            long total = 0;
            long shippedBuilding = 0;
            long bothBuilding = 0;
            for (double lat = NB.minLat() + 0.0001; lat < NB.maxLat(); lat += 0.0003) {
                for (double lon = NB.minLon() + 0.0001; lon < NB.maxLon(); lon += 0.0004) {
                    int a = mine.classAt(lon, lat);
                    int b = shipped.classAt(lon, lat);
                    total++;
                    same += a == b ? 1 : 0;
                    if (b == LasClass.BUILDING) {
                        shippedBuilding++;
                        bothBuilding += a == LasClass.BUILDING ? 1 : 0;
                    }
                }
            }
            // measured 0.915 and 0.687 (the shipped raster burns buildings all-touched on 20 x 31 m pixels)
            assertThat((double) same / total).isGreaterThan(0.85);
            assertThat((double) bothBuilding / shippedBuilding).isGreaterThan(0.6);
        }
    }

    @Test
    void badConfigIsRefusedNamingTheField() throws Exception {
        Files.writeString(dir.resolve("landcover.yaml"), "pixel_m: 10\nbase_class: 2\nsteps:\n"
                + "  - class: 3\n    geometry: polygon\n    tags: {landuse: [meadow]}\n");
        assertThatThrownBy(() -> OsmLandcover.load(new ConfigSource(dir))).isInstanceOf(DataException.class)
                .hasMessageContaining("landcover.yaml").hasMessageContaining(": field 'steps[0].geometry' is"
                        + " 'polygon'; allowed values: area, line");
    }
}
