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
    static Path config;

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
        try (java.util.stream.Stream<Path> old = java.nio.file.Files.list(GuiTestSupport.screenshotDir())) {
            for (Path f : old.filter(f -> f.toString().endsWith(".png")).toList()) {
                java.nio.file.Files.delete(f);  // only this run's pictures stay
            }
        }
        // a copy of the project's config/, so that a test can change a setting the window reads at run time
        config = tmp.resolve("config");
        Path src = GuiTestSupport.root().resolve("config");
        try (java.util.stream.Stream<Path> files = java.nio.file.Files.walk(src)) {
            for (Path f : files.toList()) {
                Path to = config.resolve(src.relativize(f).toString());
                if (java.nio.file.Files.isDirectory(f)) {
                    java.nio.file.Files.createDirectories(to);
                } else {
                    java.nio.file.Files.copy(f, to);
                }
            }
        }
        FailOnThreadViolationRepaintManager.install();
        prefs = Preferences.userRoot().node("org/robustroute/gui-test-" + System.nanoTime());
        robot = BasicRobot.robotWithNewAwtHierarchy();
        frame = GuiActionRunner.execute(() -> {
            RobustRouteApp.installLookAndFeel();
            return new MainFrame(new org.robustroute.graph.ConfigSource(config), LocationIndex::new,
                    new RecentFiles(prefs));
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

    /** Alt+click with the AWT robot directly (AssertJ's modifier handling does not reach the map here). */
    private void altClickMap(LatLon p) {
        Point pt = screenPoint(p);
        Point origin = GuiActionRunner.execute(() -> frame.mapView().getLocationOnScreen());
        try {
            java.awt.Robot awt = new java.awt.Robot();
            awt.mouseMove(origin.x + pt.x, origin.y + pt.y);
            awt.keyPress(java.awt.event.KeyEvent.VK_ALT);
            awt.delay(50);
            awt.mousePress(java.awt.event.InputEvent.BUTTON1_DOWN_MASK);
            awt.mouseRelease(java.awt.event.InputEvent.BUTTON1_DOWN_MASK);
            awt.delay(50);
            awt.keyRelease(java.awt.event.KeyEvent.VK_ALT);
        } catch (java.awt.AWTException e) {
            throw new IllegalStateException(e);
        }
        robot.waitForIdle();
    }

    @Test
    @Order(0)
    void aDamagedGraphFileIsReportedInADialogThatNamesTheFile() throws Exception {
        Path bad = tmp.resolve("damaged.rrg");
        java.nio.file.Files.writeString(bad, "this is not a graph");
        GuiActionRunner.execute(() -> frame.openGraph(bad));
        org.assertj.swing.fixture.JOptionPaneFixture pane = org.assertj.swing.finder.JOptionPaneFinder
                .findOptionPane().withTimeout(30_000).using(robot);
        pane.requireErrorMessage();
        assertThat(pane.target().getMessage().toString()).contains("Opening damaged.rrg failed")
                .contains(bad.toString());
        GuiTestSupport.screenshot(javax.swing.SwingUtilities.getWindowAncestor(pane.target()), "00-error-dialog");
        javax.swing.JButton ok = pane.okButton().target();
        GuiActionRunner.execute(() -> ok.doClick());  // robot clicks on a dialog need a focus Xvfb may not give
        awaitIdle(10_000);
        assertThat(GuiActionRunner.execute(() -> frame.model().graph())).isNull();
        assertThat(new RecentFiles(prefs).list()).isEmpty();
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
        // keys, wheel and drag move the view through the view state
        double scale = GuiActionRunner.execute(() -> frame.viewState().scale());
        robot.click(frame.mapView(), new Point(300, 300), MouseButton.RIGHT_BUTTON, 1);
        robot.pressAndReleaseKey(java.awt.event.KeyEvent.VK_PLUS);
        robot.waitForIdle();
        assertThat(GuiActionRunner.execute(() -> frame.viewState().scale()))
                .isCloseTo(scale / org.robustroute.app.gui.map.MapMover.ZOOM_STEP, within(1e-9));
        robot.pressAndReleaseKey(java.awt.event.KeyEvent.VK_MINUS);
        robot.waitForIdle();
        assertThat(GuiActionRunner.execute(() -> frame.viewState().scale())).isCloseTo(scale, within(1e-9));
        LatLon under = GuiActionRunner.execute(() -> frame.viewState().toLatLon(300, 300));
        robot.pressMouse(frame.mapView(), new Point(300, 300), MouseButton.LEFT_BUTTON);
        robot.moveMouse(frame.mapView(), new Point(330, 310));
        robot.moveMouse(frame.mapView(), new Point(360, 320));
        robot.releaseMouse(MouseButton.LEFT_BUTTON);
        robot.waitForIdle();
        Point2D.Double moved = GuiActionRunner.execute(() -> frame.viewState().toScreen(under.lat(), under.lon()));
        assertThat(moved.x).isCloseTo(360, within(1.0));
        assertThat(moved.y).isCloseTo(320, within(1.0));
        GuiActionRunner.execute(() -> frame.mapView().zoomHome());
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

    @Test
    @Order(5)
    void simulateRunsOnEveryListedRouteWithProgressPerRouteAndSwitchesToPenaltyColours() {
        int n = window.table("routeTable").rowCount();
        window.button("simulate").click();
        // the button says that work is running until the simulation ends
        String during = GuiActionRunner.execute(() -> frame.taskPanel().isBusy()
                ? ((javax.swing.JButton) window.button("simulate").target()).getText() : "Simulating...");
        assertThat(during).isEqualTo("Simulating...");
        awaitIdle(120_000);
        window.button("simulate").requireText("Simulate all routes").requireEnabled();
        for (int i = 0; i < n; i++) {
            int k = i;
            PlannedRoute r = GuiActionRunner.execute(() -> frame.model().routes().get(k));
            assertThat(r.simulation()).as("simulation of route " + r.label()).isNotNull();
            assertThat(r.simulation().samples()).hasSizeGreaterThan(10);
            assertThat(GuiActionRunner.execute(() -> frame.simulationPanel().progressText(k))).isEqualTo("done");
            assertThat(GuiActionRunner.execute(() -> frame.simulationPanel().timeLeftText(k))).isEqualTo("ready");
        }
        window.checkBox("penaltyToggle").requireSelected();
        assertThat(window.table("routeTable").valueAt(org.assertj.swing.data.TableCell.row(0).column(5)))
                .startsWith("median +");
        GuiTestSupport.screenshot(frame, "04-simulated-penalty-colours");
    }

    @Test
    @Order(6)
    void selectingARouteShowsItsHistogramAndDimsTheOthers() {
        int n = window.table("routeTable").rowCount();
        int row = n > 1 ? 1 : 0;
        window.table("routeTable").selectRows(row);
        PlannedRoute r = GuiActionRunner.execute(() -> frame.model().routes().get(row));
        assertThat(GuiActionRunner.execute(() -> frame.model().selectedIndex())).isEqualTo(row);
        assertThat(GuiActionRunner.execute(() -> frame.histogram().routeLabel())).isEqualTo(r.label());
        assertThat(GuiActionRunner.execute(() -> frame.histogram().title())).isEqualTo("Route " + r.label());
        org.jfree.data.statistics.HistogramDataset ds = GuiActionRunner.execute(() -> frame.histogram().dataset());
        int finite = r.simulation().finitePenalties().length;
        if (finite > 0) {
            int total = 0;
            for (int i = 0; i < ds.getItemCount(0); i++) {
                total += ds.getY(0, i).intValue();
            }
            assertThat(total).as("blocks counted in the histogram").isEqualTo(finite);
        }
        GuiTestSupport.screenshot(frame, "05-histogram-selected-route");
    }

    @Test
    @Order(7)
    void clickingASamplePointShowsItsDetourAndPenalty() {
        PlannedRoute r = GuiActionRunner.execute(() -> frame.model().selectedRoute());
        SimulationView.Sample worst = r.simulation().samples().stream().filter(x -> !x.isCut())
                .max(java.util.Comparator.comparingDouble(SimulationView.Sample::penaltyS)).orElseThrow();
        clickMap(new LatLon(worst.lat(), worst.lon()));
        SimulationView.Sample shown = GuiActionRunner.execute(() -> frame.markersLayer().sample());
        assertThat(shown).isNotNull();
        assertThat(shown.penaltyS()).isCloseTo(worst.penaltyS(), within(1e-9));
        assertThat(window.textBox("routeDetails").text()).contains("Penalty " + Math.round(worst.penaltyS()) + " s");
        GuiTestSupport.screenshot(frame, "06-sample-detour");
    }

    @Test
    @Order(8)
    void movingACheckpointAndSavingRecomputesTheRouteThroughIt() {
        window.table("routeTable").selectRows(0);
        PlannedRoute before = GuiActionRunner.execute(() -> frame.model().routes().get(0));
        window.button("editRoute").click();
        double[][] line = before.path().polyline();
        int mid = line[0].length / 2;
        LatLon onRoute = new LatLon(line[0][mid], line[1][mid]);
        altClickMap(onRoute);
        java.util.List<LatLon> cps = GuiActionRunner.execute(() -> frame.routeEditor().checkpoints());
        assertThat(cps).hasSize(before.checkpoints().size() + 1);
        // drag the new checkpoint 120 px down (south) onto other roads
        int added = cps.indexOf(cps.stream().min(java.util.Comparator.comparingDouble(
                c -> Math.hypot(c.lat() - onRoute.lat(), c.lon() - onRoute.lon()))).orElseThrow());
        Point from = screenPoint(cps.get(added));
        Point to = new Point(from.x, from.y + 120);
        robot.pressMouse(frame.mapView(), from, MouseButton.LEFT_BUTTON);
        for (int k = 1; k <= 6; k++) {
            robot.moveMouse(frame.mapView(), new Point(from.x, from.y + 20 * k));
        }
        robot.releaseMouse(MouseButton.LEFT_BUTTON);
        robot.waitForIdle();
        LatLon moved = GuiActionRunner.execute(() -> frame.routeEditor().checkpoints().get(added));
        assertThat(moved.lat()).isLessThan(cps.get(added).lat());
        GuiTestSupport.screenshot(frame, "07-editing-checkpoints");
        window.button("saveEdit").click();
        awaitIdle(60_000);
        PlannedRoute after = GuiActionRunner.execute(() -> frame.model().routes().get(0));
        assertThat(after.checkpoints()).hasSize(cps.size()).contains(moved);
        assertThat(after.lengthM()).isGreaterThan(before.lengthM() + 100);
        assertThat(after.simulation()).as("an edited route needs a new simulation").isNull();
        assertThat(after.robustness()).as("robustness index of the edited route").isNotNull();
        assertThat(GuiActionRunner.execute(() -> frame.routeEditor().isActive())).isFalse();
        GuiTestSupport.screenshot(frame, "08-route-edited");
    }

    @Test
    @Order(9)
    void cancellingAnEditRestoresTheRoute() {
        PlannedRoute before = GuiActionRunner.execute(() -> frame.model().routes().get(0));
        window.button("editRoute").click();
        int last = before.checkpoints().size() - 2;
        Point from = screenPoint(before.checkpoints().get(last));
        robot.pressMouse(frame.mapView(), from, MouseButton.LEFT_BUTTON);
        robot.moveMouse(frame.mapView(), new Point(from.x + 30, from.y + 10));
        robot.moveMouse(frame.mapView(), new Point(from.x + 60, from.y + 20));
        robot.releaseMouse(MouseButton.LEFT_BUTTON);
        robot.waitForIdle();
        assertThat(GuiActionRunner.execute(() -> frame.routeEditor().checkpoints()))
                .isNotEqualTo(before.checkpoints());
        window.button("cancelEdit").click();
        PlannedRoute after = GuiActionRunner.execute(() -> frame.model().routes().get(0));
        assertThat(after).isSameAs(before);
        assertThat(GuiActionRunner.execute(() -> frame.routeEditor().isActive())).isFalse();
    }

    @Test
    @Order(10)
    void drawingANewRouteByClickingCheckpointsAddsItToTheList() {
        int n = window.table("routeTable").rowCount();
        window.button("drawRoute").click();
        clickMap(START);
        clickMap(new LatLon(50.0150, 11.5300));
        clickMap(DESTINATION);
        assertThat(GuiActionRunner.execute(() -> frame.routeEditor().checkpoints())).hasSize(3);
        window.button("saveEdit").click();
        awaitIdle(60_000);
        window.table("routeTable").requireRowCount(n + 1);
        PlannedRoute drawn = GuiActionRunner.execute(() -> frame.model().routes().get(n));
        assertThat(drawn.label()).isEqualTo(RouteColours.label(n));
        assertThat(drawn.checkpoints()).hasSize(3);
        assertThat(GuiActionRunner.execute(() -> frame.model().selectedIndex())).isEqualTo(n);
    }

    private java.util.List<String> tableRows() {
        return GuiActionRunner.execute(() -> {
            java.util.List<String> rows = new java.util.ArrayList<>();
            javax.swing.table.TableModel m = window.table("routeTable").target().getModel();
            for (int r = 0; r < m.getRowCount(); r++) {
                StringBuilder sb = new StringBuilder();
                for (int c = 1; c < m.getColumnCount(); c++) {
                    sb.append(m.getValueAt(r, c)).append(" | ");
                }
                rows.add(sb.toString());
            }
            return rows;
        });
    }

    @Test
    @Order(11)
    void changingTheWeatherValidatesEachFieldReplansAndMarksSimulationsStale() {
        java.util.List<String> before = tableRows();
        assertThat(before).anyMatch(r -> r.contains("median +") && !r.contains("stale"));
        assertThat(GuiActionRunner.execute(() -> frame.conditions().weather().name())).isEqualTo("dry-summer");
        window.button("weatherButton").click();
        org.assertj.swing.fixture.DialogFixture dialog = window.dialog("weatherDialog");
        dialog.textBox("weather.rain_24h_mm").deleteText().enterText("lots");
        dialog.label("weather.rain_24h_mm.error").requireText("'lots' is not a number");
        dialog.textBox("weather.season_moisture_pct").deleteText().enterText("140");
        assertThat(dialog.label("weather.season_moisture_pct.error").text()).startsWith("outside the allowed range");
        dialog.button("weatherOk").click();
        dialog.requireVisible();  // OK refuses while a field is wrong
        GuiTestSupport.screenshot(dialog.target(), "09-weather-dialog-validation");
        dialog.comboBox("weatherPreset").selectItem("after-rain");
        dialog.label("weather.rain_24h_mm.error").requireText(" ");
        dialog.textBox("weather.rain_24h_mm").requireText("15");
        dialog.button("weatherOk").click();
        awaitIdle(60_000);
        assertThat(GuiActionRunner.execute(() -> frame.conditions().weather().name())).isEqualTo("after-rain");
        java.util.List<String> after = tableRows();
        assertThat(after).isNotEqualTo(before);
        assertThat(after).anyMatch(r -> r.contains("stale: median +"));
        assertThat(window.label("conditionsLabel").text()).contains("after-rain");
        GuiTestSupport.screenshot(frame, "10-weather-changed-routes-stale");
    }

    @Test
    @Order(12)
    void aNoGoAreaDrawnAcrossARouteReplansItAroundTheAreaAndAPointThreatIsPlaced() {
        window.button("generate").click();
        awaitIdle(60_000);
        window.table("routeTable").selectRows(0);
        PlannedRoute before = GuiActionRunner.execute(() -> frame.model().routes().get(0));
        double[][] line = before.path().polyline();
        int k = line[0].length * 3 / 10;
        double lat = line[0][k];
        double lon = line[1][k];
        double dLat = 0.0027;
        double dLon = 0.0042;
        window.toggleButton("drawNoGo").click();
        clickMap(new LatLon(lat - dLat, lon - dLon));
        clickMap(new LatLon(lat - dLat, lon + dLon));
        clickMap(new LatLon(lat + dLat, lon + dLon));
        clickMap(new LatLon(lat + dLat, lon - dLon));
        window.button("finishNoGo").click();
        awaitIdle(60_000);
        assertThat(GuiActionRunner.execute(() -> frame.conditions().threats().zones())).hasSize(1);
        PlannedRoute after = GuiActionRunner.execute(() -> frame.model().routes().get(0));
        assertThat(after.label()).isEqualTo("A");
        assertThat(after.timeS()).isGreaterThan(before.timeS());
        double[][] nl = after.path().polyline();
        org.robustroute.robustness.exposure.ThreatZone zone =
                GuiActionRunner.execute(() -> frame.conditions().threats().zones().get(0));
        for (int i = 0; i < nl[0].length; i++) {
            assertThat(zone.contains(nl[0][i], nl[1][i])).as("route point " + i + " inside the no-go area").isFalse();
        }
        // a point threat: the dialog checks its fields
        window.toggleButton("placeThreat").click();
        clickMap(new LatLon(line[0][line[0].length * 7 / 10], line[1][line[0].length * 7 / 10]));
        org.assertj.swing.fixture.DialogFixture td = window.dialog("threatDialog");
        td.comboBox("threatKind").selectItem(org.robustroute.robustness.exposure.ThreatKind.RADAR.toString());
        td.textBox("threatRange").deleteText().enterText("far");
        td.button("threatOk").click();
        // the dialog validates on the event thread after the click: wait for its message rather than race it
        org.assertj.swing.timing.Pause.pause(new org.assertj.swing.timing.Condition("threat error shown") {
            @Override
            public boolean test() {
                return GuiActionRunner.execute(() -> !td.label("threatError").target().getText().isBlank());
            }
        }, 10_000);
        td.label("threatError").requireText("range 'far' is not a number");
        td.textBox("threatRange").deleteText().enterText("800");
        td.button("threatOk").click();
        awaitIdle(60_000);
        assertThat(GuiActionRunner.execute(() -> frame.conditions().threats().points())).hasSize(1)
                .allMatch(t -> t.rangeM() == 800);
        GuiTestSupport.screenshot(frame, "11-no-go-area-and-threat");
    }

    @Test
    @Order(13)
    void aRunningSimulationShowsOnTheButtonAndCancelStopsItKeepingTheOldResults() throws Exception {
        Path simYaml = config.resolve("simulation.yaml");
        String original = java.nio.file.Files.readString(simYaml);
        // a block every metre, each searched on its own: the run takes long enough to be cancelled by hand
        java.nio.file.Files.writeString(simYaml, original.replaceFirst("(?m)^spacing_m: *\\d+", "spacing_m: 1")
                .replaceFirst("(?m)^merge_runs: *true", "merge_runs: false"));
        try {
            java.util.List<PlannedRoute> before = GuiActionRunner.execute(() -> frame.model().routes());
            window.button("simulate").click();
            window.button("simulate").requireDisabled().requireText("Simulating...");
            window.button("taskCancel").requireVisible().click();
            awaitIdle(60_000);
            window.button("simulate").requireEnabled().requireText("Simulate all routes");
            assertThat(window.label("taskLabel").text()).isEqualTo("Simulating roadblocks: cancelled");
            int last = before.size() - 1;
            // the routes are simulated in turn: the last one cannot have finished
            assertThat(GuiActionRunner.execute(() -> frame.simulationPanel().progressText(last)))
                    .isEqualTo("cancelled");
            assertThat(GuiActionRunner.execute(() -> frame.model().routes())).isSameAs(before);
        } finally {
            java.nio.file.Files.writeString(simYaml, original);
        }
    }

    @Test
    @Order(14)
    void exportsWriteRoutesAsGeoJsonAndGpxAndTheHistogramAsPng() throws Exception {
        Path geo = tmp.resolve("routes.geojson");
        Path gpx = tmp.resolve("routes.gpx");
        Path png = tmp.resolve("histogram.png");
        GuiActionRunner.execute(() -> {
            frame.exportGeoJson(geo);
            frame.exportGpx(gpx);
            frame.exportHistogram(png);
        });
        // the report needs a current simulation: the no-go area made the last one stale
        assertThat(org.assertj.core.api.Assertions.catchThrowable(() -> GuiActionRunner.execute(() ->
                frame.exportReport(tmp.resolve("stale.json"))))).hasMessageContaining("press Simulate all routes");
        window.button("simulate").click();
        awaitIdle(120_000);
        Path report = tmp.resolve("report.json");
        Path csv = tmp.resolve("report.csv");
        Path penalties = tmp.resolve("penalties.geojson");
        GuiActionRunner.execute(() -> {
            frame.exportReport(report);
            frame.exportCsv(csv);
            frame.exportPenalties(penalties);
        });
        assertThat(java.nio.file.Files.readString(report)).contains("\"label\"").contains("\"A\"");
        java.util.List<String> rows = java.nio.file.Files.readAllLines(csv);
        assertThat(rows.get(0)).isEqualTo(SimulationCsv.HEADER);
        int samples = GuiActionRunner.execute(() -> frame.model().routes().stream()
                .mapToInt(r -> r.simulation().samples().size()).sum());
        assertThat(rows).hasSize(samples + 1);
        assertThat(java.nio.file.Files.readString(penalties)).contains("FeatureCollection");
        int n = GuiActionRunner.execute(() -> frame.model().routes().size());
        String json = java.nio.file.Files.readString(geo);
        assertThat(json).contains("\"FeatureCollection\"").contains("\"A\"");
        assertThat(json.split("\"LineString\"", -1)).hasSize(n + 1);
        assertThat(java.nio.file.Files.readString(gpx)).contains("<trk>").contains("<trkpt");
        java.awt.image.BufferedImage img = javax.imageio.ImageIO.read(png.toFile());
        assertThat(img.getWidth()).isEqualTo(800);
    }

    @Test
    @Order(15)
    void wizardBuildsTheMergedNorthBayreuthGraphAndOpensIt() {
        PreprocessWizard wizard = GuiActionRunner.execute(() -> frame.openWizard());
        org.assertj.swing.fixture.DialogFixture d = new org.assertj.swing.fixture.DialogFixture(robot, wizard);
        Path out = tmp.resolve("north-bayreuth-terrain.rrg");
        org.robustroute.graph.BBox area = new org.robustroute.graph.BBox(11.4807, 49.9721, 11.6053, 50.0470);
        GuiActionRunner.execute(() -> wizard.fill(GuiTestSupport.data("north-bayreuth.osm.pbf"),
                GuiTestSupport.data("north-bayreuth_srtm3_dem.tif"),
                GuiTestSupport.data("north-bayreuth_landclass_las.tif"), 100, area, out));
        d.textBox("wizardSpacing").deleteText().enterText("ten");
        d.button("wizardRun").click();
        assertThat(GuiActionRunner.execute(wizard::errorText)).isEqualTo(
                "grid spacing 'ten' is not a number: type metres, for example 20");
        d.textBox("wizardSpacing").deleteText().enterText("100");
        d.button("wizardRun").click();
        robot.waitForIdle();
        GuiTestSupport.await("the wizard to finish", 180_000, () -> !wizard.taskPanel().isBusy());
        awaitIdle(120_000);
        assertThat(GuiActionRunner.execute(wizard::summaryText)).isNotBlank();
        GuiTestSupport.screenshot(wizard, "12-wizard-done");
        Graph merged = GuiActionRunner.execute(() -> frame.model().graph());
        assertThat(merged.countEdges(org.robustroute.graph.EdgeKind.TERRAIN)).isGreaterThan(1000);
        assertThat(merged.countEdges(org.robustroute.graph.EdgeKind.LINK)).isGreaterThan(0);
        assertThat(java.nio.file.Files.exists(out)).isTrue();
        d.button("wizardClose").click();
        java.util.List<String> layers = GuiActionRunner.execute(() -> frame.mapView().layers().stream()
                .map(org.robustroute.app.gui.map.MapLayer::name).toList());
        assertThat(layers).startsWith("Hillshade", "Land classes", "Roads", "Terrain graph");
        GuiActionRunner.execute(() -> frame.mapView().zoomHome());
        GuiTestSupport.screenshot(frame, "13-merged-graph-hillshade-land-classes");
        window.menuItem("viewMenu").click();
        window.menuItem("layersMenu").click();
        window.menuItem("layer.Terrain graph").click();
        GuiActionRunner.execute(() -> {
            org.robustroute.app.gui.map.MapViewState s = frame.viewState();
            frame.mapView().setState(org.robustroute.app.gui.map.MapViewState.of(50.005, 11.52, 6, s.width(),
                    s.height()));
        });
        GuiTestSupport.screenshot(frame, "14-terrain-graph-layer");
        // plan on the merged graph: the routes may now leave the roads
        window.textBox("startField").deleteText().enterText(START.format() + "\n");
        window.textBox("destinationField").deleteText().enterText(DESTINATION.format() + "\n");
        window.button("generate").click();
        awaitIdle(120_000);
        assertThat(window.table("routeTable").rowCount()).isGreaterThanOrEqualTo(1);
        window.checkBox("penaltyToggle").requireNotSelected();
        GuiActionRunner.execute(() -> frame.mapView().layers().stream()
                .filter(l -> l.name().equals("Terrain graph")).forEach(l -> l.setVisible(false)));
        GuiTestSupport.screenshot(frame, "15-routes-on-merged-graph");
    }
}
