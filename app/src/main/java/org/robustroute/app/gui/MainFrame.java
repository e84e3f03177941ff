package org.robustroute.app.gui;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Dimension;
import java.nio.file.Path;
import java.util.function.Function;
import java.util.logging.Logger;
import javax.swing.BorderFactory;
import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JSplitPane;
import javax.swing.SwingUtilities;
import javax.swing.WindowConstants;
import org.robustroute.app.gui.layer.LegendLayer;
import org.robustroute.app.gui.layer.MarkersLayer;
import org.robustroute.app.gui.layer.RoadsLayer;
import org.robustroute.app.gui.layer.RoutesLayer;
import org.robustroute.app.gui.layer.TerrainGraphLayer;
import org.robustroute.app.gui.layer.ThreatsLayer;
import org.robustroute.app.gui.map.MapLayer;
import org.robustroute.app.gui.map.MapMover;
import org.robustroute.app.gui.map.MapView;
import org.robustroute.app.gui.map.MapViewState;
import org.robustroute.graph.BBox;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphFile;
import org.robustroute.graph.index.LocationIndex;
import org.robustroute.robustness.Conditions;

/**
 * The main window: map in the centre, the planning panel on the left, status bar with cursor coordinates and the
 * running task at the bottom. It wires the pieces together and opens graphs; the planning panel, the simulation
 * panel, the conditions controller, the map clicks, the menu actions and the export service do the rest. Long
 * work goes through {@link BackgroundTask}.
 */
public final class MainFrame extends JFrame {
    private static final long serialVersionUID = 1L;
    private static final Logger LOG = Logger.getLogger(MainFrame.class.getName());

    private final transient ConfigSource config;
    private final transient Function<Graph, LocationIndex> lookupFactory;
    private final transient RecentFiles recent;
    private final transient PlanningModel model = new PlanningModel();
    private final MapView map = new MapView();
    private final TaskPanel tasks = new TaskPanel();
    private final JLabel cursorLabel = new JLabel(" ");
    private final JLabel conditionsLabel = new JLabel(" ");
    private final HintStrip hints = new HintStrip();
    private final transient RoutesLayer routesLayer;
    private final transient MarkersLayer markersLayer;
    private final transient ThreatsLayer threatsLayer;
    private final transient LegendLayer legendLayer;
    private final transient TerrainLayers terrain;
    private final transient ConditionsController conditions;
    private final transient RouteEditor editor;
    private final transient RouteEditActions edits;
    private final transient MenuActions menus;
    private final transient ExportService exports;
    private final transient PlanController plans;
    private transient Path graphFile;
    private transient String graphSha256;
    private final SimulationPanel simulation;
    private final PlanningPanel planning;

    /**
     * @param config        where the configuration files come from
     * @param lookupFactory builds the spatial index of a graph (called off the event thread)
     * @param recent        the recent files store
     */
    public MainFrame(ConfigSource config, Function<Graph, LocationIndex> lookupFactory, RecentFiles recent) {
        super("RobustRoute");
        this.config = config;
        this.lookupFactory = lookupFactory;
        this.recent = recent;
        setName("mainFrame");
        setDefaultCloseOperation(WindowConstants.DO_NOTHING_ON_CLOSE);
        map.setName("mapView");
        MapMover mover = MapMover.install(map);
        UndoHistory history = new UndoHistory(model);
        conditions = new ConditionsController(this, config, model, tasks, history);
        routesLayer = new RoutesLayer(model);
        threatsLayer = new ThreatsLayer(() -> conditions.conditions() == null ? null
                : conditions.conditions().threats());
        markersLayer = new MarkersLayer(model);
        legendLayer = new LegendLayer(model, routesLayer, map::layers);
        terrain = new TerrainLayers(map, tasks, this);
        simulation = new SimulationPanel(model, conditions, routesLayer, tasks);
        edits = new RouteEditActions(model, conditions, tasks, () -> this, history);
        editor = new RouteEditor(map, markersLayer, edits::editorChanged);
        MapClicks clicks = new MapClicks(map, mover, model, conditions, history, markersLayer, threatsLayer, editor,
                this::showDetailsText);
        planning = new PlanningPanel(model, conditions, history, clicks, edits, simulation, tasks,
                this::zoomToRoutes);
        edits.addActiveListener(on -> {
            if (on) {
                clicks.setMode(MapClicks.ClickMode.NONE);
            }
            hints.show(clicks.mode(), editor.isActive() && !editor.isDrawing(),
                    editor.isActive() && editor.isDrawing());
        });
        clicks.addModeListener(m -> hints.show(m, editor.isActive() && !editor.isDrawing(),
                editor.isActive() && editor.isDrawing()));
        edits.attach(editor);
        planning.onShowOnMap(p -> map.setState(MapViewState.of(p.lat(), p.lon(),
                Math.min(map.state().scale(), SHOW_ON_MAP_SCALE), map.getWidth(), map.getHeight())));
        exports = new ExportService(this, model, tasks, simulation.histogram(), simulation::lastRun,
                conditions::describe);
        plans = new PlanController(this, model, conditions, simulation, tasks, recent.plans(), lookupFactory);
        menus = new MenuActions(this, map, recent, plans);
        plans.onRecentChanged(menus::refreshRecent);
        setJMenuBar(menus.build(exports, simulation, conditions, planning, edits));
        addWindowListener(new java.awt.event.WindowAdapter() {
            @Override
            public void windowClosing(java.awt.event.WindowEvent e) {
                exit();
            }
        });
        terrain.onLayersChanged(menus::rebuildLayers);
        clicks.install(cursorLabel);
        // Esc leaves what the map is doing: an edit (as Cancel), a pick, a threat or a no-go area being drawn
        MenuActions.onEscape(getRootPane(), () -> {
            if (editor.isActive()) {
                edits.cancel();
            } else {
                clicks.startNoGo(false);
            }
        });
        layOut();
        model.addListener(c -> {
            if (c != PlanningModel.Change.ENDPOINTS) {
                markersLayer.setSample(null, "");
            }
        });
        conditions.addListener(() -> {
            updateConditionsLabel();
            threatsLayer.refresh();
        });
        updateConditionsLabel();
        setSize(1400, 900);
    }

