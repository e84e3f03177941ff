package org.robustroute.app.gui;

import java.awt.Component;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.function.Function;
import java.util.function.Supplier;
import javax.swing.JFileChooser;
import javax.swing.JOptionPane;
import javax.swing.filechooser.FileNameExtensionFilter;
import org.robustroute.graph.DataException;
import org.robustroute.graph.Graph;
import org.robustroute.graph.GraphFile;
import org.robustroute.graph.index.LocationIndex;
import org.robustroute.graph.routing.EdgePath;
import org.robustroute.robustness.Conditions;
import org.robustroute.robustness.config.VehicleLoader;
import org.robustroute.robustness.sim.SimulationConfig;
import org.robustroute.robustness.sim.SimulationSettings;
import org.robustroute.graph.util.Checksums;

/**
 * Plan files: save, save as, open and the recent plans, and the "unsaved changes" question before work would be
 * lost (closing the window, opening another graph or plan, the wizard's new graph). A plan counts as changed
 * when end points, routes or conditions changed since it was saved or opened. Reads and writes run in the
 * background. Event thread only.
 */
final class PlanController {
    /** Answers to the unsaved-changes question, as the buttons read. */
    static final String SAVE = "Save plan...";
    static final String DISCARD = "Discard changes";
    static final String CANCEL = "Cancel";

    private final MainFrame frame;
    private final PlanningModel model;
    private final ConditionsController conditions;
    private final SimulationPanel simulation;
    private final TaskPanel tasks;
    private final RecentFiles recent;
    private final Function<Graph, LocationIndex> lookupFactory;
    private Runnable recentChanged = () -> { };
    private Path planFile;
    private long revision;
    private long savedRevision;

    PlanController(MainFrame frame, PlanningModel model, ConditionsController conditions, SimulationPanel simulation,
                   TaskPanel tasks, RecentFiles recent, Function<Graph, LocationIndex> lookupFactory) {
        this.frame = frame;
        this.model = model;
        this.conditions = conditions;
        this.simulation = simulation;
        this.tasks = tasks;
        this.recent = recent;
        this.lookupFactory = lookupFactory;
        model.addListener(c -> {
            if (c == PlanningModel.Change.GRAPH) {
                planFile = null;
                savedRevision = ++revision;  // a new graph starts an empty plan: nothing to lose yet
            } else if (c != PlanningModel.Change.SELECTION) {
                revision++;
            }
        });
        simulation.onSettingsChanged(() -> revision++);  // the settings are part of the plan
    }

    /** Runs after the recent plans changed (the menu lists them again). */
    void onRecentChanged(Runnable r) {
        recentChanged = r;
    }

    /** @return the recent plan files, newest first */
    List<Path> recentPlans() {
        return recent.list();
    }

    /** @return true when there is work that a save would keep and that changed since the last save or open */
    boolean isDirty() {
        boolean hasWork = model.start() != null || model.destination() != null || !model.routes().isEmpty();
        return hasWork && revision != savedRevision;
    }

    /** @return the plan file saved or opened last, or null */
    Path planFile() {
        return planFile;
    }

    /**
     * Asks whether to save unsaved changes before the action, then runs it unless the operator cancels (after a
     * save, once the file is written).
     *
     * @param action what is about to happen, for the question, for example "Open another graph"
     */
    void confirmThen(String action, Runnable proceed) {
        if (!isDirty()) {
            proceed.run();
            return;
        }
        Object[] options = {SAVE, DISCARD, CANCEL};
        int answer = JOptionPane.showOptionDialog(frame, "The plan has unsaved changes (end points, routes or "
                        + "conditions).\n" + action + " anyway?", action, JOptionPane.YES_NO_CANCEL_OPTION,
                JOptionPane.WARNING_MESSAGE, null, options, SAVE);
        if (answer == 0) {
            saveAs(proceed);
        } else if (answer == 1) {
            proceed.run();
        }
    }

    /** Saves to the current plan file, or asks for one. */
    void save() {
        if (planFile == null) {
            saveAs(() -> { });
        } else {
            write(planFile, () -> { });
        }
    }

