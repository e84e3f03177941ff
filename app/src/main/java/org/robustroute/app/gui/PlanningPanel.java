package org.robustroute.app.gui;

import java.awt.Component;
import java.awt.Dimension;
import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.GridLayout;
import java.awt.Insets;
import java.util.List;
import java.util.function.Supplier;
import javax.swing.BorderFactory;
import javax.swing.ButtonGroup;
import javax.swing.ButtonModel;
import javax.swing.JButton;
import javax.swing.JComboBox;
import javax.swing.JComponent;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JTextField;
import javax.swing.JToggleButton;
import javax.swing.SwingUtilities;
import org.robustroute.app.gui.MapClicks.ClickMode;
import org.robustroute.app.gui.map.LatLon;

/**
 * The planning panel left of the map: start and destination (typed or picked on the map), vehicle and weather,
 * threats, Generate, the route list with its editor buttons, the simulation and the details of the selected
 * route. Event thread only.
 */
final class PlanningPanel extends JPanel {
    private static final long serialVersionUID = 1L;

    private final transient PlanningModel model;
    private final transient ConditionsController conditions;
    private final transient MapClicks clicks;
    private final transient UndoHistory history;
    private final TaskPanel tasks;
    private final transient Runnable afterGenerate;
    private final JTextField startField = new JTextField(12);
    private final JTextField destinationField = new JTextField(12);
    private final JToggleButton pickStart = new JToggleButton("Pick");
    private final JToggleButton pickDestination = new JToggleButton("Pick");
    private final JComboBox<String> vehicle = new JComboBox<>();
    private boolean fillingVehicles;
    private final JButton weatherButton = new JButton("Weather...");
    private final JToggleButton placeThreat = new JToggleButton("Threat");
    private final JToggleButton drawNoGo = new JToggleButton("No-go");
    private final JButton finishNoGo = new JButton("Close");
    private final JButton clearThreats = new JButton("Clear");
    private final JButton generate = new JButton("Generate");
    private final RouteTable routeTable = new RouteTable();
    private final RouteDetailsPane details = new RouteDetailsPane();
    /** Which route the last Generate made the default and why; cleared when its premises change. */
    private final javax.swing.JTextArea defaultRoute = new javax.swing.JTextArea(2, 30);
    /** The default route's path (identity: a re-planned or edited route is another path), or null. */
    private transient org.robustroute.graph.routing.EdgePath defaultPath;
    private String defaultReason;
    private final SimulationPanel simulation;
    private final transient RouteEditActions edits;
    private final TradeOffPanel tradeOff;
    private int row;

    /**
     * @param afterGenerate run after new routes were listed (zooms the map to them)
     */
    PlanningPanel(PlanningModel model, ConditionsController conditions, UndoHistory history, MapClicks clicks,
                  RouteEditActions edits, SimulationPanel simulation, TaskPanel tasks, Runnable afterGenerate) {
        super(new GridBagLayout());
        this.history = history;
        this.model = model;
        this.conditions = conditions;
        this.clicks = clicks;
        this.simulation = simulation;
        this.tasks = tasks;
        this.afterGenerate = afterGenerate;
        this.edits = edits;
        this.tradeOff = new TradeOffPanel(edits::showOrAdd);
        setBorder(BorderFactory.createEmptyBorder(8, 8, 8, 8));
        buildEndpoints();
        buildConditions();
        addFull(generate);
        defaultRoute.setName("defaultRoute");
        defaultRoute.setEditable(false);
        defaultRoute.setFocusable(false);
        defaultRoute.setLineWrap(true);
        defaultRoute.setWrapStyleWord(true);
        defaultRoute.setOpaque(false);
        defaultRoute.setFont(new javax.swing.JLabel().getFont());
        defaultRoute.setToolTipText("<html>The rule of <tt>route --weather</tt>: the fastest route whose success "
                + "probability reaches<br>default_route.min_success_probability of config/robustness.yaml; "
                + "else the most robust</html>");
        addFull(defaultRoute);
        defaultRoute.setVisible(false);  // until a Generate chose a default route
        buildTable();
        addFull(tradeOff);
        addFull(edits.row());
        addFull(simulation);
        addFull(details);
        generate.setName("generate");
        generate.setMnemonic(java.awt.event.KeyEvent.VK_G);
        generate.setToolTipText("Plan the fastest route and its alternatives (Ctrl+G)");
        generate.addActionListener(e -> generate());
        edits.addActiveListener(on -> generate.setEnabled(!on));
        clicks.addModeListener(this::modeChanged);
        model.addListener(this::modelChanged);
    }

