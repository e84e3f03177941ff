package org.robustroute.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.FileTime;
import java.util.ArrayList;
import java.util.List;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.app.gui.MainFrame;

/**
 * {@code robustroute demo} on the North Bayreuth data, as a new user runs it, then again with {@code --gui}: the
 * second run reuses the cached graph and opens the window with the same configuration. To stay fast the
 * configuration coarsens the terrain grid to 100 m and the roadblocks to one every 500 m, and makes the truck
 * 15900 kg, so that the window shows it read the same directory.
 */
class DemoCommandTest {
    static final Path ROOT = Path.of(System.getProperty("robustroute.root", "."));
    static final Path DATA = ROOT.resolve("../shared/data").normalize();
    static final ObjectMapper JSON = new ObjectMapper();

    @Test
    void demoWritesEveryFileThenReusesItsGraphAndOpensTheWindowWithTheSameConfig(@TempDir Path tmp)
            throws Exception {
        Path config = SharedOptionsTest.truckConfig(tmp.resolve("config"), 15900);
        Files.writeString(config.resolve("terrain.yaml"), Files.readString(ROOT.resolve("config/terrain.yaml"))
                .replace("spacing_m: 20\n", "spacing_m: 100\n"));
        Files.writeString(config.resolve("simulation.yaml"), Files.readString(ROOT.resolve("config/simulation.yaml"))
                .replace("spacing_m: 50 ", "spacing_m: 500"));
        Path out = tmp.resolve("out");
        String[] args = {"demo", "--data", DATA.toString(), "--out", out.toString(), "--config", config.toString()};

        CliRun.Run first = CliRun.run(args);
        assertThat(first.exit()).as(first.err()).isZero();
        Path graph = out.resolve("north-bayreuth.rrg");
        assertThat(first.err()).doesNotContain("reusing");
        assertThat(first.out()).contains("graph " + graph + ":").contains("terrain.spacing_m = 100")
                .contains("=== radar-truck, weather dry-summer").contains("=== radar-truck, weather after-rain")
                .contains("crosses the river on: ").contains("a 30 m block every 500 m")
                .contains("=== time against robustness (radar-truck, dry-summer)");
        for (String weather : List.of("dry-summer", "after-rain")) {
            Path dir = out.resolve(weather);
            JsonNode routes = JSON.readTree(dir.resolve("routes.geojson").toFile());
            List<String> labels = new ArrayList<>();
            routes.get("features").forEach(f -> labels.add(f.get("properties").get("label").asText()));
            assertThat(labels).as(weather).startsWith("fastest").hasSizeBetween(2, 3);
            JsonNode report = JSON.readTree(dir.resolve("report.json").toFile());
            assertThat(report.get("routes")).hasSize(labels.size());
            assertThat(report.get("weather").asText()).isEqualTo(weather);
            assertThat(Files.readString(dir.resolve("routes.gpx"))).contains("<trkpt");
            assertThat(JSON.readTree(dir.resolve("penalties.geojson").toFile()).get("features").size())
                    .isGreaterThan(labels.size());
            BufferedImage png = ImageIO.read(dir.resolve("histogram.png").toFile());
            assertThat(png.getWidth()).isEqualTo(900);
        }

        FileTime built = FileTime.fromMillis(946_684_800_000L);       // 2000-01-01: any rewrite would change it
        Files.setLastModifiedTime(graph, built);
        long bytes = Files.size(graph);
        String[] withGui = java.util.Arrays.copyOf(args, args.length + 1);
        withGui[args.length] = "--gui";
        OpenedWindow w = OpenedWindow.start(withGui);
        MainFrame frame = w.awaitWindow(300);
        assertThat(frame.conditions().vehicle().massKg()).isEqualTo(15900);
        // the window lists the demo's routes: Generate ran between the demo's start and destination
        java.util.List<org.robustroute.app.gui.PlannedRoute> listed = java.util.List.of();
        for (long end = System.nanoTime() + 300_000_000_000L; listed.isEmpty() && System.nanoTime() < end; ) {
            Thread.sleep(200);
            java.util.concurrent.atomic.AtomicReference<java.util.List<org.robustroute.app.gui.PlannedRoute>> r =
                    new java.util.concurrent.atomic.AtomicReference<>();
            javax.swing.SwingUtilities.invokeAndWait(() -> r.set(frame.model().routes()));
            listed = r.get();
        }
        assertThat(listed).as("routes listed in the demo's window").isNotEmpty();
        assertThat(listed.get(0).checkpoints().get(0)).isEqualTo(
                org.robustroute.app.gui.map.LatLon.parse(DemoCommand.START));
        assertThat(listed.get(0).checkpoints().get(listed.get(0).checkpoints().size() - 1)).isEqualTo(
                org.robustroute.app.gui.map.LatLon.parse(DemoCommand.DESTINATION));
        CliRun.Run second = w.close(frame, 60);
        assertThat(second.exit()).as(second.err()).isZero();
        assertThat(second.err())
                .contains("reusing " + graph + " (built from the same data, spacing and grade window)");
        assertThat(Files.getLastModifiedTime(graph)).isEqualTo(built);
        assertThat(Files.size(graph)).isEqualTo(bytes);
        // the same graph gives the same routes, robustness and roadblocks
        assertThat(second.out().substring(second.out().indexOf("\n==="))).isEqualTo(
                first.out().substring(first.out().indexOf("\n===")));
    }
}