    private void showDetailsText(String text) {
        planning.setDetails(text);
    }

    private void layOut() {
        JPanel status = new JPanel(new BorderLayout(12, 0));
        status.setBorder(BorderFactory.createMatteBorder(1, 0, 0, 0, new Color(0xCCCCCC)));
        cursorLabel.setName("cursorLabel");
        cursorLabel.setPreferredSize(new Dimension(330, 20));
        conditionsLabel.setName("conditionsLabel");
        status.add(cursorLabel, BorderLayout.WEST);
        status.add(conditionsLabel, BorderLayout.CENTER);
        status.add(tasks, BorderLayout.EAST);
        JPanel westTop = new JPanel(new BorderLayout());
        westTop.add(planning, BorderLayout.NORTH);
        JScrollPane westScroll = new JScrollPane(westTop, JScrollPane.VERTICAL_SCROLLBAR_AS_NEEDED,
                JScrollPane.HORIZONTAL_SCROLLBAR_NEVER);
        westScroll.setBorder(null);
        westScroll.setMinimumSize(new Dimension(340, 200));
        JPanel mapPane = new JPanel(new BorderLayout());
        mapPane.add(hints, BorderLayout.NORTH);
        mapPane.add(map, BorderLayout.CENTER);
        JSplitPane split = new JSplitPane(JSplitPane.HORIZONTAL_SPLIT, westScroll, mapPane);
        split.setDividerLocation(520);  // room for every column of the route list
        MenuActions.freeHomeKey(split);
        getContentPane().add(split, BorderLayout.CENTER);
        getContentPane().add(status, BorderLayout.SOUTH);
    }

    private void updateConditionsLabel() {
        conditionsLabel.setText("Planning: " + conditions.describe());
    }

    // ---------------------------------------------------------------- graphs and rasters

    /** Closes the window after the unsaved-changes question (File > Exit and the window's close box). */
    void exit() {
        plans.confirmThen("Close RobustRoute", this::dispose);
    }

    /** Loads a graph file in the background and shows it. Call on the event thread. */
    public void openGraph(Path file) {
        BackgroundTask.start("Opening " + file.getFileName(), p -> {
            p.update("reading " + file.getFileName(), -1, -1);
            Graph g = GraphFile.read(file);
            p.update("indexing edges", -1, -1);
            LocationIndex lookup = lookupFactory.apply(g);
            p.update("checksum", -1, -1);
            return new Loaded(g, lookup, org.robustroute.graph.util.Checksums.sha256(file, "graph file"));
        }, l -> {
            recent.add(file);
            menus.refreshRecent();
            showGraph(l.graph, l.lookup, file, l.sha256);
        }, null, this, tasks);
    }

    /** Indexes an in-memory graph in the background and shows it (a plan of it cannot be saved). */
    public void openGraph(Graph g, String name) {
        BackgroundTask.start("Indexing " + name, p -> new Loaded(g, lookupFactory.apply(g), null),
                l -> showGraph(l.graph, l.lookup, name, null, null), null, this, tasks);
    }

    private record Loaded(Graph graph, LocationIndex lookup, String sha256) {
    }

    /** Opens a plan file in the background (after the unsaved-changes question). */
    public void openPlan(Path file) {
        plans.confirmThen("Open a plan", () -> plans.open(file));
    }

    /** Saves the plan to the file in the background (File > Save plan as, without the dialog). */
    public void savePlan(Path file) {
        plans.write(file, () -> { });
    }

    /** @return the plan controller (tests read whether there are unsaved changes) */
    PlanController plans() {
        return plans;
    }

    /** @return the graph file shown, absolute, or null for an in-memory graph */
    Path graphFile() {
        return graphFile;
    }

    /** @return SHA-256 of the graph file shown (lower-case hex), or null */
    String graphSha256() {
        return graphSha256;
    }