    private void buildEndpoints() {
        startField.setName("startField");
        destinationField.setName("destinationField");
        pickStart.setName("pickStart");
        pickDestination.setName("pickDestination");
        pickStart.setToolTipText("Then click the map to place the start (Esc to stop)");
        pickDestination.setToolTipText("Then click the map to place the destination (Esc to stop)");
        startField.setToolTipText("latitude, longitude in degrees; Enter to apply");
        destinationField.setToolTipText("latitude, longitude in degrees; Enter to apply");
        ButtonGroup picks = new ButtonGroup() {
            private static final long serialVersionUID = 1L;

            @Override
            public void setSelected(ButtonModel m, boolean b) {
                if (!b) {
                    clearSelection();
                } else {
                    super.setSelected(m, b);
                }
            }
        };
        picks.add(pickStart);
        picks.add(pickDestination);
        pickStart.addActionListener(e -> clicks.setMode(pickStart.isSelected() ? ClickMode.START : ClickMode.NONE));
        pickDestination.addActionListener(e -> clicks.setMode(pickDestination.isSelected() ? ClickMode.DESTINATION
                : ClickMode.NONE));
        startField.addActionListener(e -> applyTyped(startField, true));
        destinationField.addActionListener(e -> applyTyped(destinationField, false));
        addRow(new JLabel("Start"), startField, pickStart);
        addRow(new JLabel("Destination"), destinationField, pickDestination);
    }

    private void buildConditions() {
        vehicle.setName("vehicle");
        weatherButton.setName("weatherButton");
        weatherButton.setMnemonic(java.awt.event.KeyEvent.VK_W);
        vehicle.addActionListener(e -> {
            if (!fillingVehicles) {
                conditions.chooseVehicle((String) vehicle.getSelectedItem());
            }
        });
        conditions.addListener(this::conditionsChanged);
        weatherButton.addActionListener(e -> conditions.editWeather());
        addRow(new JLabel("Vehicle"), vehicle, weatherButton);
        placeThreat.setName("placeThreat");
        placeThreat.setMnemonic(java.awt.event.KeyEvent.VK_T);
        drawNoGo.setMnemonic(java.awt.event.KeyEvent.VK_O);
        drawNoGo.setName("drawNoGo");
        finishNoGo.setName("finishNoGo");
        clearThreats.setName("clearThreats");
        placeThreat.setToolTipText("Then click the map where the observer or radar is");
        drawNoGo.setToolTipText("Then click the corners of the area; Close area when done");
        placeThreat.addActionListener(e -> clicks.setMode(placeThreat.isSelected() ? ClickMode.THREAT
                : ClickMode.NONE));
        drawNoGo.addActionListener(e -> clicks.startNoGo(drawNoGo.isSelected()));
        finishNoGo.addActionListener(e -> clicks.finishNoGo());
        clearThreats.addActionListener(e -> conditions.clearThreats());
        JPanel threatRow = new JPanel(new GridLayout(1, 4, 4, 0));
        for (JComponent c : new JComponent[]{placeThreat, drawNoGo, finishNoGo, clearThreats}) {
            threatRow.add(c);
        }
        addFull(threatRow);
        conditionsChanged();
    }

    /**
     * Fills the vehicles once the conditions model has loaded (in the background), enables what needs it, and
     * shows the vehicle in force (a plan brings its own).
     */
    private void conditionsChanged() {
        if (vehicle.getItemCount() == 0 && !conditions.vehicleNames().isEmpty()) {
            fillingVehicles = true;  // adding items selects the first: that is no choice of the operator
            conditions.vehicleNames().forEach(vehicle::addItem);
            fillingVehicles = false;
        }
        boolean on = conditions.available();
        for (JComponent c : new JComponent[]{vehicle, weatherButton, placeThreat, drawNoGo, finishNoGo,
            clearThreats}) {
            c.setEnabled(on);
        }
        if (on) {
            fillingVehicles = true;
            vehicle.setSelectedItem(conditions.conditions().vehicle().name());
            fillingVehicles = false;
        }
    }

    private void buildTable() {
        routeTable.getSelectionModel().addListSelectionListener(e -> {
            if (!e.getValueIsAdjusting()) {
                model.setSelectedIndex(routeTable.getSelectedRow());
            }
        });
        JScrollPane tableScroll = new JScrollPane(routeTable);
        tableScroll.setPreferredSize(new Dimension(340, 150));
        addFull(tableScroll);
    }

    /** Adds a label, a field and a button as one row. */
    private void addRow(JComponent label, JComponent field, JComponent button) {
        GridBagConstraints c = new GridBagConstraints();
        c.gridy = row++;
        c.insets = new Insets(3, 2, 3, 2);
        c.anchor = GridBagConstraints.WEST;
        add(label, c);
        c.fill = GridBagConstraints.HORIZONTAL;
        c.weightx = 1;
        add(field, c);
        c.weightx = 0;
        c.fill = GridBagConstraints.NONE;
        add(button, c);
    }

    /** Adds a component across the panel's width. */
    private void addFull(JComponent comp) {
        GridBagConstraints c = new GridBagConstraints();
        c.gridy = row++;
        c.gridwidth = 3;
        c.insets = new Insets(4, 2, 4, 2);
        c.fill = GridBagConstraints.BOTH;
        c.weightx = 1;
        add(comp, c);
    }

    private void modeChanged(ClickMode m) {
        pickStart.setSelected(m == ClickMode.START);
        placeThreat.setSelected(m == ClickMode.THREAT);
        drawNoGo.setSelected(m == ClickMode.NO_GO);
        pickDestination.setSelected(m == ClickMode.DESTINATION);
    }

