package org.robustroute.app.gui;

import org.robustroute.graph.index.LocationIndex;
import org.robustroute.graph.routing.EdgePath;
import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Component;
import java.awt.Dimension;
import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.awt.event.KeyEvent;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.function.Function;
import java.util.logging.Logger;
import javax.swing.BorderFactory;
import javax.swing.ButtonGroup;
import javax.swing.JButton;
import javax.swing.JComboBox;
import javax.swing.JCheckBoxMenuItem;
import javax.swing.JComponent;
import javax.swing.JFileChooser;
import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.JMenu;
import javax.swing.JMenuBar;
import javax.swing.JMenuItem;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JSplitPane;
import javax.swing.JTable;
import javax.swing.JTextArea;
import javax.swing.JTextField;
import javax.swing.JToggleButton;
import javax.swing.KeyStroke;
import javax.swing.ListSelectionModel;
import javax.swing.SwingUtilities;
import javax.swing.WindowConstants;
import javax.swing.filechooser.FileNameExtensionFilter;
import javax.swing.table.DefaultTableCellRenderer;
import org.robustroute.app.gui.layer.MarkersLayer;
import org.robustroute.app.gui.layer.RoadsLayer;
import org.robustroute.app.gui.layer.RoutesLayer;
import org.robustroute.app.gui.layer.TerrainGraphLayer;
import org.robustroute.app.gui.map.LatLon;
import org.robustroute.app.gui.map.MapLayer;
import org.robustroute.app.gui.map.MapMover;
import org.robustroute.app.gui.map.MapView;
import org.robustroute.app.gui.map.MapViewState;
import org.robustroute.graph.BBox;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphFile;
import org.robustroute.graph.routing.RoutingConfig;

/**
 * The main window: map in the centre, planning panel on the left, status bar with cursor coordinates and the
 * running task at the bottom. Long work goes through {@link BackgroundTask}.
 */
public final class MainFrame extends JFrame {
    private static final long serialVersionUID = 1L;
    private static final Logger LOG = Logger.getLogger(MainFrame.class.getName());

    /** What a plain left click on the map does. */
    public enum ClickMode { NONE, START, DESTINATION, THREAT, NO_GO }