    /** Asks for a file (confirming an overwrite) and saves; then runs the follow-up. */
    void saveAs(Runnable then) {
        if (frame.graphFile() == null) {
            ErrorDialogs.advise(frame, "Save plan", "The graph shown was not opened from a file, and a plan refers "
                    + "to its graph file: open a graph file first (File > Open graph...).");
            return;
        }
        Path p = chooseFile(frame, planFile, PlanFile.EXTENSION, "RobustRoute plan", true);
        if (p != null) {
            write(p, then);
        }
    }

    /**
     * Asks for a file to open or save; a save gets the extension added and an existing file is replaced only when
     * the operator confirms.
     *
     * @return the file, or null when cancelled
     */
    static Path chooseFile(Component parent, Path current, String ext, String description, boolean save) {
        JFileChooser fc = new JFileChooser(current == null ? null : current.toAbsolutePath().getParent().toFile());
        fc.setFileFilter(new FileNameExtensionFilter(description + " (*." + ext + ")", ext));
        if (current != null) {
            fc.setSelectedFile(current.toFile());
        }
        int r = save ? fc.showSaveDialog(parent) : fc.showOpenDialog(parent);
        if (r != JFileChooser.APPROVE_OPTION) {
            return null;
        }
        Path p = fc.getSelectedFile().toPath();
        if (save && !p.getFileName().toString().toLowerCase(Locale.ROOT).endsWith("." + ext)) {
            p = p.resolveSibling(p.getFileName() + "." + ext);
        }
        return save && !confirmOverwrite(parent, p) ? null : p;
    }

    /** @return true when the file does not exist or the operator agrees to replace it */
    static boolean confirmOverwrite(Component parent, Path p) {
        return !Files.exists(p) || JOptionPane.showConfirmDialog(parent, p.getFileName() + " already exists in "
                + p.toAbsolutePath().getParent() + ".\nReplace it?", "Replace file",
                JOptionPane.YES_NO_OPTION, JOptionPane.WARNING_MESSAGE) == JOptionPane.YES_OPTION;
    }

    /**
     * Writes the plan of what is shown to the file in the background. Call on the event thread.
     *
     * @param then run on the event thread once the file is written
     */
    void write(Path file, Runnable then) {
        Plan plan = capture();
        long at = revision;
        SimulationSettings chosen = simulation.settingsOverride();
        org.robustroute.graph.ConfigSource cs = conditions.config();
        BackgroundTask.start("Saving plan " + file.getFileName(), p -> {
            // the settings in force: the dialog's, else config/simulation.yaml's (read here, off the event thread)
            PlanFile.write(plan.withSimulation(Plan.Simulation.of(chosen != null ? chosen : SimulationConfig.load(cs))),
                    file);
            return file;
        }, f -> {
            planFile = f;
            savedRevision = at;
            recent.add(f);
            recentChanged.run();
            tasks.message("Saved plan " + f);
            then.run();
        }, null, frame, tasks);
    }

    private Plan capture() {
        if (frame.graphFile() == null) {
            throw new DataException("the graph shown was not opened from a file: open a graph file before saving "
                    + "a plan");
        }
        Conditions c = conditions.conditions();
        List<Plan.Route> routes = new ArrayList<>();
        boolean simulated = !model.routes().isEmpty();
        for (PlannedRoute r : model.routes()) {
            routes.add(new Plan.Route(r.label(), r.colour().getRGB() & 0xFFFFFF, r.checkpoints()));
            simulated &= r.simulation() != null && !r.stale();
        }
        return new Plan(frame.graphFile().toAbsolutePath(), frame.graphSha256(), model.start(), model.destination(),
                c == null ? null : c.vehicle().name(), c == null ? null : c.weather(),
                c == null ? org.robustroute.robustness.exposure.Threats.NONE : c.threats(), simulated, null, routes);
    }

    /** Asks for a plan file and opens it (after the unsaved-changes question). */
    void chooseAndOpen() {
        confirmThen("Open a plan", () -> {
            Path p = chooseFile(frame, planFile, PlanFile.EXTENSION, "RobustRoute plan", false);
            if (p != null) {
                open(p);
            }
        });
    }