    private Component owner() {
        return SwingUtilities.getWindowAncestor(this);
    }

    private void applyTyped(JTextField field, boolean isStart) {
        try {
            LatLon p = LatLon.parse(field.getText());
            history.step(isStart ? () -> model.setStart(p) : () -> model.setDestination(p));
        } catch (IllegalArgumentException ex) {
            ErrorDialogs.advise(owner(), isStart ? "Start" : "Destination", ex.getMessage());
        }
    }

    /** Plans the routes between start and destination in the background and lists them. */
    void generate() {
        if (model.graph() == null) {
            ErrorDialogs.advise(owner(), "Generate", "Open a graph file first (File > Open graph...).");
            return;
        }
        if (model.start() == null || model.destination() == null) {
            ErrorDialogs.advise(owner(), "Generate", "Place a start and a destination first: click Pick and then "
                    + "the map, or type latitude, longitude and press Enter.");
            return;
        }
        Supplier<RoutePlanner> planner = conditions.planner();
        LatLon s = model.start();
        LatLon d = model.destination();
        generate.setEnabled(false);
        BackgroundTask.start("Generating routes", p -> {
            RoutePlanner rp = planner.get();
            RoutePlanner.Generated routes = rp.generate(s, d, p);
            p.update("the front of time against success probability", -1, -1);
            return new Generated(routes, rp.front(s, d));
        }, g -> {
            List<PlannedRoute> routes = g.routes.routes();
            tradeOff.show(g.front);
            model.setRoutes(routes);
            simulation.setPenaltyMode(false);
            simulation.clearProgress();
            int chosen = g.routes.defaultIndex();
            defaultPath = chosen >= 0 ? routes.get(chosen).path() : null;
            defaultReason = g.routes.defaultReason();
            showDefaultReason();
            if (!routes.isEmpty()) {
                model.setSelectedIndex(Math.max(chosen, 0));
            }
            showDetails();
            afterGenerate.run();
        }, () -> generate.setEnabled(true), owner(), tasks);
    }

    private record Generated(RoutePlanner.Generated routes, List<RoutePlanner.FrontRoute> front) {
    }

    /** @return the front of the last Generate (tests read it) */
    List<RoutePlanner.FrontRoute> front() {
        return tradeOff.front();
    }

    /** @return the trade-off chart */
    TradeOffPanel tradeOff() {
        return tradeOff;
    }

    private void modelChanged(PlanningModel.Change c) {
        int sel = model.selectedIndex();  // replacing the table's rows clears its selection: restore this one
        if (c == PlanningModel.Change.ENDPOINTS || c == PlanningModel.Change.GRAPH) {
            startField.setText(model.start() == null ? "" : model.start().format());
            destinationField.setText(model.destination() == null ? "" : model.destination().format());
        }
        if (c == PlanningModel.Change.ROUTES || c == PlanningModel.Change.GRAPH) {
            routeTable.setRoutes(model.routes());
        }
        if (c == PlanningModel.Change.GRAPH || c == PlanningModel.Change.ENDPOINTS
                || c == PlanningModel.Change.CONDITIONS) {
            tradeOff.show(List.of());  // the front belongs to other end points or conditions
            defaultPath = null;  // and so does the default route
            defaultReason = null;
            showDefaultReason();
        }
        if (sel >= 0 && sel < model.routes().size()) {
            if (routeTable.getSelectedRow() != sel) {
                routeTable.setRowSelectionInterval(sel, sel);
            }
        } else if (routeTable.getSelectedRow() >= 0) {
            routeTable.clearSelection();
        }
        showDetails();
    }

    /** Centres the map on a place when a "show on map" link of the details is followed. */
    void onShowOnMap(java.util.function.Consumer<LatLon> action) {
        details.onShowOnMap(action);
    }

    /** Shows a plain text in the details box (a clicked sample). */
    void setDetails(String text) {
        details.setText(text);
    }

    /** @return the details as the operator reads them, without markup (tests read it) */
    String detailsText() {
        return details.text();
    }

    /** Shows why the default route is the default; the line takes no room while there is none. */
    private void showDefaultReason() {
        defaultRoute.setText(defaultReason == null ? "" : defaultReason);
        defaultRoute.setVisible(defaultReason != null);
        revalidate();
    }

    /** @return which route the last Generate made the default and why, or "" (tests read it) */
    String defaultRouteText() {
        return defaultRoute.getText();
    }

    private void showDetails() {
        PlannedRoute r = model.selectedRoute();
        if (r == null) {
            setDetails(model.routes().isEmpty() ? "No routes yet." : "Select a route.");
            return;
        }
        details.show(r, r.path() == defaultPath ? defaultReason : null);
    }

    /** @return the vehicle names offered (tests read them) */
    List<String> vehicleChoices() {
        List<String> out = new java.util.ArrayList<>();
        for (int i = 0; i < vehicle.getItemCount(); i++) {
            out.add(vehicle.getItemAt(i));
        }
        return out;
    }
}