    /** Shows a graph read from a file with its checksum; a plan refers to both. */
    void showGraph(Graph g, LocationIndex lookup, Path file, String sha256) {
        showGraph(g, lookup, file.getFileName().toString(), file.toAbsolutePath().normalize(), sha256);
    }

    private void showGraph(Graph g, LocationIndex lookup, String name, Path file, String sha256) {
        graphFile = file;
        graphSha256 = sha256;
        for (MapLayer l : map.layers()) {
            map.removeLayer(l);
        }
        terrain.addTo(map);
        map.addLayer(new RoadsLayer(g, lookup));
        map.addLayer(new TerrainGraphLayer(g, lookup));
        map.addLayer(routesLayer);
        map.addLayer(threatsLayer);
        map.addLayer(markersLayer);
        map.addLayer(legendLayer);
        menus.rebuildLayers();
        model.setGraph(g, lookup, name);
        setTitle("RobustRoute - " + name);
        map.setHome(g.bounds());
        SwingUtilities.invokeLater(map::zoomHome);
        LOG.info("showing graph " + name + ": " + g.liveNodeCount() + " nodes, " + g.liveEdgeCount() + " edges");
    }

    /**
     * Opens the rasters in the background and shows them as the hillshade and land-class layers under the roads.
     *
     * @param dem     elevation raster, or null to keep the current one
     * @param classes land-class raster (LAS codes), or null to keep the current one
     */
    public void showRasters(Path dem, Path classes) {
        terrain.show(dem, classes);
    }

    /** Opens the preprocessing wizard; its result is opened when it finishes. */
    public PreprocessWizard openWizard() {
        // asked after the wizard's task has ended, so that its window shows the result behind the question
        PreprocessWizard w = new PreprocessWizard(this, config, r -> SwingUtilities.invokeLater(() ->
                plans.confirmThen("Open the new graph", () -> {
                    openGraph(r.output());
                    showRasters(r.dem().isEmpty() ? null : r.dem().get(0),
                            r.classes().isEmpty() ? null : r.classes().get(0));
                })));
        w.setVisible(true);
        return w;
    }

    /** Projected metres per pixel a "show on map" link zooms in to at most. */
    static final double SHOW_ON_MAP_SCALE = 3;

    /** Pixels kept around the routes when zooming to them: a pin stands this tall above its point. */
    static final int ROUTES_MARGIN_PX = 40;

    /** Zooms the map to the listed routes with the start and destination pins. */
    void zoomToRoutes() {
        BBox b = model.routesBounds();
        if (!b.isEmpty()) {
            map.zoomTo(b, ROUTES_MARGIN_PX);
        }
    }

    // ---------------------------------------------------------------- for tests and the demo

    /**
     * Writes an export to the file in the background (the test and the demo's way to the File > Export menu).
     *
     * @throws org.robustroute.graph.DataException at once when there is nothing current to write
     */
    public void export(ExportService.Kind kind, Path file) {
        exports.write(kind, file);
    }

    /** @return the conditions in force, or null when planning plain fastest routes (or still loading them) */
    public Conditions conditions() {
        return conditions.conditions();
    }

    /** @return true once the conditions model, read in the background when the window is built, is in force */
    public boolean conditionsLoaded() {
        return conditions.isLoaded();
    }

    /** Puts new conditions in force; every listed route is re-planned and its simulation marked stale. */
    public void setConditions(Conditions c) {
        conditions.setConditions(c);
    }

    /** Switches the route colours to penalty colours and back. */
    public void setPenaltyMode(boolean on) {
        simulation.setPenaltyMode(on);
    }

    /** @return the planning model (read it on the event thread) */
    public PlanningModel model() {
        return model;
    }

    /** @return the map component */
    public MapView mapView() {
        return map;
    }

    /** @return the histogram of the selected route */
    public HistogramPanel histogram() {
        return simulation.histogram();
    }

    /** @return the simulation controls and per-route progress */
    SimulationPanel simulationPanel() {
        return simulation;
    }

    /** @return the map's legend */
    public LegendLayer legendLayer() {
        return legendLayer;
    }

    /** @return the markers layer (start, destination, checkpoints, clicked sample) */
    public MarkersLayer markersLayer() {
        return markersLayer;
    }

    /** @return the background task strip */
    public TaskPanel taskPanel() {
        return tasks;
    }

    /** @return the current view state */
    public MapViewState viewState() {
        return map.state();
    }

    /** @return the editor's actions: save, undo, delete, rename (tests call them) */
    RouteEditActions routeEdits() {
        return edits;
    }

    /** @return the planning panel */
    PlanningPanel planningPanel() {
        return planning;
    }

    /** @return the route details as the operator reads them (tests read them) */
    String detailsText() {
        return planning.detailsText();
    }

    /** @return the hint line above the map */
    HintStrip hintStrip() {
        return hints;
    }

    /** @return the route editor (tests drive it through the map) */
    public RouteEditor routeEditor() {
        return editor;
    }
}
