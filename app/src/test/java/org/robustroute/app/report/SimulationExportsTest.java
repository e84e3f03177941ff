package org.robustroute.app.report;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.awt.Color;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.app.NeudrossenfeldGraph;
import org.robustroute.app.gui.PlannedRoute;
import org.robustroute.app.gui.SimulationCsv;
import org.robustroute.app.gui.SimulationView;
import org.robustroute.graph.FastestWeighting;
import org.robustroute.graph.Graph;
import org.robustroute.graph.Progress;
import org.robustroute.graph.index.LocationIndex;
import org.robustroute.graph.routing.AlgorithmKind;
import org.robustroute.graph.routing.EdgePath;
import org.robustroute.graph.routing.Router;
import org.robustroute.graph.routing.RoutingConfig;
import org.robustroute.graph.routing.Snap;
import org.robustroute.robustness.sim.BlockVerdict;
import org.robustroute.robustness.sim.EdgeLocator;
import org.robustroute.robustness.sim.RoadblockSimulator;
import org.robustroute.robustness.sim.RouteSimulation;
import org.robustroute.robustness.sim.SampleResult;
import org.robustroute.robustness.sim.SimulationConfig;

/**
 * What the CSV and the histogram PNG of a roadblock simulation hold, read back: on the fastest route across the
 * shared Neudrossenfeld graph, a block every 50 m.
 */
class SimulationExportsTest {
    @TempDir
    static Path dir;
    static RouteSimulation sim;

    @BeforeAll
    static void simulate() {
        NeudrossenfeldGraph nd = NeudrossenfeldGraph.get();
        Graph g = nd.graph;
        RoutingConfig rc = RoutingConfig.load(nd.config);
        FastestWeighting w = new FastestWeighting(g, nd.speeds, rc.topSpeedKmh(), rc.offRoadSpeedKmh());
        LocationIndex index = new LocationIndex(g);
        Snap a = index.snap(NeudrossenfeldGraph.FROM[0], NeudrossenfeldGraph.FROM[1], 100, e -> true);
        Snap b = index.snap(NeudrossenfeldGraph.TO[0], NeudrossenfeldGraph.TO[1], 100, e -> true);
        EdgePath route = new Router(w, AlgorithmKind.BIDIJKSTRA).route(a, b);
        assertThat(route).isNotNull();
        sim = new RoadblockSimulator(w, new EdgeLocator(index), SimulationConfig.load(nd.config).withThreads(1))
                .simulate(route, Progress.NONE);
        assertThat(sim.samples()).hasSizeGreaterThan(20);
    }

    @Test
    void csvHasOneRowPerSamplePointWithItsPositionAndPenalty() throws Exception {
        Path csv = dir.resolve("blocks.csv");
        PlannedRoute r = new PlannedRoute("A", Color.RED, List.of(), sim.route(), null, SimulationView.of(sim), false);
        SimulationCsv.write(List.of(r), csv);
        List<String> rows = Files.readAllLines(csv);
        assertThat(rows.get(0)).isEqualTo("route,point,lat,lon,along_m,affected,cut,penalty_s");
        assertThat(rows).hasSize(sim.samples().size() + 1);
        int affected = 0;
        for (int i = 0; i < sim.samples().size(); i++) {
            SampleResult s = sim.samples().get(i);
            BlockVerdict v = s.verdict();
            String[] c = rows.get(i + 1).split(",", -1);
            assertThat(c).as("row %d", i + 1).hasSize(8);
            assertThat(c[0]).isEqualTo("A");
            assertThat(Integer.parseInt(c[1])).isEqualTo(s.point().index());
            assertThat(Double.parseDouble(c[2])).isCloseTo(s.point().lat(), within(1e-7));
            assertThat(Double.parseDouble(c[3])).isCloseTo(s.point().lon(), within(1e-7));
            assertThat(Double.parseDouble(c[4])).isCloseTo(s.point().alongM(), within(0.05));
            assertThat(Boolean.parseBoolean(c[5])).isEqualTo(v.affected());
            assertThat(Boolean.parseBoolean(c[6])).isEqualTo(v.cut());
            if (v.cut()) {
                assertThat(c[7]).isEmpty();
            } else {
                assertThat(Double.parseDouble(c[7])).isCloseTo(v.penalty(), within(0.005));
            }
            affected += v.affected() && !v.cut() && v.penalty() > 0 ? 1 : 0;
        }
        assertThat(affected).as("blocks with a detour").isPositive();
        // points run along the route
        assertThat(Double.parseDouble(rows.get(rows.size() - 1).split(",")[4]))
                .isGreaterThan(Double.parseDouble(rows.get(1).split(",")[4]));
    }

    @Test
    void histogramPngHasItsSizeAndDrawsTheBars() throws Exception {
        Path png = dir.resolve("hist.png");
        PenaltyHistogramChart.write(png, List.of(new SimulatedRoute("A", sim, null)), 20);
        BufferedImage img = ImageIO.read(png.toFile());
        assertThat(img.getWidth()).isEqualTo(900);
        assertThat(img.getHeight()).isEqualTo(500);
        // bars and the legend swatch are the only coloured pixels: axes, grid and text are grey or black
        assertThat(colouredPixels(img)).isGreaterThan(2000);

        Path empty = dir.resolve("empty.png");
        PenaltyHistogramChart.write(empty, List.of(), 20);
        assertThat(colouredPixels(ImageIO.read(empty.toFile()))).isLessThan(colouredPixels(img) / 10);
    }

    private static int colouredPixels(BufferedImage img) {
        int n = 0;
        for (int y = 0; y < img.getHeight(); y++) {
            for (int x = 0; x < img.getWidth(); x++) {
                int rgb = img.getRGB(x, y);
                int r = (rgb >> 16) & 0xff;
                int g = (rgb >> 8) & 0xff;
                int b = rgb & 0xff;
                if (Math.max(r, Math.max(g, b)) - Math.min(r, Math.min(g, b)) > 60) {
                    n++;
                }
            }
        }
        return n;
    }
}