    /**
     * Opens a plan in the background: reads it, opens its graph (unless that very file is shown), puts its
     * conditions in force and routes through its checkpoints; then runs the simulation again when the plan had
     * one. Says so when the graph file changed since the plan was saved. Call on the event thread.
     */
    void open(Path file) {
        Graph shownGraph = model.graph();
        LocationIndex shownLookup = model.lookup();
        Path shownFile = frame.graphFile();
        String shownSha = frame.graphSha256();
        Supplier<Conditions> current = conditions.conditionsWhenLoaded();
        BackgroundTask.start("Opening plan " + file.getFileName(), p -> {
            Plan plan = PlanFile.read(file);
            if (!Files.isRegularFile(plan.graphFile())) {
                throw new DataException("plan file " + file + " refers to graph file " + plan.graphFile()
                        + ", which does not exist: put the graph back there or open the graph and plan again");
            }
            p.update("checking " + plan.graphFile().getFileName(), -1, -1);
            String sha = Checksums.sha256(plan.graphFile(), "graph file");
            Graph g = shownGraph;
            LocationIndex lookup = shownLookup;
            boolean reuse = shownGraph != null && plan.graphFile().equals(shownFile) && sha.equals(shownSha);
            if (!reuse) {
                p.update("reading " + plan.graphFile().getFileName(), -1, -1);
                g = GraphFile.read(plan.graphFile());
                p.update("indexing edges", -1, -1);
                lookup = lookupFactory.apply(g);
            }
            Conditions c = current.get();
            if (c != null && plan.weather() != null) {
                c = c.withWeather(plan.weather()).withThreats(plan.threats());
                if (plan.vehicle() != null && !plan.vehicle().equals(c.vehicle().name())) {
                    c = c.withVehicle(VehicleLoader.load(conditions.config(), plan.vehicle()));
                }
            }
            // a version 1 plan has no simulation settings: those in force stay
            SimulationSettings sim = plan.simulation() == null ? null
                    : plan.simulation().over(SimulationConfig.load(conditions.config()));
            RoutePlanner planner = conditions.plannerFor(g, lookup, c).get();
            List<PlannedRoute> routes = new ArrayList<>();
            for (int i = 0; i < plan.routes().size(); i++) {
                Plan.Route r = plan.routes().get(i);
                p.update("route " + r.label(), i, plan.routes().size());
                EdgePath path = planner.route(r.checkpoints());
                routes.add(new PlannedRoute(r.label(), new java.awt.Color(r.colourRgb()), r.checkpoints(), path,
                        planner.robustness(path), null, false));
            }
            return new Opened(plan, g, lookup, sha, reuse, c, sim, routes);
        }, o -> shown(file, o), null, frame, tasks);
    }

    private record Opened(Plan plan, Graph graph, LocationIndex lookup, String sha, boolean reused,
                          Conditions conditions, SimulationSettings simulation, List<PlannedRoute> routes) {
    }

    private void shown(Path file, Opened o) {
        if (!o.reused) {
            frame.showGraph(o.graph, o.lookup, o.plan.graphFile(), o.sha);
        }
        if (o.conditions != null) {
            conditions.putInForce(o.conditions);
        }
        if (o.simulation != null) {
            simulation.useSettings(o.simulation);
        }
        model.setStart(o.plan.start());
        model.setDestination(o.plan.destination());
        model.setRoutes(o.routes);
        model.setSelectedIndex(o.routes.isEmpty() ? -1 : 0);
        simulation.setPenaltyMode(false);
        simulation.clearProgress();
        frame.zoomToRoutes();
        planFile = file;
        savedRevision = revision;
        recent.add(file);
        recentChanged.run();
        tasks.message("Opened plan " + file);
        if (!o.sha.equals(o.plan.graphSha256())) {
            ErrorDialogs.advise(frame, "Plan opened on a changed graph", "The graph file " + o.plan.graphFile()
                    + " changed since the plan was saved (its SHA-256 differs). The routes were planned again "
                    + "through their checkpoints on the file as it is now: times and paths may differ.");
        }
        if (o.plan.simulated() && !o.routes.isEmpty()) {
            simulation.simulate(() -> savedRevision = revision);
        }
    }
}
