package org.robustroute.app.gui;

import java.awt.BorderLayout;
import java.awt.Component;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.function.Supplier;
import javax.swing.JButton;
import javax.swing.JCheckBox;
import javax.swing.JCheckBoxMenuItem;
import javax.swing.JPanel;
import org.robustroute.graph.routing.EdgePath;
import org.robustroute.app.gui.layer.RoutesLayer;
import org.robustroute.graph.index.LocationIndex;
import org.robustroute.robustness.sim.EdgeLocator;
import org.robustroute.robustness.sim.RoadblockSimulator;
import org.robustroute.robustness.sim.RouteSimulation;
import org.robustroute.robustness.sim.SimulationConfig;
import org.robustroute.robustness.sim.SimulationRun;
import org.robustroute.robustness.sim.SimulationSettings;

/**
 * The roadblock simulation of the listed routes: the Simulate button, the penalty-colour switch, one progress
 * row per route while it runs and the histogram of the selected route. Keeps the last finished run for the
 * report exports. Event thread only.
 */
final class SimulationPanel extends JPanel {
    private static final long serialVersionUID = 1L;

    private final transient PlanningModel model;
    private final transient ConditionsController conditions;
    private final transient RoutesLayer routesLayer;
    private final TaskPanel tasks;
    private final JButton simulate = new JButton("Simulate all routes");
    private final JButton settingsButton = new JButton("Settings...");
    /** Settings chosen in the dialog for this session; null: config/simulation.yaml, read at each run. */
    private transient SimulationSettings override;
    private final JCheckBox penaltyToggle = new JCheckBox("Penalty colours");
    private final JCheckBoxMenuItem penaltyMenuItem = new JCheckBoxMenuItem("Penalty colours");
    private final SimulationProgress progress = new SimulationProgress();
    private final HistogramPanel histogram = new HistogramPanel();
    /** The last simulation run, for the report; it belongs to the routes listed when it finished. */
    private transient SimulationRun lastRun;
    private boolean running;
    private transient Runnable settingsChanged = () -> { };

    SimulationPanel(PlanningModel model, ConditionsController conditions, RoutesLayer routesLayer, TaskPanel tasks) {
        super(new BorderLayout(0, 6));
        this.model = model;
        this.conditions = conditions;
        this.routesLayer = routesLayer;
        this.tasks = tasks;
        setName("simulationPanel");
        simulate.setName("simulate");
        penaltyToggle.setName("penaltyToggle");
        penaltyMenuItem.setName("penaltyColours");
        simulate.setToolTipText("Block each point along every listed route in turn and measure the detour (Ctrl+R)");
        simulate.setMnemonic(java.awt.event.KeyEvent.VK_S);
        penaltyToggle.setMnemonic(java.awt.event.KeyEvent.VK_P);
        simulate.addActionListener(e -> simulate(() -> { }));
        penaltyToggle.addActionListener(e -> setPenaltyMode(penaltyToggle.isSelected()));
        penaltyMenuItem.addActionListener(e -> setPenaltyMode(penaltyMenuItem.isSelected()));
        settingsButton.setName("simulationSettings");
        settingsButton.setToolTipText("Spacing or random blocks, block radius, penalty model, tolerance");
        settingsButton.addActionListener(e -> editSettings());
        JPanel simRow = new JPanel(new BorderLayout(6, 0));
        simRow.add(settingsButton, BorderLayout.WEST);
        simRow.add(simulate, BorderLayout.CENTER);
        simRow.add(penaltyToggle, BorderLayout.EAST);
        add(simRow, BorderLayout.NORTH);
        add(progress, BorderLayout.CENTER);
        add(histogram, BorderLayout.SOUTH);
        model.addListener(this::modelChanged);
    }

    private void modelChanged(PlanningModel.Change c) {
        if (c == PlanningModel.Change.GRAPH) {
            progress.begin(List.of());
            setPenaltyMode(false);
            lastRun = null;
        }
        if (c == PlanningModel.Change.ROUTES && !running) {
            progress.routesChanged(model.routes());
        }
        if (c != PlanningModel.Change.ENDPOINTS) {
            histogram.show(model.selectedRoute());
        }
    }

    /** @return the View menu's penalty-colour item, kept in step with the check box */
    JCheckBoxMenuItem penaltyMenuItem() {
        return penaltyMenuItem;
    }

    /** Switches the route colours to penalty colours and back. */
    void setPenaltyMode(boolean on) {
        penaltyToggle.setSelected(on);
        penaltyMenuItem.setSelected(on);
        routesLayer.setPenaltyMode(on);
    }

    /** Clears the progress rows (new routes were generated). */
    void clearProgress() {
        progress.begin(List.of());
    }

