package org.robustroute.app.gui;

import java.awt.Color;
import java.awt.Component;
import java.awt.Dimension;
import java.awt.Font;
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
import javax.swing.JTable;
import javax.swing.JTextField;
import javax.swing.JToggleButton;
import javax.swing.ListSelectionModel;
import javax.swing.SwingUtilities;
import javax.swing.table.DefaultTableCellRenderer;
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
    private final TaskPanel tasks;
    private final transient Runnable afterGenerate;
    private final JTextField startField = new JTextField(12);
    private final JTextField destinationField = new JTextField(12);
    private final JToggleButton pickStart = new JToggleButton("Pick");
    private final JToggleButton pickDestination = new JToggleButton("Pick");
    private final JComboBox<String> vehicle = new JComboBox<>();
    private final JButton weatherButton = new JButton("Weather...");
    private final JToggleButton placeThreat = new JToggleButton("Threat");
    private final JToggleButton drawNoGo = new JToggleButton("No-go");
    private final JButton finishNoGo = new JButton("Close");
    private final JButton clearThreats = new JButton("Clear");
    private final JButton generate = new JButton("Generate");
    private final RouteTableModel routeTableModel = new RouteTableModel();
    private final JTable routeTable = new JTable(routeTableModel);
    private final javax.swing.JEditorPane details = new javax.swing.JEditorPane("text/html", "");
    private transient java.util.function.Consumer<LatLon> showOnMap = p -> { };
    private final SimulationPanel simulation;
    private final transient RouteEditActions edits;
    private final TradeOffPanel tradeOff;
    private int row;

    /**
     * @param afterGenerate run after new routes were listed (zooms the map to them)
     */
    PlanningPanel(PlanningModel model, ConditionsController conditions, MapClicks clicks, RouteEditActions edits,
                  SimulationPanel simulation, TaskPanel tasks, Runnable afterGenerate) {
        super(new GridBagLayout());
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
        buildTable();
        addFull(tradeOff);
        addFull(edits.row());
        addFull(simulation);
        details.setName("routeDetails");
        details.setEditable(false);
        details.putClientProperty(javax.swing.JEditorPane.HONOR_DISPLAY_PROPERTIES, Boolean.TRUE);
        details.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 12));
        details.addHyperlinkListener(e -> {
            if (e.getEventType() == javax.swing.event.HyperlinkEvent.EventType.ACTIVATED) {
                followLink(e.getDescription());
            }
        });
        JScrollPane detailsScroll = new JScrollPane(details);
        detailsScroll.setPreferredSize(new Dimension(340, 190));
        addFull(detailsScroll);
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
        for (String v : conditions.vehicleNames()) {
            vehicle.addItem(v);
        }
        if (conditions.available()) {
            vehicle.setSelectedItem(conditions.conditions().vehicle().name());
        } else {
            vehicle.setEnabled(false);
            weatherButton.setEnabled(false);
        }
        vehicle.addActionListener(e -> conditions.chooseVehicle((String) vehicle.getSelectedItem()));
        conditions.addListener(() -> {
            if (conditions.conditions() != null) {
                vehicle.setSelectedItem(conditions.conditions().vehicle().name());  // a plan brings its vehicle
            }
        });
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
            c.setEnabled(conditions.available());
        }
        addFull(threatRow);
    }

    private void buildTable() {
        routeTable.setName("routeTable");
        routeTable.setSelectionMode(ListSelectionModel.SINGLE_SELECTION);
        routeTable.setRowHeight(22);
        routeTable.getColumnModel().getColumn(0).setMaxWidth(RouteTableModel.WIDTHS[0]);
        for (int c = 1; c < RouteTableModel.WIDTHS.length; c++) {
            routeTable.getColumnModel().getColumn(c).setPreferredWidth(RouteTableModel.WIDTHS[c]);
            routeTable.getColumnModel().getColumn(c).setMinWidth(RouteTableModel.WIDTHS[c] * 3 / 4);
        }
        routeTable.setTableHeader(new javax.swing.table.JTableHeader(routeTable.getColumnModel()) {
            private static final long serialVersionUID = 1L;

            @Override
            public String getToolTipText(java.awt.event.MouseEvent e) {
                int c = columnAtPoint(e.getPoint());
                return c < 0 ? null : RouteTableModel.columnTip(routeTable.convertColumnIndexToModel(c));
            }
        });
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
            if (isStart) {
                model.setStart(p);
            } else {
                model.setDestination(p);
            }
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
            List<PlannedRoute> routes = rp.generate(s, d, p);
            p.update("the front of time against success probability", -1, -1);
            return new Generated(routes, rp.front(s, d));
        }, g -> {
            List<PlannedRoute> routes = g.routes;
            tradeOff.show(g.front);
            model.setRoutes(routes);
            simulation.setPenaltyMode(false);
            simulation.clearProgress();
            if (!routes.isEmpty()) {
                model.setSelectedIndex(0);
            }
            afterGenerate.run();
        }, () -> generate.setEnabled(true), owner(), tasks);
    }

    private record Generated(List<PlannedRoute> routes, List<RoutePlanner.FrontRoute> front) {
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
            routeTableModel.setRoutes(model.routes());
        }
        if (c == PlanningModel.Change.GRAPH || c == PlanningModel.Change.ENDPOINTS
                || c == PlanningModel.Change.CONDITIONS) {
            tradeOff.show(List.of());  // the front belongs to other end points or conditions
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
        showOnMap = action;
    }

    private void followLink(String href) {
        if (href != null && href.startsWith("show:")) {
            showOnMap.accept(LatLon.parse(href.substring(5)));
        }
    }

    /** Shows a plain text in the details box (a clicked sample). */
    void setDetails(String text) {
        setHtml(RouteDetailsHtml.escape(text).replace("\n", "<br>"));
    }

    private void setHtml(String body) {
        details.setText("<html><body style='font-family: sans-serif; font-size: 11pt'>" + body + "</body></html>");
        details.setCaretPosition(0);
    }

    /** @return the details as the operator reads them, without markup (tests read it) */
    String detailsText() {
        try {
            javax.swing.text.Document d = details.getDocument();
            return d.getText(0, d.getLength()).strip();
        } catch (javax.swing.text.BadLocationException e) {
            throw new IllegalStateException(e);
        }
    }

    private void showDetails() {
        PlannedRoute r = model.selectedRoute();
        if (r == null) {
            setDetails(model.routes().isEmpty() ? "No routes yet." : "Select a route.");
            return;
        }
        setHtml(RouteDetailsHtml.of(r));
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