    private final transient ConfigSource config;
    private final transient Function<Graph, LocationIndex> lookupFactory;
    private final transient RecentFiles recent;
    private final transient PlanningModel model = new PlanningModel();
    private transient WeightingFactory weightings;
    private final MapView map = new MapView();
    private final transient MapMover mover;
    private final TaskPanel tasks = new TaskPanel();
    private final JLabel cursorLabel = new JLabel(" ");
    private final JLabel conditionsLabel = new JLabel(" ");
    private final JTextField startField = new JTextField(12);
    private final JTextField destinationField = new JTextField(12);
    private final JToggleButton pickStart = new JToggleButton("Pick");
    private final JToggleButton pickDestination = new JToggleButton("Pick");
    private final JButton generate = new JButton("Generate");
    private final RouteTableModel routeTableModel = new RouteTableModel();
    private final JTable routeTable = new JTable(routeTableModel);
    private final JTextArea details = new JTextArea(6, 28);
    private final JMenu layersMenu = new JMenu("Layers");
    private final JMenu recentMenu = new JMenu("Open recent");
    private final JPanel west = new JPanel(new GridBagLayout());
    private transient RoutesLayer routesLayer;
    private transient MarkersLayer markersLayer;
    private transient RouteEditor editor;
    private int editedIndex = -1;
    private final JButton editRoute = new JButton("Edit route");
    private final JButton drawRoute = new JButton("Draw new");
    private final JButton saveEdit = new JButton("Save");
    private final JButton cancelEdit = new JButton("Cancel");
    private final JButton simulate = new JButton("Simulate all routes");
    private final javax.swing.JCheckBox penaltyToggle = new javax.swing.JCheckBox("Penalty colours");
    private final JCheckBoxMenuItem penaltyMenuItem = new JCheckBoxMenuItem("Penalty colours");
    private final SimulationPanel simulationPanel = new SimulationPanel();
    private final HistogramPanel histogram = new HistogramPanel();
    private final JComboBox<String> vehicle = new JComboBox<>();
    private final JButton weatherButton = new JButton("Weather...");
    private final JToggleButton placeThreat = new JToggleButton("Threat");
    private final JToggleButton drawNoGo = new JToggleButton("No-go");
    private final JButton finishNoGo = new JButton("Close");
    private final JButton clearThreats = new JButton("Clear");
    private transient org.robustroute.app.gui.layer.ThreatsLayer threatsLayer;
    private final transient List<LatLon> noGoPoints = new java.util.ArrayList<>();
    private ClickMode clickMode = ClickMode.NONE;
    private int westRow;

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
        this.weightings = initialWeightings(config);
        setName("mainFrame");
        setDefaultCloseOperation(WindowConstants.DISPOSE_ON_CLOSE);
        map.setName("mapView");
        mover = MapMover.install(map);
        buildLayers();
        buildWest();
        setJMenuBar(buildMenus());
        JPanel status = new JPanel(new BorderLayout(12, 0));
        status.setBorder(BorderFactory.createMatteBorder(1, 0, 0, 0, new Color(0xCCCCCC)));
        cursorLabel.setName("cursorLabel");
        cursorLabel.setPreferredSize(new Dimension(330, 20));
        conditionsLabel.setName("conditionsLabel");
        status.add(cursorLabel, BorderLayout.WEST);
        status.add(conditionsLabel, BorderLayout.CENTER);
        status.add(tasks, BorderLayout.EAST);
        JPanel westTop = new JPanel(new BorderLayout());
        westTop.add(west, BorderLayout.NORTH);
        JScrollPane westScroll = new JScrollPane(westTop, JScrollPane.VERTICAL_SCROLLBAR_AS_NEEDED,
                JScrollPane.HORIZONTAL_SCROLLBAR_NEVER);
        westScroll.setBorder(null);
        westScroll.setMinimumSize(new Dimension(340, 200));
        JSplitPane split = new JSplitPane(JSplitPane.HORIZONTAL_SPLIT, westScroll, map);
        split.setDividerLocation(470);
        getContentPane().add(split, BorderLayout.CENTER);
        getContentPane().add(status, BorderLayout.SOUTH);
        installMapMouse();
        editor = new RouteEditor(map, markersLayer, this::editorChanged);
        editorChanged();
        model.addListener(this::modelChanged);
        updateConditionsLabel();
        setSize(1400, 900);
    }

    // ---------------------------------------------------------------- building

    /** The conditions model with the default vehicle and weather; plain fastest routing if it cannot load. */
    private static WeightingFactory initialWeightings(ConfigSource config) {
        try {
            return new ConditionsWeightingFactory(org.robustroute.graph.osm.RoadConfig.load(config),
                    org.robustroute.robustness.Conditions.load(config, null, null, null));
        } catch (org.robustroute.graph.DataException e) {
            LOG.warning("conditions model unavailable, planning plain fastest routes: " + e.getMessage());
            return new FastestWeightingFactory(config);
        }
    }

    private void buildLayers() {
        routesLayer = new RoutesLayer(model);
        threatsLayer = new org.robustroute.app.gui.layer.ThreatsLayer(() -> conditions() == null ? null
                : conditions().threats());
        markersLayer = new MarkersLayer(model);
    }

    private void buildWest() {
        west.setBorder(BorderFactory.createEmptyBorder(8, 8, 8, 8));
        startField.setName("startField");
        destinationField.setName("destinationField");
        pickStart.setName("pickStart");
        pickDestination.setName("pickDestination");
        generate.setName("generate");
        routeTable.setName("routeTable");
        details.setName("routeDetails");
        pickStart.setToolTipText("Then click the map to place the start");
        pickDestination.setToolTipText("Then click the map to place the destination");
        startField.setToolTipText("latitude, longitude in degrees; Enter to apply");
        destinationField.setToolTipText("latitude, longitude in degrees; Enter to apply");
        ButtonGroup picks = new ButtonGroup() {
            private static final long serialVersionUID = 1L;

            @Override
            public void setSelected(javax.swing.ButtonModel m, boolean b) {
                if (!b) {
                    clearSelection();
                } else {
                    super.setSelected(m, b);
                }
            }
        };
        picks.add(pickStart);
        picks.add(pickDestination);
        pickStart.addActionListener(e -> setClickMode(pickStart.isSelected() ? ClickMode.START : ClickMode.NONE));
        pickDestination.addActionListener(e -> setClickMode(pickDestination.isSelected() ? ClickMode.DESTINATION
                : ClickMode.NONE));
        startField.addActionListener(e -> applyTyped(startField, true));
        destinationField.addActionListener(e -> applyTyped(destinationField, false));
        generate.addActionListener(e -> generate());

        addRow(new JLabel("Start"), startField, pickStart);
        addRow(new JLabel("Destination"), destinationField, pickDestination);
        vehicle.setName("vehicle");
        weatherButton.setName("weatherButton");
        for (String v : vehicleNames()) {
            vehicle.addItem(v);
        }
        if (weightings instanceof ConditionsWeightingFactory cf) {
            vehicle.setSelectedItem(cf.conditions().vehicle().name());
        } else {
            vehicle.setEnabled(false);
            weatherButton.setEnabled(false);
        }
        vehicle.addActionListener(e -> chooseVehicle((String) vehicle.getSelectedItem()));
        weatherButton.addActionListener(e -> editWeather());
        addRow(new JLabel("Vehicle"), vehicle, weatherButton);
        placeThreat.setName("placeThreat");
        drawNoGo.setName("drawNoGo");
        finishNoGo.setName("finishNoGo");
        clearThreats.setName("clearThreats");
        placeThreat.setToolTipText("Then click the map where the observer or radar is");
        drawNoGo.setToolTipText("Then click the corners of the area; Close area when done");
        placeThreat.addActionListener(e -> setClickMode(placeThreat.isSelected() ? ClickMode.THREAT : ClickMode.NONE));
        drawNoGo.addActionListener(e -> {
            noGoPoints.clear();
            threatsLayer.setDrawing(noGoPoints);
            setClickMode(drawNoGo.isSelected() ? ClickMode.NO_GO : ClickMode.NONE);
        });
        finishNoGo.addActionListener(e -> finishNoGo());
        clearThreats.addActionListener(e -> {
            if (conditions() != null) {
                setConditions(conditions().withThreats(org.robustroute.robustness.exposure.Threats.NONE));
            }
        });
        JPanel threatRow = new JPanel(new java.awt.GridLayout(1, 4, 4, 0));
        threatRow.add(placeThreat);
        threatRow.add(drawNoGo);
        threatRow.add(finishNoGo);
        threatRow.add(clearThreats);
        boolean hasConditions = weightings instanceof ConditionsWeightingFactory;
        for (JComponent c : new JComponent[]{placeThreat, drawNoGo, finishNoGo, clearThreats}) {
            c.setEnabled(hasConditions);
        }
        addFull(threatRow);
        addFull(generate);
        routeTable.setSelectionMode(ListSelectionModel.SINGLE_SELECTION);
        routeTable.setRowHeight(22);
        routeTable.getColumnModel().getColumn(0).setMaxWidth(22);
        routeTable.setDefaultRenderer(Color.class, new DefaultTableCellRenderer() {
            private static final long serialVersionUID = 1L;

            @Override
            public Component getTableCellRendererComponent(JTable t, Object v, boolean sel, boolean focus, int r,
                                                           int c) {
                super.getTableCellRendererComponent(t, "", sel, focus, r, c);
                setBackground((Color) v);
                return this;
            }
        });
        routeTable.getSelectionModel().addListSelectionListener(e -> {
            if (!e.getValueIsAdjusting()) {
                model.setSelectedIndex(routeTable.getSelectedRow());
            }
        });
        JScrollPane tableScroll = new JScrollPane(routeTable);
        tableScroll.setPreferredSize(new Dimension(340, 150));
        addFull(tableScroll);
        editRoute.setName("editRoute");
        drawRoute.setName("drawRoute");
        saveEdit.setName("saveEdit");
        cancelEdit.setName("cancelEdit");
        editRoute.setToolTipText("Drag checkpoints to move them, right-click to delete, Alt+click on the route to add");
        drawRoute.setToolTipText("Click the map to place checkpoints in order, then Save");
        editRoute.addActionListener(e -> startEdit());
        drawRoute.addActionListener(e -> startDraw());
        saveEdit.addActionListener(e -> saveEdit());
        cancelEdit.addActionListener(e -> cancelEdit());
        JPanel editRow = new JPanel(new java.awt.GridLayout(1, 4, 4, 0));
        editRow.add(editRoute);
        editRow.add(drawRoute);
        editRow.add(saveEdit);
        editRow.add(cancelEdit);
        addFull(editRow);
        simulate.setName("simulate");
        penaltyToggle.setName("penaltyToggle");
        simulate.setToolTipText("Block each point along every listed route in turn and measure the detour");
        simulate.addActionListener(e -> simulate());
        penaltyToggle.addActionListener(e -> setPenaltyMode(penaltyToggle.isSelected()));
        JPanel simRow = new JPanel(new BorderLayout(6, 0));
        simRow.add(simulate, BorderLayout.CENTER);
        simRow.add(penaltyToggle, BorderLayout.EAST);
        addFull(simRow);
        addFull(simulationPanel);
        addFull(histogram);
        details.setEditable(false);
        details.setLineWrap(true);
        details.setWrapStyleWord(true);
        details.setFont(new java.awt.Font(java.awt.Font.MONOSPACED, java.awt.Font.PLAIN, 12));
        addFull(new JScrollPane(details));
    }

    /** Adds a label, a field and a button as one row of the planning panel. */
    void addRow(JComponent label, JComponent field, JComponent button) {
        GridBagConstraints c = new GridBagConstraints();
        c.gridy = westRow++;
        c.insets = new Insets(3, 2, 3, 2);
        c.anchor = GridBagConstraints.WEST;
        west.add(label, c);
        c.fill = GridBagConstraints.HORIZONTAL;
        c.weightx = 1;
        west.add(field, c);
        c.weightx = 0;
        c.fill = GridBagConstraints.NONE;
        west.add(button, c);
    }

    /** Adds a component across the planning panel's width. */
    void addFull(JComponent comp) {
        GridBagConstraints c = new GridBagConstraints();
        c.gridy = westRow++;
        c.gridwidth = 3;
        c.insets = new Insets(4, 2, 4, 2);
        c.fill = GridBagConstraints.BOTH;
        c.weightx = 1;
        west.add(comp, c);
    }

    private JMenuBar buildMenus() {
        JMenuBar bar = new JMenuBar();
        JMenu file = new JMenu("File");
        file.setName("fileMenu");
        JMenuItem open = new JMenuItem("Open graph...");
        open.setName("openGraph");
        open.setAccelerator(KeyStroke.getKeyStroke(KeyEvent.VK_O, java.awt.event.InputEvent.CTRL_DOWN_MASK));
        open.addActionListener(e -> chooseGraph());
        file.add(open);
        recentMenu.setName("recentMenu");
        file.add(recentMenu);
        JMenuItem pre = new JMenuItem("Preprocess OSM and terrain...");
        pre.setName("preprocess");
        pre.addActionListener(e -> openWizard());
        file.add(pre);
        JMenu export = new JMenu("Export");
        export.setName("exportMenu");
        JMenuItem geojson = new JMenuItem("Routes as GeoJSON...");
        geojson.setName("exportGeoJson");
        geojson.addActionListener(e -> chooseAndExport("geojson", this::exportGeoJson));
        JMenuItem gpx = new JMenuItem("Routes as GPX...");
        gpx.setName("exportGpx");
        gpx.addActionListener(e -> chooseAndExport("gpx", this::exportGpx));
        JMenuItem png = new JMenuItem("Histogram as PNG...");
        png.setName("exportHistogram");
        png.addActionListener(e -> chooseAndExport("png", this::exportHistogram));
        JMenuItem penalties = new JMenuItem("Penalties as GeoJSON...");
        penalties.setName("exportPenalties");
        penalties.addActionListener(e -> chooseAndExport("geojson", this::exportPenalties));
        JMenuItem report = new JMenuItem("Report as JSON...");
        report.setName("exportReport");
        report.addActionListener(e -> chooseAndExport("json", this::exportReport));
        JMenuItem csv = new JMenuItem("Report as CSV...");
        csv.setName("exportCsv");
        csv.addActionListener(e -> chooseAndExport("csv", this::exportCsv));
        export.add(geojson);
        export.add(gpx);
        export.add(penalties);
        export.add(png);
        export.add(report);
        export.add(csv);
        file.add(export);
        file.addSeparator();
        JMenuItem exit = new JMenuItem("Exit");
        exit.addActionListener(e -> dispose());
        file.add(exit);
        bar.add(file);
        refreshRecentMenu();

        JMenu view = new JMenu("View");
        view.setName("viewMenu");
        layersMenu.setName("layersMenu");
        view.add(layersMenu);
        JMenuItem rasters = new JMenuItem("Terrain rasters...");
        rasters.setName("terrainRasters");
        rasters.addActionListener(e -> chooseRasters());
        view.add(rasters);
        JMenuItem home = new JMenuItem("Zoom to data");
        home.setName("zoomData");
        home.setAccelerator(KeyStroke.getKeyStroke(KeyEvent.VK_HOME, 0));
        home.addActionListener(e -> map.zoomHome());
        view.add(home);
        JMenuItem zoomRoute = new JMenuItem("Zoom to routes");
        zoomRoute.setName("zoomRoutes");
        zoomRoute.addActionListener(e -> zoomToRoutes());
        view.add(zoomRoute);
        penaltyMenuItem.setName("penaltyColours");
        penaltyMenuItem.addActionListener(e -> setPenaltyMode(penaltyMenuItem.isSelected()));
        view.add(penaltyMenuItem);
        bar.add(view);
        JMenu conditions = new JMenu("Conditions");
        conditions.setName("conditionsMenu");
        JMenuItem weather = new JMenuItem("Weather...");
        weather.setName("weatherMenuItem");
        weather.addActionListener(e -> editWeather());
        conditions.add(weather);
        bar.add(conditions);
        return bar;
    }

    private void refreshRecentMenu() {
        recentMenu.removeAll();
        List<Path> files = recent.list();
        for (Path p : files) {
            JMenuItem item = new JMenuItem(p.toString());
            item.addActionListener(e -> openGraph(p));
            recentMenu.add(item);
        }
        recentMenu.setEnabled(!files.isEmpty());
    }

    private void rebuildLayersMenu() {
        layersMenu.removeAll();
        for (MapLayer l : map.layers()) {
            JCheckBoxMenuItem item = new JCheckBoxMenuItem(l.name(), l.isVisible());
            item.setName("layer." + l.name());
            item.addActionListener(e -> l.setVisible(item.isSelected()));
            layersMenu.add(item);
        }
    }

    private void installMapMouse() {
        map.addMouseMotionListener(new MouseAdapter() {
            @Override
            public void mouseMoved(MouseEvent e) {
                showCursor(e);
            }

            @Override
            public void mouseDragged(MouseEvent e) {
                showCursor(e);
            }
        });
        map.addMouseListener(new MouseAdapter() {
            @Override
            public void mouseClicked(MouseEvent e) {
                if (!mover.isDragging() && SwingUtilities.isLeftMouseButton(e)) {
                    mapClicked(map.state().toLatLon(e.getX(), e.getY()), e);
                }
            }
        });
    }

    private void showCursor(MouseEvent e) {
        LatLon p = map.state().toLatLon(e.getX(), e.getY());
        cursorLabel.setText(String.format(Locale.ROOT, "%.5f N  %.5f E   (%.1f m/px)", p.lat(), p.lon(),
                map.state().groundMetresPerPixel()));
    }

    // ---------------------------------------------------------------- actions

    /** Sets what the next plain left click on the map does. */
    public void setClickMode(ClickMode m) {
        clickMode = m;
        pickStart.setSelected(m == ClickMode.START);
        placeThreat.setSelected(m == ClickMode.THREAT);
        drawNoGo.setSelected(m == ClickMode.NO_GO);
        pickDestination.setSelected(m == ClickMode.DESTINATION);
        map.setCursor(java.awt.Cursor.getPredefinedCursor(m == ClickMode.NONE ? java.awt.Cursor.DEFAULT_CURSOR
                : java.awt.Cursor.CROSSHAIR_CURSOR));
    }

    private void mapClicked(LatLon p, MouseEvent e) {
        if (editor.isActive()) {
            return;  // the route editor handles clicks while it runs
        }
        switch (clickMode) {
            case START -> {
                model.setStart(p);
                setClickMode(model.destination() == null ? ClickMode.DESTINATION : ClickMode.NONE);
            }
            case DESTINATION -> {
                model.setDestination(p);
                setClickMode(ClickMode.NONE);
            }
            case THREAT -> {
                setClickMode(ClickMode.NONE);
                placeThreatAt(p);
            }
            case NO_GO -> {
                noGoPoints.add(p);
                threatsLayer.setDrawing(noGoPoints);
            }
            default -> showSampleAt(e.getPoint());
        }
    }

    private void placeThreatAt(LatLon p) {
        org.robustroute.robustness.Conditions c = conditions();
        if (c == null) {
            return;
        }
        ThreatDialog d = new ThreatDialog(this, p, c.settings().threatHeightM());
        d.setVisible(true);
        if (d.result() != null) {
            List<org.robustroute.robustness.exposure.PointThreat> pts = new java.util.ArrayList<>(c.threats().points());
            pts.add(d.result());
            setConditions(c.withThreats(new org.robustroute.robustness.exposure.Threats(pts, c.threats().zones(),
                    "drawn in the GUI")));
        }
    }

    private void finishNoGo() {
        org.robustroute.robustness.Conditions c = conditions();
        if (c == null) {
            return;
        }
        if (noGoPoints.size() < 3) {
            ErrorDialogs.advise(this, "No-go area", "An area needs at least three corners: press No-go area and "
                    + "click them on the map first.");
            return;
        }
        double[] lats = noGoPoints.stream().mapToDouble(LatLon::lat).toArray();
        double[] lons = noGoPoints.stream().mapToDouble(LatLon::lon).toArray();
        List<org.robustroute.robustness.exposure.ThreatZone> zones = new java.util.ArrayList<>(c.threats().zones());
        zones.add(new org.robustroute.robustness.exposure.ThreatZone("no-go " + (zones.size() + 1),
                org.robustroute.robustness.exposure.ThreatZone.Mode.NO_GO, 0,
                java.util.Collections.singletonList(new double[][]{lats, lons})));
        noGoPoints.clear();
        threatsLayer.setDrawing(noGoPoints);
        setClickMode(ClickMode.NONE);
        setConditions(c.withThreats(new org.robustroute.robustness.exposure.Threats(c.threats().points(), zones,
                "drawn in the GUI")));
    }

    /** Switches the route colours to penalty colours and back. */
    public void setPenaltyMode(boolean on) {
        penaltyToggle.setSelected(on);
        penaltyMenuItem.setSelected(on);
        routesLayer.setPenaltyMode(on);
    }

    /** Shows the detour and penalty of the selected route's sample nearest the click, within a few pixels. */
    private void showSampleAt(java.awt.Point pt) {
        PlannedRoute r = model.selectedRoute();
        if (r == null || r.simulation() == null) {
            markersLayer.setSample(null, "");
            return;
        }
        MapViewState s = map.state();
        SimulationView.Sample best = null;
        double bestD = SAMPLE_HIT_PX;
        for (SimulationView.Sample smp : r.simulation().samples()) {
            double d = s.toScreen(smp.lat(), smp.lon()).distance(pt);
            if (d <= bestD) {
                bestD = d;
                best = smp;
            }
        }
        if (best == null) {
            markersLayer.setSample(null, "");
            return;
        }
        String label = best.isCut() ? "cut: no detour" : best.detourLats().length == 0
                ? "not affected: +0.0 min" : String.format(Locale.ROOT, "detour +%.1f min", best.penaltyS() / 60);
        markersLayer.setSample(best, label);
        details.setText(String.format(Locale.ROOT, "Roadblock at %.5f, %.5f on route %s%n%s%n", best.lat(),
                best.lon(), r.label(), best.isCut() ? "The block cuts the route: no detour reaches the destination."
                        : String.format(Locale.ROOT, "Penalty %.0f s (%.1f min); detour drawn dashed, %d points",
                        best.penaltyS(), best.penaltyS() / 60, best.detourLats().length)));
    }

    /** Pixels within which a click hits a simulated sample point. */
    public static final int SAMPLE_HIT_PX = 10;

    /** The last simulation run, for the report; it belongs to the routes listed when it finished. */
    private transient org.robustroute.robustness.sim.SimulationRun lastRun;

    private void simulate() {
        List<PlannedRoute> routes = model.routes();
        if (routes.isEmpty()) {
            ErrorDialogs.advise(this, "Simulate", "Generate routes first: the simulation blocks points along the "
                    + "listed routes.");
            return;
        }
        java.util.function.Supplier<RoutePlanner> planner = planner();
        org.robustroute.graph.index.LocationIndex index = model.lookup();
        org.robustroute.robustness.sim.SimulationSettings settings =
                org.robustroute.robustness.sim.SimulationConfig.load(config);
        simulationPanel.begin(routes.stream().map(PlannedRoute::label).toList());
        simulate.setEnabled(false);
        simulate.setText("Simulating...");
        java.util.concurrent.atomic.AtomicBoolean applied = new java.util.concurrent.atomic.AtomicBoolean();
        double[] expected = routes.stream().mapToDouble(r -> settings.isRandom() ? settings.randomPoints()
                : r.lengthM() / settings.spacingM() + 1).toArray();
        BackgroundTask.start("Simulating roadblocks", p -> {
            org.robustroute.robustness.sim.RoadblockSimulator sim = new org.robustroute.robustness.sim
                    .RoadblockSimulator(planner.get().weighting(), new org.robustroute.robustness.sim.EdgeLocator(index),
                    settings);
            return sim.simulate(routes.stream().map(PlannedRoute::path).toList(),
                    simulationPanel.runProgress(expected, p));
        }, run -> {
            if (model.routes() != routes) {
                ErrorDialogs.advise(this, "Simulate", "The routes changed while the simulation ran; its results "
                        + "were dropped. Press Simulate again.");
                return;
            }
            List<PlannedRoute> done = new java.util.ArrayList<>();
            for (int i = 0; i < routes.size(); i++) {
                org.robustroute.robustness.sim.RouteSimulation rs = run.routes().get(i);
                PlannedRoute r = routes.get(i).withSimulation(SimulationView.of(rs));
                if (r.robustness() != null && r.robustness().source() != null) {
                    r = r.withRobustness(RobustnessView.of(r.robustness().source().with(rs.rerouteFactor())));
                }
                done.add(r);
            }
            lastRun = run;
            applied.set(true);
            model.setRoutes(done);
            setPenaltyMode(true);
        }, () -> {
            simulate.setEnabled(true);
            simulate.setText("Simulate all routes");
            if (!applied.get()) {
                simulationPanel.cancelled();
            }
        }, this, tasks);
    }

    private void applyTyped(JTextField field, boolean isStart) {
        try {
            LatLon p = LatLon.parse(field.getText());
            if (isStart) {
                model.setStart(p);
            } else {
                model.setDestination(p);
            }
        } catch (IllegalArgumentException ex) {
            ErrorDialogs.advise(this, isStart ? "Start" : "Destination", ex.getMessage());
        }
    }

    private void chooseGraph() {
        JFileChooser fc = new JFileChooser(recent.list().isEmpty() ? null : recent.list().get(0).toFile());
        fc.setFileFilter(new FileNameExtensionFilter("RobustRoute graph (*.rrg)", "rrg"));
        if (fc.showOpenDialog(this) == JFileChooser.APPROVE_OPTION) {
            openGraph(fc.getSelectedFile().toPath());
        }
    }

    /** Loads a graph file in the background and shows it. Call on the event thread. */
    public void openGraph(Path file) {
        BackgroundTask.start("Opening " + file.getFileName(), p -> {
            p.update("reading " + file.getFileName(), -1, -1);
            Graph g = GraphFile.read(file);
            p.update("indexing edges", -1, -1);
            return new Loaded(g, lookupFactory.apply(g));
        }, l -> {
            recent.add(file);
            refreshRecentMenu();
            showGraph(l.graph, l.lookup, file.getFileName().toString());
        }, null, this, tasks);
    }

    /** Indexes an in-memory graph in the background and shows it. Call on the event thread. */
    public void openGraph(Graph g, String name) {
        BackgroundTask.start("Indexing " + name, p -> new Loaded(g, lookupFactory.apply(g)),
                l -> showGraph(l.graph, l.lookup, name), null, this, tasks);
    }

    private record Loaded(Graph graph, LocationIndex lookup) {
    }

    private void showGraph(Graph g, LocationIndex lookup, String name) {
        for (MapLayer l : map.layers()) {
            map.removeLayer(l);
        }
        if (landClassLayer != null) {
            map.addLayer(landClassLayer);
        }
        if (hillshadeLayer != null) {
            map.addLayer(0, hillshadeLayer);
        }
        map.addLayer(new RoadsLayer(g, lookup));
        map.addLayer(new TerrainGraphLayer(g, lookup));
        map.addLayer(routesLayer);
        map.addLayer(threatsLayer);
        map.addLayer(markersLayer);
        rebuildLayersMenu();
        model.setGraph(g, lookup, name);
        setTitle("RobustRoute - " + name);
        map.setHome(g.bounds());
        SwingUtilities.invokeLater(map::zoomHome);
        LOG.info("showing graph " + name + ": " + g.nodeCount() + " nodes, " + g.edgeCount() + " edges");
    }

    private void generate() {
        if (model.graph() == null) {
            ErrorDialogs.advise(this, "Generate", "Open a graph file first (File > Open graph...).");
            return;
        }
        if (model.start() == null || model.destination() == null) {
            ErrorDialogs.advise(this, "Generate", "Place a start and a destination first: click Pick and then the "
                    + "map, or type latitude, longitude and press Enter.");
            return;
        }
        java.util.function.Supplier<RoutePlanner> planner = planner();
        LatLon s = model.start();
        LatLon d = model.destination();
        generate.setEnabled(false);
        BackgroundTask.start("Generating routes", p -> planner.get().generate(s, d, p), routes -> {
            model.setRoutes(routes);
            setPenaltyMode(false);
            simulationPanel.begin(List.of());
            if (!routes.isEmpty()) {
                routeTable.setRowSelectionInterval(0, 0);
            }
            zoomToRoutes();
        }, () -> generate.setEnabled(true), this, tasks);
    }

    private void startEdit() {
        PlannedRoute r = model.selectedRoute();
        if (r == null) {
            ErrorDialogs.advise(this, "Edit route", "Select a route in the list first.");
            return;
        }
        editedIndex = model.selectedIndex();
        setClickMode(ClickMode.NONE);
        editor.edit(r.checkpoints(), r.path().polyline());
    }

    private void startDraw() {
        if (model.graph() == null) {
            ErrorDialogs.advise(this, "Draw route", "Open a graph file first (File > Open graph...).");
            return;
        }
        editedIndex = -1;
        setClickMode(ClickMode.NONE);
        editor.draw();
    }

    private void cancelEdit() {
        editor.stop();
        editedIndex = -1;
    }

    private void saveEdit() {
        List<LatLon> cps = editor.checkpoints();
        if (cps.size() < 2) {
            ErrorDialogs.advise(this, "Save route", "A route needs at least two checkpoints: click the map to add "
                    + "more, or Cancel.");
            return;
        }
        java.util.function.Supplier<RoutePlanner> plannerFactory = planner();
        int index = editedIndex;
        saveEdit.setEnabled(false);
        BackgroundTask.start("Routing through " + cps.size() + " checkpoints", p -> {
            RoutePlanner planner = plannerFactory.get();
            EdgePath path = planner.route(cps);
            return new Routed(path, planner.robustness(path));
        }, routed -> {
            editor.stop();
            EdgePath path = routed.path;
            if (index >= 0 && index < model.routes().size()) {
                PlannedRoute old = model.routes().get(index);
                model.setRoute(index, old.withPath(cps, path, routed.robustness));
            } else {
                List<PlannedRoute> l = new java.util.ArrayList<>(model.routes());
                int n = l.size();
                l.add(new PlannedRoute(RouteColours.label(n), RouteColours.colour(n), cps, path, routed.robustness,
                        null, false));
                model.setRoutes(l);
                routeTable.setRowSelectionInterval(n, n);
            }
            editedIndex = -1;
        }, this::editorChanged, this, tasks);
    }

    private record Routed(EdgePath path, RobustnessView robustness) {
    }

    private void editorChanged() {
        boolean on = editor != null && editor.isActive();
        editRoute.setEnabled(!on);
        drawRoute.setEnabled(!on);
        saveEdit.setEnabled(on);
        cancelEdit.setEnabled(on);
        generate.setEnabled(!on);
    }

    /** @return the route editor (tests drive it through the map) */
    public RouteEditor routeEditor() {
        return editor;
    }

    /** @return the vehicle names of config/vehicles (or the default one when the config is packaged) */
    private List<String> vehicleNames() {
        List<String> names = new java.util.ArrayList<>();
        Path dir = config.directory() == null ? null : config.directory().resolve("vehicles");
        if (dir != null && java.nio.file.Files.isDirectory(dir)) {
            try (java.util.stream.Stream<Path> s = java.nio.file.Files.list(dir)) {
                s.map(p -> p.getFileName().toString()).filter(n -> n.endsWith(".yaml"))
                        .map(n -> n.substring(0, n.length() - 5)).sorted().forEach(names::add);
            } catch (java.io.IOException e) {
                LOG.warning("cannot list " + dir + ": " + e.getMessage());
            }
        }
        if (names.isEmpty()) {
            names.add(org.robustroute.robustness.config.VehicleLoader.DEFAULT);
        }
        return names;
    }

    private void chooseVehicle(String name) {
        if (!(weightings instanceof ConditionsWeightingFactory cf) || name == null
                || name.equals(cf.conditions().vehicle().name())) {
            return;
        }
        try {
            setConditions(cf.conditions().withVehicle(org.robustroute.robustness.config.VehicleLoader.load(config,
                    name)));
        } catch (org.robustroute.graph.DataException e) {
            ErrorDialogs.show(this, "Loading vehicle " + name, e);
        }
    }

    private void editWeather() {
        if (!(weightings instanceof ConditionsWeightingFactory cf)) {
            return;
        }
        WeatherDialog d = new WeatherDialog(this, config, cf.conditions().weather());
        d.setVisible(true);
        if (d.result() != null) {
            setConditions(cf.conditions().withWeather(d.result()));
        }
    }

    /** @return the conditions in force, or null when planning plain fastest routes */
    public org.robustroute.robustness.Conditions conditions() {
        return weightings instanceof ConditionsWeightingFactory cf ? cf.conditions() : null;
    }

    /**
     * Puts new conditions in force: every listed route is planned again through its checkpoints and its
     * simulation is marked stale.
     */
    public void setConditions(org.robustroute.robustness.Conditions c) {
        if (!(weightings instanceof ConditionsWeightingFactory cf)) {
            return;
        }
        weightings = cf.with(c);
        updateConditionsLabel();
        threatsLayer.refresh();
        model.conditionsChanged();
        replan();
    }

    private void replan() {
        List<PlannedRoute> routes = model.routes();
        if (routes.isEmpty() || model.graph() == null) {
            return;
        }
        model.markSimulationsStale();
        List<PlannedRoute> staleRoutes = model.routes();
        java.util.function.Supplier<RoutePlanner> plannerFactory = planner();
        BackgroundTask.start("Re-planning under new conditions", p -> {
            RoutePlanner planner = plannerFactory.get();
            List<PlannedRoute> out = new java.util.ArrayList<>();
            List<String> dropped = new java.util.ArrayList<>();
            for (int i = 0; i < staleRoutes.size(); i++) {
                p.update("route " + staleRoutes.get(i).label(), i, staleRoutes.size());
                PlannedRoute r = staleRoutes.get(i);
                try {
                    EdgePath path = planner.route(r.checkpoints());
                    out.add(r.replanned(path, planner.robustness(path)));
                } catch (org.robustroute.graph.DataException e) {
                    dropped.add(r.label() + " (" + e.getMessage() + ")");
                }
            }
            return new Replanned(out, dropped);
        }, res -> {
            if (model.routes() != staleRoutes) {
                return;  // the operator changed the routes meanwhile; theirs win
            }
            model.setRoutes(res.routes);
            if (!res.dropped.isEmpty()) {
                ErrorDialogs.advise(this, "Re-planning", "These routes cannot be driven under the new conditions "
                        + "and were removed: " + String.join("; ", res.dropped));
            }
        }, null, this, tasks);
    }

    private record Replanned(List<PlannedRoute> routes, List<String> dropped) {
    }

    private transient org.robustroute.terrain.ElevationSource demSource;
    private transient org.robustroute.terrain.ClassSource classSource;
    private transient MapLayer hillshadeLayer;
    private transient MapLayer landClassLayer;

    /**
     * Opens the rasters in the background and shows them as the hillshade and land-class layers under the roads.
     *
     * @param dem     elevation raster, or null to keep the current one
     * @param classes land-class raster (LAS codes), or null to keep the current one
     */
    public void showRasters(Path dem, Path classes) {
        if (dem == null && classes == null) {
            return;
        }
        BackgroundTask.start("Opening terrain rasters", p -> new Object[]{
            dem == null ? null : org.robustroute.terrain.Rasters.openElevation(dem),
            classes == null ? null : org.robustroute.terrain.Rasters.openClasses(classes)}, r -> {
                if (r[0] != null) {
                    if (hillshadeLayer != null) {
                        map.removeLayer(hillshadeLayer);
                        demSource.close();
                    }
                    demSource = (org.robustroute.terrain.ElevationSource) r[0];
                    hillshadeLayer = new org.robustroute.app.gui.layer.HillshadeLayer(demSource);
                    map.addLayer(0, hillshadeLayer);
                }
                if (r[1] != null) {
                    if (landClassLayer != null) {
                        map.removeLayer(landClassLayer);
                        classSource.close();
                    }
                    classSource = (org.robustroute.terrain.ClassSource) r[1];
                    landClassLayer = new org.robustroute.app.gui.layer.LandClassLayer(classSource);
                    map.addLayer(hillshadeLayer != null ? 1 : 0, landClassLayer);
                }
                rebuildLayersMenu();
            }, null, this, tasks);
    }

    private void chooseRasters() {
        JFileChooser fc = new JFileChooser();
        fc.setDialogTitle("Elevation raster for the hillshade (Cancel to skip)");
        Path dem = fc.showOpenDialog(this) == JFileChooser.APPROVE_OPTION ? fc.getSelectedFile().toPath() : null;
        fc.setDialogTitle("Land-class raster, LAS codes (Cancel to skip)");
        Path cls = fc.showOpenDialog(this) == JFileChooser.APPROVE_OPTION ? fc.getSelectedFile().toPath() : null;
        showRasters(dem, cls);
    }

    /** Opens the preprocessing wizard; its result is opened when it finishes. */
    public PreprocessWizard openWizard() {
        PreprocessWizard w = new PreprocessWizard(this, config, r -> {
            openGraph(r.output());
            showRasters(r.dem().isEmpty() ? null : r.dem().get(0), r.classes().isEmpty() ? null : r.classes().get(0));
        });
        w.setVisible(true);
        return w;
    }

    private void chooseAndExport(String ext, java.util.function.Consumer<Path> writer) {
        if (model.routes().isEmpty()) {
            ErrorDialogs.advise(this, "Export", "There is nothing to export yet: generate routes first.");
            return;
        }
        JFileChooser fc = new JFileChooser();
        fc.setFileFilter(new FileNameExtensionFilter(ext.toUpperCase(Locale.ROOT) + " (*." + ext + ")", ext));
        if (fc.showSaveDialog(this) == JFileChooser.APPROVE_OPTION) {
            Path p = fc.getSelectedFile().toPath();
            if (!p.getFileName().toString().toLowerCase(Locale.ROOT).endsWith("." + ext)) {
                p = p.resolveSibling(p.getFileName() + "." + ext);
            }
            try {
                writer.accept(p);
                tasks.message("Wrote " + p);
            } catch (RuntimeException ex) {
                ErrorDialogs.show(this, "Writing " + p.getFileName(), ex);
            }
        }
    }

    private List<org.robustroute.app.export.ExportRoute> exportRoutes() {
        List<org.robustroute.app.export.ExportRoute> out = new java.util.ArrayList<>();
        for (PlannedRoute r : model.routes()) {
            java.util.Map<String, Object> figures = new java.util.LinkedHashMap<>();
            if (r.robustness() != null) {
                figures.put("robustness_index", r.robustness().index());
                r.robustness().factors().forEach((k, v) -> figures.put("factor_" + k, v));
            }
            if (r.simulation() != null && r.simulation().source() != null) {
                org.robustroute.robustness.sim.RouteStatistics st = r.simulation().source().statistics();
                figures.put("penalty_mean_s", st.mean());
                figures.put("penalty_p50_s", st.p50());
                figures.put("penalty_p90_s", st.p90());
                figures.put("cut_share", st.cutShare());
                figures.put("simulation_stale", r.stale());
            }
            out.add(new org.robustroute.app.export.ExportRoute(r.path(), r.label(),
                    String.format(Locale.ROOT, "#%06x", r.colour().getRGB() & 0xFFFFFF), figures));
        }
        return out;
    }

    /** Writes the listed routes as GeoJSON (io module's writer). */
    public void exportGeoJson(Path file) {
        org.robustroute.app.export.GeoJsonWriter.writeRoutes(exportRoutes(), file);
    }

    /** Writes the listed routes as GPX tracks (io module's writer). */
    public void exportGpx(Path file) {
        org.robustroute.app.export.GpxWriter.write(exportRoutes(), "RobustRoute " + model.graphName(), file);
    }

    /** @return the report writers' view of the listed routes, checked to belong to the last simulation run */
    private List<org.robustroute.app.report.SimulatedRoute> simulatedRoutes() {
        List<PlannedRoute> routes = model.routes();
        boolean current = lastRun != null && lastRun.routes().size() == routes.size();
        for (int i = 0; current && i < routes.size(); i++) {
            SimulationView v = routes.get(i).simulation();
            current = v != null && !routes.get(i).stale() && v.source() == lastRun.routes().get(i);
        }
        if (!current) {
            throw new org.robustroute.graph.DataException("the listed routes have no current simulation: press "
                    + "Simulate all routes first");
        }
        List<org.robustroute.app.report.SimulatedRoute> out = new java.util.ArrayList<>();
        for (PlannedRoute r : routes) {
            out.add(new org.robustroute.app.report.SimulatedRoute(r.label(), r.simulation().source(),
                    r.robustness() == null ? null : r.robustness().source()));
        }
        return out;
    }

    /** Writes the simulation report as JSON (the report module's writer). */
    public void exportReport(Path file) {
        java.util.Map<String, String> about = new java.util.LinkedHashMap<>();
        about.put("graph", String.valueOf(model.graphName()));
        about.put("conditions", weightings.describe());
        about.put("start", model.start() == null ? "" : model.start().format());
        about.put("destination", model.destination() == null ? "" : model.destination().format());
        org.robustroute.app.report.SimulationReport.write(file, about, simulatedRoutes(), lastRun);
    }

    /** Writes the sample points with their penalties and the detours as GeoJSON (the report module's writer). */
    public void exportPenalties(Path file) {
        org.robustroute.app.report.SimulationGeoJson.write(file, simulatedRoutes(), lastRun);
    }

    /** Writes one CSV row per simulated roadblock. */
    public void exportCsv(Path file) {
        simulatedRoutes();
        SimulationCsv.write(model.routes(), file);
    }

    /** Writes the selected route's histogram as a PNG. */
    public void exportHistogram(Path file) {
        try {
            histogram.savePng(file, 800, 500);
        } catch (java.io.IOException e) {
            throw new org.robustroute.graph.DataException("cannot write " + file + ": " + e.getMessage()
                    + "; pick a folder you can write to", e);
        }
    }

    /**
     * Captures the current graph and conditions on the event thread; the planner itself is built by the background
     * task that calls {@code get()}, since building a conditions weighting fills arrays over every edge (up to a
     * second on the merged graph) and reads config files.
     *
     * @return a supplier of a planner over the current graph and conditions
     */
    java.util.function.Supplier<RoutePlanner> planner() {
        Graph g = model.graph();
        org.robustroute.graph.index.LocationIndex lookup = model.lookup();
        WeightingFactory factory = weightings;
        ConfigSource cs = config;
        return () -> {
            RoutingConfig rc = RoutingConfig.load(cs);
            return new RoutePlanner(g, lookup, factory.create(g), rc.algorithm(), rc.snapMaxDistanceM())
                    .withAlternativeParams(org.robustroute.graph.alt.AlternativeConfig.load(cs));
        };
    }

    private void zoomToRoutes() {
        BBox b = BBox.empty();
        for (PlannedRoute r : model.routes()) {
            double[][] pl = r.path().polyline();
            for (int i = 0; i < pl[0].length; i++) {
                b = b.extend(pl[0][i], pl[1][i]);
            }
        }
        if (!b.isEmpty()) {
            map.zoomTo(b);
        }
    }

    private void modelChanged(PlanningModel.Change c) {
        if (c == PlanningModel.Change.ENDPOINTS || c == PlanningModel.Change.GRAPH) {
            startField.setText(model.start() == null ? "" : model.start().format());
            destinationField.setText(model.destination() == null ? "" : model.destination().format());
        }
        if (c == PlanningModel.Change.GRAPH) {
            simulationPanel.begin(List.of());
            setPenaltyMode(false);
            lastRun = null;
        }
        if (c == PlanningModel.Change.ROUTES || c == PlanningModel.Change.GRAPH) {
            int sel = model.selectedIndex();
            routeTableModel.setRoutes(model.routes());
            if (sel >= 0 && sel < model.routes().size()) {
                routeTable.setRowSelectionInterval(sel, sel);
            }
        }
        showDetails();
        if (c != PlanningModel.Change.ENDPOINTS) {
            histogram.show(model.selectedRoute());
            markersLayer.setSample(null, "");
        }
    }

    private void showDetails() {
        PlannedRoute r = model.selectedRoute();
        if (r == null) {
            details.setText(model.routes().isEmpty() ? "No routes yet." : "Select a route.");
            return;
        }
        StringBuilder sb = new StringBuilder();
        sb.append(String.format(Locale.ROOT, "Route %s: %s, %.2f km, %d checkpoints%n", r.label(),
                RouteTableModel.formatMinutes(r.timeS()), r.lengthM() / 1000, r.checkpoints().size()));
        if (r.robustness() != null) {
            sb.append(r.robustness().description()).append('\n');
        }
        if (r.simulation() != null) {
            sb.append("Simulation: ").append(RouteTableModel.simulationText(r)).append('\n');
        }
        details.setText(sb.toString());
        details.setCaretPosition(0);
    }

    private void updateConditionsLabel() {
        conditionsLabel.setText("Planning: " + weightings.describe());
    }

    // ---------------------------------------------------------------- for tests and the demo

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
        return histogram;
    }

    /** @return the per-route simulation progress */
    public SimulationPanel simulationPanel() {
        return simulationPanel;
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
}