    /** @return the last finished simulation run, or null */
    SimulationRun lastRun() {
        return lastRun;
    }

    HistogramPanel histogram() {
        return histogram;
    }

    /** @return route i's progress bar text (tests read it) */
    public String progressText(int i) {
        return progress.progressText(i);
    }

    /** @return the text of route i's time-left label (tests read it) */
    public String timeLeftText(int i) {
        return progress.timeLeftText(i);
    }

    /** Opens the settings dialog on the settings in force (the config file is read in the background). */
    void editSettings() {
        if (override != null) {
            openSettings(override);
            return;
        }
        org.robustroute.graph.ConfigSource cs = conditions.config();
        // the dialog opens once the task has ended: opened inside it, the status bar said "Reading..." all along
        BackgroundTask.start("Reading the simulation settings", p -> SimulationConfig.load(cs),
                s -> javax.swing.SwingUtilities.invokeLater(() -> openSettings(s)), null, owner(), tasks);
    }

    private void openSettings(SimulationSettings current) {
        SimulationDialog d = new SimulationDialog(javax.swing.SwingUtilities.getWindowAncestor(this), current);
        d.setVisible(true);
        if (d.result() != null) {
            useSettings(d.result());
        }
    }

    /** Puts simulation settings in force for the next runs (the dialog's, or a plan's). */
    void useSettings(SimulationSettings s) {
        override = s;
        settingsChanged.run();
    }

    /** Runs after the settings in force changed. */
    void onSettingsChanged(Runnable r) {
        settingsChanged = r;
    }

    /** @return the settings chosen in the dialog, or null while config/simulation.yaml is used */
    SimulationSettings settingsOverride() {
        return override;
    }

    private Component owner() {
        return javax.swing.SwingUtilities.getWindowAncestor(this);
    }

    /**
     * Simulates every listed route in the background and shows the results.
     *
     * @param afterApplied run on the event thread once the results are shown (not after a cancel or failure)
     */
    void simulate(Runnable afterApplied) {
        List<PlannedRoute> routes = model.routes();
        if (running) {
            return;  // the menu's shortcut while the button is disabled
        }
        if (routes.isEmpty()) {
            ErrorDialogs.advise(owner(), "Simulate", "Generate routes first: the simulation blocks points along the "
                    + "listed routes.");
            return;
        }
        Supplier<RoutePlanner> planner = conditions.planner();
        LocationIndex index = model.lookup();
        SimulationSettings chosen = override;
        org.robustroute.graph.ConfigSource cs = conditions.config();
        progress.begin(routes.stream().map(PlannedRoute::label).toList());
        simulate.setEnabled(false);
        simulate.setText("Simulating...");
        running = true;
        AtomicBoolean applied = new AtomicBoolean();
        BackgroundTask.start("Simulating roadblocks", p -> {
            SimulationSettings settings = chosen != null ? chosen : SimulationConfig.load(cs);
            double[] expected = routes.stream().mapToDouble(r -> settings.isRandom() ? settings.randomPoints()
                    : r.lengthM() / settings.spacingM() + 1).toArray();
            List<EdgePath> paths = routes.stream().map(PlannedRoute::path).toList();
            // detours keep destination-only roads for the routes' ends, as planning does
            RoadblockSimulator sim = new RoadblockSimulator(planner.get().forRoutes(paths), new EdgeLocator(index),
                    settings);
            SimulationRun done = sim.simulate(paths, progress.runProgress(expected, p));
            // the views hold every detour's polyline: built here, not on the event thread
            return new Simulated(done, done.routes().stream().map(SimulationView::of).toList());
        }, result -> {
            SimulationRun run = result.run;
            if (model.routes() != routes) {
                ErrorDialogs.advise(owner(), "Simulate", "The routes changed while the simulation ran; its results "
                        + "were dropped. Press Simulate again.");
                return;
            }
            List<PlannedRoute> done = new ArrayList<>();
            for (int i = 0; i < routes.size(); i++) {
                RouteSimulation rs = run.routes().get(i);
                PlannedRoute r = routes.get(i).withSimulation(result.views.get(i));
                if (r.robustness() != null && r.robustness().source() != null) {
                    r = r.withRobustness(r.robustness().withIndex(r.robustness().source().with(rs.rerouteFactor())));
                }
                done.add(r);
            }
            lastRun = run;
            applied.set(true);
            model.setRoutes(done);
            setPenaltyMode(true);
            afterApplied.run();
        }, () -> {
            running = false;
            simulate.setEnabled(true);
            simulate.setText("Simulate all routes");
            if (!applied.get()) {
                progress.cancelled();
            }
        }, owner(), tasks);
    }

    private record Simulated(SimulationRun run, List<SimulationView> views) {
    }
}
