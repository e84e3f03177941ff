package org.robustroute.app.gui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.awt.Point;
import java.awt.geom.Point2D;
import java.nio.file.Path;
import java.util.prefs.Preferences;
import javax.swing.SwingUtilities;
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
    /** Routes Generate lists for START to DESTINATION on the road graph (pinned: a change must be seen). */
    static final int GENERATED_ROUTES = 3;
    /** Routes Generate lists for the same pair on the merged graph of the wizard (pinned). */
    static final int MERGED_ROUTES = 3;

    @TempDir
    static Path tmp;
    static Path graphFile;
    static Graph graph;
    static Path config;

    static final EdtStallWatchdog WATCHDOG = new EdtStallWatchdog();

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
        // the watchdog runs from before the window is built: building it must not hold the event thread either
        WATCHDOG.start();
        WATCHDOG.phase("installing the look and feel");
        GuiActionRunner.execute(() -> RobustRouteApp.installLookAndFeel());
        WATCHDOG.phase("building the window");
        frame = GuiActionRunner.execute(() -> new MainFrame(new org.robustroute.graph.ConfigSource(config),
                LocationIndex::new, new RecentFiles(prefs)));
        WATCHDOG.phase("showing the window");
        window = new FrameFixture(robot, frame);
        window.show(new java.awt.Dimension(1400, 900));
        window.moveTo(new Point(0, 0));
    }

    @org.junit.jupiter.api.BeforeEach
    void nameTheStep(org.junit.jupiter.api.TestInfo step) {
        WATCHDOG.phase(step.getDisplayName());
    }

    @AfterAll
    void close() throws Exception {
        // reported, not asserted: a timed test would fail on a busy machine
        System.out.println("GuiWorkflowTest " + WATCHDOG.stopAndReport());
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
        GuiActionRunner.execute(() -> ok.doClick(0));  // robot clicks on a dialog need a focus Xvfb may not give
        awaitIdle(10_000);
        assertThat(GuiActionRunner.execute(() -> frame.model().graph())).isNull();
        assertThat(new RecentFiles(prefs).list()).isEmpty();
    }

    @Test
    @Order(10)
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
        org.robustroute.app.gui.map.MapViewState home = GuiActionRunner.execute(() -> frame.viewState());
        double scale = home.scale();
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
        // Home is View > Zoom to data, although the split pane binds it too
        robot.pressAndReleaseKey(java.awt.event.KeyEvent.VK_HOME);
        robot.waitForIdle();
        LatLon centre = home.toLatLon(home.width() / 2.0, home.height() / 2.0);
        Point2D.Double c = GuiActionRunner.execute(() -> frame.viewState().toScreen(centre.lat(), centre.lon()));
        assertThat(GuiActionRunner.execute(() -> frame.viewState().scale())).isCloseTo(scale, within(1e-9));
        assertThat(c.x).isCloseTo(home.width() / 2.0, within(1.0));
        assertThat(c.y).isCloseTo(home.height() / 2.0, within(1.0));
    }

    @Test
    @Order(20)
    void clickingTheMapPlacesStartAndDestination() {
        // Esc leaves the pick mode
        window.toggleButton("pickStart").click();
        assertThat(GuiActionRunner.execute(() -> frame.mapView().getCursor().getType()))
                .isEqualTo(java.awt.Cursor.CROSSHAIR_CURSOR);
        robot.pressAndReleaseKey(java.awt.event.KeyEvent.VK_ESCAPE);
        robot.waitForIdle();
        window.toggleButton("pickStart").requireNotSelected();
        assertThat(GuiActionRunner.execute(() -> frame.mapView().getCursor().getType()))
                .isEqualTo(java.awt.Cursor.DEFAULT_CURSOR);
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
    @Order(30)
    void typedCoordinatesReplaceTheClickedOnesAndUndoGivesTheClickedOnesBack() {
        LatLon clickedStart = GuiActionRunner.execute(() -> frame.model().start());
        LatLon clicked = GuiActionRunner.execute(() -> frame.model().destination());
        window.textBox("startField").deleteText().enterText(START.format() + "\n");
        window.textBox("destinationField").deleteText().enterText(DESTINATION.format() + "\n");
        assertThat(GuiActionRunner.execute(() -> frame.model().start())).isEqualTo(START);
        assertThat(GuiActionRunner.execute(() -> frame.model().destination())).isEqualTo(DESTINATION);
        // each placed end point is one undo step
        assertThat(clicked).isNotEqualTo(DESTINATION);
        menu("undo");
        assertThat(GuiActionRunner.execute(() -> frame.model().destination())).isEqualTo(clicked);
        assertThat(GuiActionRunner.execute(() -> frame.model().start())).isEqualTo(START);
        window.textBox("destinationField").requireText(clicked.format());
        menu("undo");
        assertThat(GuiActionRunner.execute(() -> frame.model().start())).isEqualTo(clickedStart);
        menu("redo");
        menu("redo");
        assertThat(GuiActionRunner.execute(() -> frame.model().start())).isEqualTo(START);
        assertThat(GuiActionRunner.execute(() -> frame.model().destination())).isEqualTo(DESTINATION);
    }

    /** Presses an item of the Routes menu (undo, redo, deleteRoute). */
    private void menu(String item) {
        window.menuItem("routesMenu").click();
        window.menuItem(item).click();
        robot.waitForIdle();
    }

    @Test
    @Order(40)
    void generateListsTheRoutesWithTimeAndLength() {
        window.button("generate").click();
        awaitIdle(60_000);
        JTableFixture table = window.table("routeTable");
        // the alternatives found on the road graph for this pair with config/alternatives.yaml as it stands
        table.requireRowCount(GENERATED_ROUTES);
        java.util.List<PlannedRoute> routes = GuiActionRunner.execute(() -> frame.model().routes());
        for (int i = 0; i < GENERATED_ROUTES; i++) {
            PlannedRoute r = routes.get(i);
            org.assertj.swing.data.TableCell.TableCellBuilder row = org.assertj.swing.data.TableCell.row(i);
            assertThat(table.valueAt(row.column(1))).isEqualTo(String.valueOf((char) ('A' + i)));
            assertThat(table.valueAt(row.column(2))).isEqualTo(
                    String.format(java.util.Locale.ROOT, "%.1f min", r.timeS() / 60));
            assertThat(table.valueAt(row.column(3))).isEqualTo(
                    String.format(java.util.Locale.ROOT, "%.1f km", r.lengthM() / 1000));
            if (i > 0) {
                // A is the optimum of the planning weight (time plus the conditions' penalties)
                assertThat(r.path().weight()).as("weight of route " + r.label() + " against A")
                        .isGreaterThan(routes.get(0).path().weight());
                assertThat(r.path().edges()).as("route " + r.label() + " differs from A")
                        .isNotEqualTo(routes.get(0).path().edges());
            }
        }
        // the success probability column: each route scored again here with the robustness module, as the CLI does
        org.robustroute.robustness.ConditionsWeighting cw = referenceWeighting();
        for (int i = 0; i < GENERATED_ROUTES; i++) {
            double p = org.robustroute.robustness.index.RouteRobustness.evaluate(routes.get(i).path(), cw)
                    .successProbability();
            assertThat(table.valueAt(org.assertj.swing.data.TableCell.row(i).column(4)))
                    .isEqualTo(String.format(java.util.Locale.ROOT, "%.3f", p));
        }
        assertThat(RouteTableModel.columnTip(4)).startsWith("Success probability: the chance to arrive");
        assertNoCellOrTitleCut();
        // the default route by the rule of route --weather: in dry summer route A, the fastest, reaches 0.90
        String pA = table.valueAt(org.assertj.swing.data.TableCell.row(0).column(4));
        assertThat(GuiActionRunner.execute(() -> frame.planningPanel().defaultRouteText()))
                .isEqualTo("Default route A: the fastest route, and its success probability " + pA
                        + " reaches the target 0.90.");
        PlannedRoute a = routes.get(0);
        // crossing the river from Heinersreuth to Bindlach is several kilometres
        assertThat(a.lengthM()).isBetween(6_000.0, 25_000.0);
        String details = GuiActionRunner.execute(() -> frame.detailsText());
        assertThat(details).startsWith("Route A: " + String.format(java.util.Locale.ROOT, "%.1f min, %.2f km",
                a.timeS() / 60, a.lengthM() / 1000)).contains("Default route A: the fastest route")
                .contains("Success probability " + pA + ": the chance to arrive without being stopped");
        // plain words: what could stop the vehicle, no internal ids or rule names
        assertThat(details).contains("Steep ground (100 % chance to pass): no slope on this route is too steep",
                "Soft ground", "Threats (100 % chance to pass): no threat sees the route")
                .doesNotContain("edge ").doesNotContain("geometric_mean").doesNotContain("weakest P");
        // the trade-off view: in dry summer on the roads nothing can stop the radar truck, so the front of time
        // against success probability is the fastest route alone, route A, sure to pass
        java.util.List<RoutePlanner.FrontRoute> front = GuiActionRunner.execute(() -> frame.planningPanel().front());
        assertThat(front).hasSize(1);
        assertThat(front.get(0).kind()).isEqualTo("fastest");
        assertThat(front.get(0).route().probability()).isEqualTo(1.0);
        assertThat(front.get(0).route().path().edges()).isEqualTo(a.path().edges());
        assertThat(GuiActionRunner.execute(() -> frame.planningPanel().tradeOff().points())).hasSize(1);
        GuiTestSupport.screenshot(frame, "03-routes-generated");
        // the details box, scrolled into view for its picture
        javax.swing.JComponent box = (javax.swing.JComponent) window.textBox("routeDetails").target().getParent()
                .getParent();
        GuiActionRunner.execute(() -> box.scrollRectToVisible(new java.awt.Rectangle(box.getSize())));
        GuiTestSupport.screenshot(frame, "03b-route-details");
        GuiActionRunner.execute(() -> frame.planningPanel().scrollRectToVisible(new java.awt.Rectangle(0, 0, 1, 1)));
    }

    @Test
    @Order(45)
    void clickingTheTradeOffPointOfRouteASelectsIt() {
        window.table("routeTable").selectRows(2);
        clickFrontPoint(0);
        assertThat(GuiActionRunner.execute(() -> frame.model().selectedIndex())).isEqualTo(0);
    }

    @Test
    @Order(125)
    void underThreatsClickingTheMostRobustPointOfTheTradeOffShowsItsRouteAddingItToTheList() {
        window.button("generate").click();
        awaitIdle(120_000);
        java.util.List<RoutePlanner.FrontRoute> front = GuiActionRunner.execute(() -> frame.planningPanel().front());
        assertThat(front.size()).as("routes on the front with a radar beside the road").isGreaterThan(1);
        // the default route is the one the CLI's rule picks, computed here on the test's own copy of the graph
        org.robustroute.robustness.index.RobustEnoughRoute.Choice rule = referenceChoice();
        PlannedRoute chosen = GuiActionRunner.execute(() -> frame.model().selectedRoute());
        assertThat(chosen.path().edges()).as("default route selected after Generate")
                .isEqualTo(rule.chosen().path().edges());
        String reason = GuiActionRunner.execute(() -> frame.planningPanel().defaultRouteText());
        assertThat(reason).startsWith("Default route " + chosen.label() + ": ")
                .contains(String.format(java.util.Locale.ROOT, "%.3f", rule.chosen().successProbability()))
                .contains(!rule.reachesTarget() ? "no route reaches the target success probability 0.90"
                        : rule.chosen() == rule.candidates().get(0) ? "the fastest route, and its success"
                        : "the fastest route with success probability \u2265 0.90");
        assertThat(GuiActionRunner.execute(() -> frame.detailsText())).contains(reason);
        GuiTestSupport.screenshot(frame, "11a-default-route-under-threats");
        for (int i = 1; i < front.size(); i++) {
            assertThat(front.get(i).route().timeS()).isGreaterThan(front.get(i - 1).route().timeS());
            assertThat(front.get(i).route().probability()).isGreaterThan(front.get(i - 1).route().probability());
        }
        int last = front.size() - 1;
        // the most robust point: its route is listed (added when it was not) and selected
        int before = GuiActionRunner.execute(() -> frame.model().routes().size());
        clickFrontPoint(last);
        PlannedRoute sel = GuiActionRunner.execute(() -> frame.model().selectedRoute());
        assertThat(sel.path().edges()).isEqualTo(front.get(last).route().path().edges());
        int after = GuiActionRunner.execute(() -> frame.model().routes().size());
        boolean wasListed = after == before;
        assertThat(after).isEqualTo(wasListed ? before : before + 1);
        GuiTestSupport.screenshot(frame, "11b-trade-off-point-picked");
        if (!wasListed) {
            // undo takes the added route away again
            window.menuItem("routesMenu").click();
            window.menuItem("undo").click();
            window.table("routeTable").requireRowCount(before);
        }
    }

    /**
     * Presses a dialog's button on the event thread: a robot click on a dialog needs a focus that a busy Xvfb does
     * not always give, and a lost click leaves the dialog open for the steps after.
     */
    private static void press(org.assertj.swing.fixture.JButtonFixture button) {
        javax.swing.JButton b = button.target();
        // invokeLater: the button may open a modal dialog (or be refused and stay), which must not block the test;
        // pressed for 0 ms: doClick() holds the event thread 68 ms, which the watchdog would count as a stall
        SwingUtilities.invokeLater(() -> b.doClick(0));
        try {
            javax.swing.SwingUtilities.invokeAndWait(() -> { });
        } catch (Exception e) {
            throw new IllegalStateException(e);
        }
    }

    /** Presses Ctrl and the key (AssertJ's modifier masks are the old InputEvent ones; this says what it means). */
    private void ctrl(int key) {
        robot.pressKey(java.awt.event.KeyEvent.VK_CONTROL);
        robot.pressAndReleaseKey(key);
        robot.releaseKey(java.awt.event.KeyEvent.VK_CONTROL);
        robot.waitForIdle();
    }

    /** Clicks point i of the trade-off chart where it is drawn. */
    private void clickFrontPoint(int i) {
        org.jfree.chart.ChartPanel cp = GuiActionRunner.execute(() -> frame.planningPanel().tradeOff().chartPanel());
        Point at = GuiActionRunner.execute(() -> {
            org.jfree.chart.plot.XYPlot plot = cp.getChart().getXYPlot();
            java.awt.geom.Rectangle2D area = cp.getChartRenderingInfo().getPlotInfo().getDataArea();
            TradeOffPanel.Point p = frame.planningPanel().tradeOff().points().get(i);
            double x = plot.getDomainAxis().valueToJava2D(p.timeS() / 60, area, plot.getDomainAxisEdge());
            double y = plot.getRangeAxis().valueToJava2D(p.probability(), area, plot.getRangeAxisEdge());
            java.awt.Point s = cp.translateJava2DToScreen(new java.awt.geom.Point2D.Double(x, y));
            return s;
        });
        robot.click(cp, at, MouseButton.LEFT_BUTTON, 1);
        robot.waitForIdle();
    }

    @Test
    @Order(50)
    void simulateRunsOnEveryListedRouteWithProgressPerRouteAndSwitchesToPenaltyColours() {
        int n = GENERATED_ROUTES;
        javax.swing.JButton simulate = (javax.swing.JButton) window.button("simulate").target();
        // the button says that work is running until the simulation ends: read it in the same event as the press
        String during = GuiActionRunner.execute(() -> {
            simulate.doClick(0);
            return simulate.getText() + (simulate.isEnabled() ? ", enabled" : ", disabled");
        });
        assertThat(during).isEqualTo("Simulating..., disabled");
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
        // the median extra time of a detour and the number of cut blocks, from route A's samples
        PlannedRoute simulatedA = GuiActionRunner.execute(() -> frame.model().routes().get(0));
        double[] finiteA = simulatedA.simulation().samples().stream().filter(x -> !x.isCut())
                .mapToDouble(SimulationView.Sample::penaltyS).sorted().toArray();
        long cutA = simulatedA.simulation().samples().stream().filter(SimulationView.Sample::isCut).count();
        assertThat(window.table("routeTable").valueAt(org.assertj.swing.data.TableCell.row(0).column(6)))
                .isEqualTo(String.format(java.util.Locale.ROOT, "+%.1f min", finiteA[finiteA.length / 2] / 60)
                        + (cutA > 0 ? ", " + cutA + " cut" : ""));
        assertNoCellOrTitleCut();
        // the legend explains the penalty colours: the scale up to the worst finite penalty of all routes, and cut
        double worst = GuiActionRunner.execute(() -> frame.model().routes().stream()
                .flatMap(r -> r.simulation().samples().stream()).filter(x -> !x.isCut())
                .mapToDouble(SimulationView.Sample::penaltyS).max().orElseThrow());
        java.awt.image.BufferedImage map = GuiActionRunner.execute(() -> {
            javax.swing.JComponent v = frame.mapView();
            java.awt.image.BufferedImage img = new java.awt.image.BufferedImage(v.getWidth(), v.getHeight(),
                    java.awt.image.BufferedImage.TYPE_INT_RGB);
            java.awt.Graphics2D g = img.createGraphics();
            v.paint(g);
            g.dispose();
            return img;
        });
        assertThat(GuiActionRunner.execute(() -> frame.legendLayer().lastLines())).contains("Roadblock penalty",
                String.format(java.util.Locale.ROOT, "0 to +%.1f min (worst of all routes)", worst / 60),
                "cut: no detour", "Roads");
        java.awt.Rectangle cut = GuiActionRunner.execute(() -> frame.legendLayer().cutSwatch());
        assertThat(new java.awt.Color(map.getRGB(cut.x + cut.width / 2, cut.y + cut.height / 2)))
                .isEqualTo(org.robustroute.app.gui.layer.PenaltyColours.CUT);
        GuiTestSupport.screenshot(frame, "04-simulated-penalty-colours");
        String details = GuiActionRunner.execute(() -> frame.detailsText());
        assertThat(details).contains("Roadblocks (", "show on map", "can be driven around within 15 min");
        // "show on map" centres the map on the place of the first finding
        javax.swing.JEditorPane pane = (javax.swing.JEditorPane) window.textBox("routeDetails").target();
        String html = GuiActionRunner.execute(() -> pane.getText());
        java.util.regex.Matcher m = java.util.regex.Pattern.compile("href=\"?'?show:([-0-9., ]+)").matcher(html);
        assertThat(m.find()).as("a show-on-map link in " + html).isTrue();
        LatLon place = LatLon.parse(m.group(1));
        org.robustroute.app.gui.map.MapViewState beforeLink = GuiActionRunner.execute(() -> frame.viewState());
        GuiActionRunner.execute(() -> pane.fireHyperlinkUpdate(new javax.swing.event.HyperlinkEvent(pane,
                javax.swing.event.HyperlinkEvent.EventType.ACTIVATED, null, "show:" + m.group(1))));
        Point2D.Double centre = GuiActionRunner.execute(() -> frame.viewState().toScreen(place.lat(), place.lon()));
        assertThat(centre.x).isCloseTo(beforeLink.width() / 2.0, within(1.0));
        assertThat(centre.y).isCloseTo(beforeLink.height() / 2.0, within(1.0));
        GuiActionRunner.execute(() -> { frame.zoomToRoutes(); });

    }

    @Test
    @Order(60)
    void selectingARouteShowsItsHistogramAndDimsTheOthers() {
        int row = 1;
        window.table("routeTable").selectRows(row);
        PlannedRoute r = GuiActionRunner.execute(() -> frame.model().routes().get(row));
        assertThat(GuiActionRunner.execute(() -> frame.model().selectedIndex())).isEqualTo(row);
        assertThat(GuiActionRunner.execute(() -> frame.histogram().routeLabel())).isEqualTo(r.label());
        assertThat(GuiActionRunner.execute(() -> frame.histogram().title())).isEqualTo("Route " + r.label());
        org.jfree.data.statistics.HistogramDataset ds = GuiActionRunner.execute(() -> frame.histogram().dataset());
        long finite = r.simulation().samples().stream().filter(x -> !x.isCut()).count();
        assertThat(finite).as("blocks with a detour on route B").isGreaterThan(10);
        int total = 0;
        for (int i = 0; i < ds.getItemCount(0); i++) {
            total += ds.getY(0, i).intValue();
        }
        assertThat(total).as("blocks counted in the histogram").isEqualTo(finite);
        assertThat(HistogramPanel.tooltip(56, 0.46, 0.92)).isEqualTo("56 roadblocks with a detour of +0.5 to +0.9 min");
        // a click on route C where no other route runs selects it
        java.util.List<PlannedRoute> all = GuiActionRunner.execute(() -> frame.model().routes());
        LatLon onC = pointOnlyOn(all, 2);
        clickMap(onC);
        assertThat(GuiActionRunner.execute(() -> frame.model().selectedIndex())).isEqualTo(2);
        window.table("routeTable").requireSelectedRows(2);
        GuiTestSupport.screenshot(frame, "05-histogram-selected-route");
    }

    @Test
    @Order(70)
    void clickingASamplePointShowsItsDetourAndPenalty() {
        PlannedRoute r = GuiActionRunner.execute(() -> frame.model().selectedRoute());
        SimulationView.Sample worst = r.simulation().samples().stream().filter(x -> !x.isCut())
                .max(java.util.Comparator.comparingDouble(SimulationView.Sample::penaltyS)).orElseThrow();
        clickMap(new LatLon(worst.lat(), worst.lon()));
        SimulationView.Sample shown = GuiActionRunner.execute(() -> frame.markersLayer().sample());
        assertThat(shown).isNotNull();
        assertThat(shown.penaltyS()).isCloseTo(worst.penaltyS(), within(1e-9));
        assertThat(GuiActionRunner.execute(() -> frame.detailsText()))
                .contains("Penalty " + Math.round(worst.penaltyS()) + " s");
        GuiTestSupport.screenshot(frame, "06-sample-detour");
    }

    @Test
    @Order(80)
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
        assertThat(window.label("hintStrip").text()).startsWith("Editing: drag a checkpoint");
        // the route is searched again through the moved checkpoint while editing, off the event thread
        GuiTestSupport.await("the live route through the moved checkpoint", 60_000, () -> {
            double[][] pv = frame.routeEditor().previewLine();
            return pv != null && !java.util.Arrays.equals(pv[0], line[0]);
        });
        GuiTestSupport.screenshot(frame, "07-editing-checkpoints");
        // undo returns the checkpoints before the drag, redo the dragged ones
        ctrl(java.awt.event.KeyEvent.VK_Z);
        robot.waitForIdle();
        assertThat(GuiActionRunner.execute(() -> frame.routeEditor().checkpoints())).isEqualTo(cps);
        ctrl(java.awt.event.KeyEvent.VK_Y);
        robot.waitForIdle();
        assertThat(GuiActionRunner.execute(() -> frame.routeEditor().checkpoints().get(added))).isEqualTo(moved);
        window.button("saveEdit").click();
        awaitIdle(60_000);
        PlannedRoute after = GuiActionRunner.execute(() -> frame.model().routes().get(0));
        assertThat(after.checkpoints()).hasSize(cps.size()).contains(moved);
        assertThat(after.lengthM()).isGreaterThan(before.lengthM() + 100);
        assertThat(after.simulation()).as("an edited route needs a new simulation").isNull();
        assertThat(after.robustness()).as("robustness index of the edited route").isNotNull();
        assertThat(GuiActionRunner.execute(() -> frame.routeEditor().isActive())).isFalse();
        GuiTestSupport.screenshot(frame, "08-route-edited");
        // the saved edit is one step of the route list: undo gives the route before the edit back
        window.menuItem("routesMenu").click();
        window.menuItem("undo").click();
        assertThat(GuiActionRunner.execute(() -> frame.model().routes().get(0))).isSameAs(before);
        window.menuItem("routesMenu").click();
        window.menuItem("redo").click();
        assertThat(GuiActionRunner.execute(() -> frame.model().routes().get(0))).isSameAs(after);
    }

    @Test
    @Order(90)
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
    @Order(100)
    void drawingANewRouteByClickingCheckpointsAddsItToTheList() {
        int n = window.table("routeTable").rowCount();
        // a drawn route that runs exactly like a listed one is refused
        PlannedRoute b = GuiActionRunner.execute(() -> frame.model().routes().get(1));
        window.button("drawRoute").click();
        GuiActionRunner.execute(() -> b.checkpoints().forEach(frame.routeEditor()::append));
        window.button("saveEdit").click();
        org.assertj.swing.fixture.JOptionPaneFixture same = org.assertj.swing.finder.JOptionPaneFinder
                .findOptionPane().withTimeout(60_000).using(robot);
        assertThat(same.target().getMessage().toString().replaceAll("\\s+", " "))
                .contains("runs exactly like route B");
        javax.swing.JButton ok = same.okButton().target();
        GuiActionRunner.execute(() -> ok.doClick(0));
        awaitIdle(10_000);
        window.table("routeTable").requireRowCount(n);
        window.button("cancelEdit").click();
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
        // rename, a refused name, delete from the menu, and undo of the delete
        assertThat(GuiActionRunner.execute(() -> frame.routeEdits().rename(n, "A"))).isEqualTo(
                "Route A exists already: pick another name.");
        assertThat(GuiActionRunner.execute(() -> frame.routeEdits().rename(n, " Scout "))).isNull();
        window.table("routeTable").requireCellValue(org.assertj.swing.data.TableCell.row(n).column(1), "Scout");
        window.menuItem("routesMenu").click();
        window.menuItem("deleteRoute").click();
        window.table("routeTable").requireRowCount(n);
        window.menuItem("routesMenu").click();
        window.menuItem("undo").click();
        window.table("routeTable").requireRowCount(n + 1);
        assertThat(GuiActionRunner.execute(() -> frame.model().routes().get(n).label())).isEqualTo("Scout");
    }

    /** Every title and every cell of the route list fits its column: no "Succ..." or "11.9 ..." */
    private void assertNoCellOrTitleCut() {
        javax.swing.JTable t = window.table("routeTable").target();
        java.util.List<String> cut = GuiActionRunner.execute(() -> {
            java.util.List<String> out = new java.util.ArrayList<>();
            for (int c = 1; c < t.getColumnCount(); c++) {
                int w = t.getColumnModel().getColumn(c).getWidth();
                int title = t.getTableHeader().getDefaultRenderer().getTableCellRendererComponent(t,
                        t.getColumnName(c), false, false, -1, c).getPreferredSize().width;
                if (title > w) {
                    out.add("title " + t.getColumnName(c) + " (" + title + " px in " + w + ")");
                }
                for (int r = 0; r < t.getRowCount(); r++) {
                    int cell = t.prepareRenderer(t.getCellRenderer(r, c), r, c).getPreferredSize().width;
                    if (cell > w) {
                        out.add("row " + r + " " + t.getValueAt(r, c) + " (" + cell + " px in " + w + ")");
                    }
                }
            }
            return out;
        });
        assertThat(cut).as("cut titles or cells of the route list").isEmpty();
    }

    /** @return the conditions weighting of the window's conditions over the test's own copy of the graph */
    private org.robustroute.robustness.ConditionsWeighting referenceWeighting() {
        org.robustroute.robustness.Conditions c = GuiActionRunner.execute(() -> frame.conditions());
        return new org.robustroute.robustness.ConditionsWeighting(graph, RoadConfig.load(
                new org.robustroute.graph.ConfigSource(config)), c);
    }

    /** @return the default route of START to DESTINATION by the rule of {@code route --weather} */
    private org.robustroute.robustness.index.RobustEnoughRoute.Choice referenceChoice() {
        org.robustroute.robustness.ConditionsWeighting cw = referenceWeighting();
        LocationIndex index = new LocationIndex(graph);
        double maxM = org.robustroute.graph.routing.RoutingConfig.load(new org.robustroute.graph.ConfigSource(config))
                .snapMaxDistanceM();
        java.util.function.IntPredicate open = e -> cw.weight(e) < Double.POSITIVE_INFINITY;
        return org.robustroute.robustness.index.RobustEnoughRoute.choose(cw,
                index.snap(START.lat(), START.lon(), maxM, open),
                index.snap(DESTINATION.lat(), DESTINATION.lon(), maxM, open));
    }

    /** @return a point of route i at least 40 px (in the current view) from every other route */
    private LatLon pointOnlyOn(java.util.List<PlannedRoute> routes, int i) {
        org.robustroute.app.gui.map.MapViewState s = GuiActionRunner.execute(() -> frame.viewState());
        double[][] l = routes.get(i).path().polyline();
        for (int k = l[0].length / 4; k < l[0].length; k++) {
            Point2D.Double p = s.toScreen(l[0][k], l[1][k]);
            boolean alone = p.x > 20 && p.y > 20 && p.x < s.width() - 20 && p.y < s.height() - 20;
            for (int j = 0; alone && j < routes.size(); j++) {
                double[][] o = routes.get(j).path().polyline();
                for (int m = 0; alone && j != i && m < o[0].length; m++) {
                    alone = s.toScreen(o[0][m], o[1][m]).distance(p) > 40;
                }
            }
            if (alone) {
                return new LatLon(l[0][k], l[1][k]);
            }
        }
        throw new AssertionError("route " + routes.get(i).label() + " has no point away from the others");
    }

    private boolean terrainGraphLayerVisible() {
        return GuiActionRunner.execute(() -> frame.mapView().layers().stream()
                .filter(l -> l.name().equals("Terrain graph")).findFirst().orElseThrow().isVisible());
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
    @Order(110)
    void changingTheWeatherValidatesEachFieldReplansAndMarksSimulationsStale() {
        java.util.List<String> before = tableRows();
        assertThat(before).anyMatch(r -> r.contains("| +") && !r.contains("stale"));
        assertThat(GuiActionRunner.execute(() -> frame.conditions().weather().name())).isEqualTo("dry-summer");
        window.button("weatherButton").click();
        // the presets are read in the background before the dialog opens
        org.assertj.swing.fixture.DialogFixture dialog = window.dialog("weatherDialog",
                org.assertj.swing.timing.Timeout.timeout(30_000));
        dialog.textBox("weather.rain_24h_mm").deleteText().enterText("lots");
        dialog.label("weather.rain_24h_mm.error").requireText("'lots' is not a number");
        dialog.textBox("weather.season_moisture_pct").deleteText().enterText("140");
        assertThat(dialog.label("weather.season_moisture_pct.error").text()).startsWith("outside the allowed range");
        press(dialog.button("weatherOk"));
        dialog.requireVisible();  // OK refuses while a field is wrong
        GuiTestSupport.screenshot(dialog.target(), "09-weather-dialog-validation");
        dialog.comboBox("weatherPreset").selectItem("after-rain");
        dialog.label("weather.rain_24h_mm.error").requireText(" ");
        dialog.textBox("weather.rain_24h_mm").requireText("15");
        press(dialog.button("weatherOk"));
        awaitIdle(60_000);
        assertThat(GuiActionRunner.execute(() -> frame.conditions().weather().name())).isEqualTo("after-rain");
        java.util.List<String> after = tableRows();
        assertThat(after).isNotEqualTo(before);
        assertThat(after).anyMatch(r -> r.contains("stale: +"));
        assertNoCellOrTitleCut();  // "stale: +2.4 min, 4 cut" too
        assertThat(window.label("conditionsLabel").text()).contains("after-rain");
        // undo puts the dry summer back with the routes as they were, simulations current; redo the rain again
        menu("undo");
        assertThat(GuiActionRunner.execute(() -> frame.conditions().weather().name())).isEqualTo("dry-summer");
        assertThat(tableRows()).isEqualTo(before);
        assertThat(window.label("conditionsLabel").text()).contains("dry-summer");
        menu("redo");
        awaitIdle(60_000);
        assertThat(GuiActionRunner.execute(() -> frame.conditions().weather().name())).isEqualTo("after-rain");
        assertThat(tableRows()).isEqualTo(after);
        GuiTestSupport.screenshot(frame, "10-weather-changed-routes-stale");
    }

    @Test
    @Order(120)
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
        // undo takes the area away with the route around it; redo puts both back
        menu("undo");
        assertThat(GuiActionRunner.execute(() -> frame.conditions().threats().zones())).isEmpty();
        assertThat(GuiActionRunner.execute(() -> frame.model().routes().get(0))).isSameAs(before);
        menu("redo");
        assertThat(GuiActionRunner.execute(() -> frame.conditions().threats().zones())).hasSize(1);
        assertThat(GuiActionRunner.execute(() -> frame.model().routes().get(0))).isSameAs(after);
        // a point threat: the dialog checks its fields
        window.toggleButton("placeThreat").click();
        clickMap(new LatLon(line[0][line[0].length * 7 / 10], line[1][line[0].length * 7 / 10]));
        org.assertj.swing.fixture.DialogFixture td = window.dialog("threatDialog");
        td.comboBox("threatKind").selectItem("radar, full risk inside the range");
        td.textBox("threatRange").deleteText().enterText("far");
        press(td.button("threatOk"));
        // the dialog validates on the event thread after the click: wait for its message rather than race it
        org.assertj.swing.timing.Pause.pause(new org.assertj.swing.timing.Condition("threat error shown") {
            @Override
            public boolean test() {
                return GuiActionRunner.execute(() -> !td.label("threatError").target().getText().isBlank());
            }
        }, 10_000);
        td.label("threatError").requireText("range 'far' is not a number");
        td.textBox("threatRange").deleteText().enterText("800");
        press(td.button("threatOk"));
        awaitIdle(60_000);
        assertThat(GuiActionRunner.execute(() -> frame.conditions().threats().points())).hasSize(1)
                .allMatch(t -> t.rangeM() == 800)
                .allMatch(t -> t.kind() == org.robustroute.robustness.exposure.ThreatKind.RADAR);
        menu("undo");
        assertThat(GuiActionRunner.execute(() -> frame.conditions().threats().points())).isEmpty();
        assertThat(GuiActionRunner.execute(() -> frame.conditions().threats().zones())).hasSize(1);
        menu("redo");
        awaitIdle(60_000);
        assertThat(GuiActionRunner.execute(() -> frame.conditions().threats().points())).hasSize(1);
        GuiTestSupport.screenshot(frame, "11-no-go-area-and-threat");
    }

    @Test
    @Order(130)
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
    @Order(140)
    void exportsWriteRoutesAsGeoJsonAndGpxAndTheHistogramAsPng() throws Exception {
        Path geo = tmp.resolve("routes.geojson");
        Path gpx = tmp.resolve("routes.gpx");
        Path png = tmp.resolve("histogram.png");
        GuiActionRunner.execute(() -> {
            frame.export(ExportService.Kind.GEOJSON, geo);
            frame.export(ExportService.Kind.GPX, gpx);
            frame.export(ExportService.Kind.HISTOGRAM, png);
        });
        awaitIdle(30_000);
        // the report needs a current simulation: the no-go area made the last one stale
        assertThat(org.assertj.core.api.Assertions.catchThrowable(() -> GuiActionRunner.execute(() ->
                frame.export(ExportService.Kind.REPORT, tmp.resolve("stale.json")))))
                .hasMessageContaining("press Simulate all routes");
        window.button("simulate").click();
        awaitIdle(120_000);
        Path report = tmp.resolve("report.json");
        Path csv = tmp.resolve("report.csv");
        Path penalties = tmp.resolve("penalties.geojson");
        GuiActionRunner.execute(() -> {
            frame.export(ExportService.Kind.REPORT, report);
            frame.export(ExportService.Kind.CSV, csv);
            frame.export(ExportService.Kind.PENALTIES, penalties);
        });
        awaitIdle(30_000);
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
    @Order(200)
    void savingAndReopeningAPlanGivesTheSameRoutesAndPenalties() throws Exception {
        java.util.List<PlannedRoute> saved = GuiActionRunner.execute(() -> frame.model().routes());
        assertThat(saved).allMatch(r -> r.simulation() != null && !r.stale());
        assertThat(GuiActionRunner.execute(() -> frame.plans().isDirty())).isTrue();
        Path plan = tmp.resolve("bayreuth.rrplan");
        GuiActionRunner.execute(() -> frame.savePlan(plan));
        awaitIdle(30_000);
        assertThat(GuiActionRunner.execute(() -> frame.plans().isDirty())).as("dirty after saving").isFalse();
        String json = java.nio.file.Files.readString(plan);
        assertThat(json).contains("\"format\" : \"robustroute-plan\"").contains("\"version\" : 2")
                // no settings chosen in the dialog yet: those of config/simulation.yaml (a block every 50 m)
                .contains("\"spacing_m\" : 50.0")
                .contains("\"sha256\" : \"" + sha256(graphFile) + "\"");
        // a change (the threats cleared: routes re-planned, simulations stale), then the plan again
        window.button("clearThreats").click();
        awaitIdle(60_000);
        assertThat(GuiActionRunner.execute(() -> frame.conditions().threats().zones())).isEmpty();
        SwingUtilities.invokeLater(() -> frame.openPlan(plan));  // the question is modal: do not wait for it
        answerUnsavedChanges(PlanController.DISCARD);
        awaitIdle(180_000);
        java.util.List<PlannedRoute> reopened = GuiActionRunner.execute(() -> frame.model().routes());
        assertThat(reopened).hasSameSizeAs(saved);
        for (int i = 0; i < saved.size(); i++) {
            PlannedRoute a = saved.get(i);
            PlannedRoute b = reopened.get(i);
            assertThat(b.label()).isEqualTo(a.label());
            assertThat(b.checkpoints()).isEqualTo(a.checkpoints());
            assertThat(b.path().edges()).as("edges of route " + a.label()).isEqualTo(a.path().edges());
            assertThat(b.timeS()).isCloseTo(a.timeS(), within(1e-6));
            assertThat(b.simulation()).as("simulation of route " + a.label() + " run again").isNotNull();
            assertThat(b.simulation().samples()).hasSameSizeAs(a.simulation().samples());
            for (int k = 0; k < a.simulation().samples().size(); k++) {
                assertThat(b.simulation().samples().get(k).penaltyS()).as("penalty " + k + " of " + a.label())
                        .isEqualTo(a.simulation().samples().get(k).penaltyS());
            }
        }
        assertThat(GuiActionRunner.execute(() -> frame.conditions().threats().zones())).hasSize(1);
        assertThat(GuiActionRunner.execute(() -> frame.conditions().threats().points())).hasSize(1);
        assertThat(GuiActionRunner.execute(() -> frame.plans().isDirty())).as("dirty after opening").isFalse();
        GuiTestSupport.screenshot(frame, "16-plan-reopened");
        // the same plan with another checksum: the window says that the graph changed
        Path changed = tmp.resolve("changed.rrplan");
        java.nio.file.Files.writeString(changed, json.replace(sha256(graphFile), "0".repeat(64)));
        SwingUtilities.invokeLater(() -> frame.openPlan(changed));
        org.assertj.swing.fixture.JOptionPaneFixture pane = org.assertj.swing.finder.JOptionPaneFinder
                .findOptionPane().withTimeout(60_000).using(robot);
        assertThat(pane.target().getMessage().toString().replaceAll("\\s+", " "))
                .contains("changed since the plan was saved")
                .contains(graphFile.getFileName().toString());
        javax.swing.JButton ok = pane.okButton().target();
        GuiActionRunner.execute(() -> ok.doClick(0));
        awaitIdle(180_000);
    }

    private static String sha256(Path file) throws Exception {
        java.security.MessageDigest md = java.security.MessageDigest.getInstance("SHA-256");
        return java.util.HexFormat.of().formatHex(md.digest(java.nio.file.Files.readAllBytes(file)));
    }

    /** Waits for the unsaved-changes question, captures it and presses the named button. */
    private void answerUnsavedChanges(String button) {
        org.assertj.swing.fixture.JOptionPaneFixture pane = org.assertj.swing.finder.JOptionPaneFinder
                .findOptionPane().withTimeout(30_000).using(robot);
        assertThat(pane.target().getMessage().toString()).contains("unsaved changes");
        GuiTestSupport.screenshot(javax.swing.SwingUtilities.getWindowAncestor(pane.target()), "17-unsaved-changes");
        javax.swing.JButton b = pane.buttonWithText(button).target();
        GuiActionRunner.execute(() -> b.doClick(0));
        robot.waitForIdle();
    }

    @Test
    @Order(250)
    void simulationSettingsAreCheckedPerFieldAndUsedByTheNextRun() {
        window.button("simulationSettings").click();
        // config/simulation.yaml is read in the background before the dialog opens
        org.assertj.swing.fixture.DialogFixture d = window.dialog("simulationDialog",
                org.assertj.swing.timing.Timeout.timeout(30_000));
        d.textBox("simulation.spacing_m").deleteText().enterText("wide");
        d.label("simulation.spacing_m.error").requireText("'wide' is not a number");
        d.textBox("simulation.radius_m").deleteText().enterText("-5");
        d.label("simulation.radius_m.error").requireText("use a distance >= 0");
        d.textBox("simulation.random_points").deleteText().enterText("2.5");
        d.label("simulation.random_points.error").requireText("'2.5' is not a whole number");
        // pressed on the event thread: robot clicks on a dialog need a focus Xvfb may not give
        javax.swing.JButton ok = (javax.swing.JButton) d.button("simulationOk").target();
        GuiActionRunner.execute(() -> ok.doClick(0));
        d.requireVisible();  // OK refuses while a field is wrong
        GuiTestSupport.screenshot(d.target(), "18-simulation-settings-validation");
        d.textBox("simulation.spacing_m").deleteText().enterText("100");
        d.textBox("simulation.radius_m").deleteText().enterText("30");
        d.textBox("simulation.random_points").deleteText().enterText("0");
        d.label("simulation.spacing_m.error").requireText(" ");
        GuiActionRunner.execute(() -> ok.doClick(0));
        d.requireNotVisible();
        assertThat(GuiActionRunner.execute(() -> frame.simulationPanel().settingsOverride().spacingM()))
                .isEqualTo(100.0);
        window.button("simulate").click();
        awaitIdle(120_000);
        for (PlannedRoute r : GuiActionRunner.execute(() -> frame.model().routes())) {
            // one block every 100 m along the route, where config/simulation.yaml says 50
            assertThat((double) r.simulation().samples().size()).as("blocks on route " + r.label())
                    .isCloseTo(r.lengthM() / 100, within(3.0));
        }
        // a plan keeps the settings: saved, other settings put in force, the plan opened again
        Path plan = tmp.resolve("settings.rrplan");
        GuiActionRunner.execute(() -> frame.savePlan(plan));
        awaitIdle(30_000);
        org.robustroute.robustness.sim.SimulationSettings other = GuiActionRunner.execute(() ->
                frame.simulationPanel().settingsOverride().withSpacing(400).withRadius(5));
        GuiActionRunner.execute(() -> frame.simulationPanel().useSettings(other));
        SwingUtilities.invokeLater(() -> frame.openPlan(plan));
        answerUnsavedChanges(PlanController.DISCARD);
        awaitIdle(180_000);
        org.robustroute.robustness.sim.SimulationSettings back = GuiActionRunner.execute(() ->
                frame.simulationPanel().settingsOverride());
        assertThat(back.spacingM()).isEqualTo(100.0);
        assertThat(back.radiusM()).isEqualTo(30.0);
        assertThat(back.randomPoints()).isZero();
        for (PlannedRoute r : GuiActionRunner.execute(() -> frame.model().routes())) {
            // the plan's simulation ran again with its own settings, not the 400 m put in force before opening
            assertThat((double) r.simulation().samples().size()).as("blocks on reopened route " + r.label())
                    .isCloseTo(r.lengthM() / 100, within(3.0));
        }
    }

    @Test
    @Order(300)
    void wizardAsksBeforeReplacingThePlanThenBuildsTheMergedGraphAndOpensIt() {
        // an unsaved change: the wizard's new graph would throw it away
        // (set directly: after the dialogs Xvfb may leave the window without keyboard focus for a text field)
        GuiActionRunner.execute(() -> frame.model().setStart(new LatLon(49.9960, 11.4940)));
        assertThat(GuiActionRunner.execute(() -> frame.plans().isDirty())).isTrue();
        PreprocessWizard wizard = GuiActionRunner.execute(() -> frame.openWizard());
        org.assertj.swing.fixture.DialogFixture d = new org.assertj.swing.fixture.DialogFixture(robot, wizard);
        Path out = tmp.resolve("north-bayreuth-terrain.rrg");
        org.robustroute.graph.BBox area = new org.robustroute.graph.BBox(11.4807, 49.9721, 11.6053, 50.0470);
        GuiActionRunner.execute(() -> wizard.fill(GuiTestSupport.data("north-bayreuth.osm.pbf"),
                GuiTestSupport.data("north-bayreuth_srtm3_dem.tif"),
                GuiTestSupport.data("north-bayreuth_landclass_las.tif"), 100, area, out));
        d.textBox("wizardSpacing").deleteText().enterText("ten");
        press(d.button("wizardRun"));
        assertThat(GuiActionRunner.execute(wizard::errorText)).isEqualTo(
                "grid spacing 'ten' is not a number: type metres, for example 20");
        d.textBox("wizardSpacing").deleteText().enterText("100");
        press(d.button("wizardRun"));
        robot.waitForIdle();
        GuiTestSupport.await("the wizard to finish", 180_000, () -> !wizard.taskPanel().isBusy());
        answerUnsavedChanges(PlanController.DISCARD);
        awaitIdle(120_000);
        assertThat(GuiActionRunner.execute(wizard::summaryText)).isNotBlank();
        GuiTestSupport.screenshot(wizard, "12-wizard-done");
        Graph merged = GuiActionRunner.execute(() -> frame.model().graph());
        assertThat(merged.countEdges(org.robustroute.graph.EdgeKind.TERRAIN)).isGreaterThan(1000);
        assertThat(merged.countEdges(org.robustroute.graph.EdgeKind.LINK)).isGreaterThan(0);
        // the wizard stores the terrain as the implicit grid (issue 12), so the window plans on generated edges
        assertThat(merged.terrainCells()).as("terrain grid of the wizard's graph").isNotNull();
        assertThat(merged.explicitEdgeCount()).isLessThan(merged.liveEdgeCount());
        assertThat(java.nio.file.Files.exists(out)).isTrue();
        press(d.button("wizardClose"));
        java.util.List<String> layers = GuiActionRunner.execute(() -> frame.mapView().layers().stream()
                .map(org.robustroute.app.gui.map.MapLayer::name).toList());
        assertThat(layers).startsWith("Hillshade", "Land classes", "Roads", "Terrain graph");
        GuiActionRunner.execute(() -> frame.mapView().zoomHome());
        GuiTestSupport.screenshot(frame, "13-merged-graph-hillshade-land-classes");
        assertThat(terrainGraphLayerVisible()).as("terrain graph layer before the switch").isFalse();
        window.menuItem("viewMenu").click();
        window.menuItem("layersMenu").click();
        window.menuItem("layer.Terrain graph").click();
        assertThat(terrainGraphLayerVisible()).as("terrain graph layer after the switch").isTrue();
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
        java.util.List<PlannedRoute> routes = GuiActionRunner.execute(() -> frame.model().routes());
        window.table("routeTable").requireRowCount(routes.size());
        assertThat(routes.size()).as("routes on the merged graph").isEqualTo(MERGED_ROUTES);
        assertThat(routes.get(0).path().graph()).as("planned on the graph the wizard built").isSameAs(merged);
        window.checkBox("penaltyToggle").requireNotSelected();
        window.menuItem("viewMenu").click();
        window.menuItem("layersMenu").click();
        window.menuItem("layer.Terrain graph").click();
        assertThat(terrainGraphLayerVisible()).as("terrain graph layer switched off again").isFalse();
        GuiTestSupport.screenshot(frame, "15-routes-on-merged-graph");
    }
}
