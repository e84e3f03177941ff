package org.robustroute.app.gui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.awt.Point;
import java.awt.geom.Point2D;
import java.nio.file.Path;
import java.util.prefs.Preferences;
import org.assertj.swing.core.BasicRobot;
import org.assertj.swing.core.MouseButton;
import org.assertj.swing.core.Robot;
import org.assertj.swing.edt.FailOnThreadViolationRepaintManager;
import org.assertj.swing.edt.GuiActionRunner;
import org.assertj.swing.fixture.FrameFixture;
import org.assertj.swing.fixture.JTableFixture;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.MethodOrderer;
import org.junit.jupiter.api.Order;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInstance;
import org.junit.jupiter.api.TestMethodOrder;
import org.junit.jupiter.api.io.TempDir;
import org.robustroute.app.gui.map.LatLon;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphFile;
import org.robustroute.graph.Progress;
import org.robustroute.graph.index.LocationIndex;
import org.robustroute.graph.osm.OsmImporter;
import org.robustroute.graph.osm.RoadConfig;

/**
 * The planning workflow on the real North Bayreuth road graph, driven through the window with AssertJ Swing
 * under Xvfb. The steps build on each other (one window for the class), and each main state is captured to
 * BUILD_DIR/screenshots.
 */
@TestInstance(TestInstance.Lifecycle.PER_CLASS)
@TestMethodOrder(MethodOrderer.OrderAnnotation.class)
class GuiWorkflowTest {
    /** West of the Roter Main, near Heinersreuth. */
    static final LatLon START = new LatLon(49.9950, 11.4930);
    /** East of the river, near Bindlach's north-west edge. */
    static final LatLon DESTINATION = new LatLon(50.0300, 11.5700);

    @TempDir
    static Path tmp;
    static Path graphFile;
    static Graph graph;

    Robot robot;
    FrameFixture window;
    MainFrame frame;
    Preferences prefs;

    @BeforeAll
    void openWindowOnTheImportedGraph() throws Exception {
        graph = OsmImporter.importFile(GuiTestSupport.data("north-bayreuth.osm.pbf"),
                RoadConfig.load(GuiTestSupport.config()), Progress.NONE).graph();
        graphFile = tmp.resolve("north-bayreuth.rrg");
        GraphFile.write(graph, graphFile);
        FailOnThreadViolationRepaintManager.install();
        prefs = Preferences.userRoot().node("org/robustroute/gui-test-" + System.nanoTime());
        robot = BasicRobot.robotWithNewAwtHierarchy();
        frame = GuiActionRunner.execute(() -> {
            RobustRouteApp.installLookAndFeel();
            return new MainFrame(GuiTestSupport.config(), LocationIndex::new, new RecentFiles(prefs));
        });
        window = new FrameFixture(robot, frame);
        window.show(new java.awt.Dimension(1400, 900));
        window.moveTo(new Point(0, 0));
    }

    @AfterAll
    void close() throws Exception {
        if (window != null) {
            window.cleanUp();
        }
        if (prefs != null) {
            prefs.removeNode();
        }
    }

    private void awaitIdle(long timeoutMs) {
        robot.waitForIdle();
        GuiTestSupport.await("the background task to finish", timeoutMs, () -> !frame.taskPanel().isBusy());
        robot.waitForIdle();
    }

    private Point screenPoint(LatLon p) {
        Point2D.Double s = GuiActionRunner.execute(() -> frame.viewState().toScreen(p.lat(), p.lon()));
        return new Point((int) Math.round(s.x), (int) Math.round(s.y));
    }

    private void clickMap(LatLon p) {
        robot.click(frame.mapView(), screenPoint(p), MouseButton.LEFT_BUTTON, 1);
        robot.waitForIdle();
    }

    @Test
    @Order(1)
    void openingAGraphFileShowsItsRoadsAndRemembersIt() {
        GuiActionRunner.execute(() -> frame.openGraph(graphFile));
        awaitIdle(60_000);
        Graph shown = GuiActionRunner.execute(() -> frame.model().graph());
        assertThat(shown.edgeCount()).isEqualTo(graph.edgeCount());
        assertThat(new RecentFiles(prefs).list()).containsExactly(graphFile.toAbsolutePath().normalize());
        assertThat(GuiActionRunner.execute(() -> frame.viewState().visibleBox().intersects(graph.bounds())))
                .isTrue();
        window.table("routeTable").requireRowCount(0);
        GuiTestSupport.screenshot(frame, "01-graph-opened");
    }

    @Test
    @Order(2)
    void clickingTheMapPlacesStartAndDestination() {
        window.toggleButton("pickStart").click();
        clickMap(START);
        // after the start, the next click places the destination without pressing Pick again
        clickMap(DESTINATION);
        LatLon s = GuiActionRunner.execute(() -> frame.model().start());
        LatLon d = GuiActionRunner.execute(() -> frame.model().destination());
        double tolDeg = GuiActionRunner.execute(() -> frame.viewState().scale()) * 2 / 70_000;
        assertThat(s.lat()).isCloseTo(START.lat(), within(tolDeg));
        assertThat(s.lon()).isCloseTo(START.lon(), within(tolDeg));
        assertThat(d.lat()).isCloseTo(DESTINATION.lat(), within(tolDeg));
        assertThat(LatLon.parse(window.textBox("destinationField").text()).lon())
                .isCloseTo(DESTINATION.lon(), within(tolDeg));
        GuiTestSupport.screenshot(frame, "02-start-and-destination");
    }

    @Test
    @Order(3)
    void typedCoordinatesReplaceTheClickedOnes() {
        window.textBox("startField").deleteText().enterText(START.format() + "\n");
        window.textBox("destinationField").deleteText().enterText(DESTINATION.format() + "\n");
        assertThat(GuiActionRunner.execute(() -> frame.model().start())).isEqualTo(START);
        assertThat(GuiActionRunner.execute(() -> frame.model().destination())).isEqualTo(DESTINATION);
    }

    @Test
    @Order(4)
    void generateListsTheRoutesWithTimeAndLength() {
        window.button("generate").click();
        awaitIdle(60_000);
        JTableFixture table = window.table("routeTable");
        assertThat(table.rowCount()).isGreaterThanOrEqualTo(1);
        assertThat(table.valueAt(org.assertj.swing.data.TableCell.row(0).column(1))).isEqualTo("A");
        assertThat(table.valueAt(org.assertj.swing.data.TableCell.row(0).column(2))).endsWith(" min");
        assertThat(table.valueAt(org.assertj.swing.data.TableCell.row(0).column(3))).endsWith(" km");
        PlannedRoute a = GuiActionRunner.execute(() -> frame.model().routes().get(0));
        // crossing the river from Heinersreuth to Bindlach is several kilometres
        assertThat(a.lengthM()).isBetween(6_000.0, 25_000.0);
        assertThat(window.textBox("routeDetails").text()).startsWith("Route A:");
        GuiTestSupport.screenshot(frame, "03-routes-generated");
    }
}
