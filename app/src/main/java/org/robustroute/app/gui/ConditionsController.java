package org.robustroute.app.gui;

import java.awt.Window;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.Supplier;
import java.util.logging.Logger;
import org.robustroute.app.gui.map.LatLon;
import org.robustroute.graph.ConfigSource;
import org.robustroute.graph.DataException;
import org.robustroute.graph.Graph;
import org.robustroute.graph.alt.AlternativeConfig;
import org.robustroute.graph.index.LocationIndex;
import org.robustroute.graph.osm.RoadConfig;
import org.robustroute.graph.routing.EdgePath;
import org.robustroute.graph.routing.RoutingConfig;
import org.robustroute.robustness.Conditions;
import org.robustroute.robustness.config.VehicleLoader;
import org.robustroute.robustness.exposure.PointThreat;
import org.robustroute.robustness.exposure.ThreatZone;
import org.robustroute.robustness.exposure.Threats;

/**
 * The conditions routes are planned under (vehicle, weather, threats) and the planner built from them. A change
 * re-plans every listed route through its checkpoints in the background and marks its simulation stale.
 * The conditions model (config files, the default vehicle and weather, the vehicles offered) is loaded in the
 * background when the window is built; until it is, the listeners have not been told and planners wait for it.
 * Event thread only.
 */
final class ConditionsController {
    private static final Logger LOG = Logger.getLogger(ConditionsController.class.getName());

    private final Window parent;
    private final ConfigSource config;
    private final PlanningModel model;
    private final TaskPanel tasks;
    private final List<Runnable> listeners = new CopyOnWriteArrayList<>();
    private final UndoHistory history;
    /** The weightings in force; null while the conditions model loads. */
    private WeightingFactory weightings;
    /** Completes with the first weightings (the conditions model, or plain fastest routing when it failed). */
    private final java.util.concurrent.CompletableFuture<WeightingFactory> loaded =
            new java.util.concurrent.CompletableFuture<>();
    private List<String> vehicleNames = List.of();

    ConditionsController(Window parent, ConfigSource config, PlanningModel model, TaskPanel tasks,
                         UndoHistory history) {
        this.parent = parent;
        this.config = config;
        this.model = model;
        this.tasks = tasks;
        this.history = history;
        history.bindConditions(this::conditions, this::putInForce);
        // read off the event thread: the config files, every vehicle file and the packaged ones; a Cancel of the
        // task does not stop it (it is short, and without it nothing can be planned): the result is used anyway
        java.util.concurrent.atomic.AtomicReference<Loaded> result = new java.util.concurrent.atomic.AtomicReference<>();
        BackgroundTask.start("Loading the vehicle and weather model", p -> {
            String failure = null;
            WeightingFactory w;
            try {
                w = new ConditionsWeightingFactory(RoadConfig.load(config), Conditions.load(config, null, null, null));
            } catch (DataException e) {
                failure = "conditions model unavailable, planning plain fastest routes: " + e.getMessage();
                LOG.warning(failure);
                w = new FastestWeightingFactory(config);
            }
            result.set(new Loaded(w, w instanceof ConditionsWeightingFactory ? VehicleCatalog.names(config)
                    : List.of(), failure));
            return result.get();
        }, l -> { }, () -> {
            Loaded l = result.get();
            if (l == null) {  // failed (the dialog said why): planners must not wait forever
                loaded.completeExceptionally(new DataException("the configuration in " + config + " could not be "
                        + "loaded (see the message shown at start-up): fix it and open RobustRoute again"));
                return;
            }
            weightings = l.weightings;
            vehicleNames = List.copyOf(l.vehicles);
            loaded.complete(l.weightings);
            listeners.forEach(Runnable::run);
            if (l.failure != null) {
                tasks.message(Character.toUpperCase(l.failure.charAt(0)) + l.failure.substring(1));
            }
        }, parent, tasks);
    }

    private record Loaded(WeightingFactory weightings, List<String> vehicles, String failure) {
    }

    /** @return true once the conditions model (or plain fastest routing, when it failed) is loaded */
    boolean isLoaded() {
        return weightings != null;
    }

    /** Calls the listener after every change of the conditions. */
    void addListener(Runnable l) {
        listeners.add(l);
    }

    ConfigSource config() {
        return config;
    }

    /** @return true when the conditions model loaded (vehicle, weather and threats can be chosen) */
    boolean available() {
        return weightings instanceof ConditionsWeightingFactory;
    }

    /** @return the conditions in force, or null when planning plain fastest routes */
    Conditions conditions() {
        return weightings instanceof ConditionsWeightingFactory cf ? cf.conditions() : null;
    }

    /** @return the one-line description of what routes are planned for */
    String describe() {
        return weightings == null ? "loading the vehicle and weather model..." : weightings.describe();
    }

    /**
     * Puts new conditions in force as one undo step: every listed route is planned again through its checkpoints
     * and its simulation is marked stale.
     */
    void setConditions(Conditions c) {
        if (!(weightings instanceof ConditionsWeightingFactory cf)) {
            return;
        }
        history.step(() -> {
            weightings = cf.with(c);
            listeners.forEach(Runnable::run);
            model.conditionsChanged();
            replan();
        });
    }

    /**
     * Captures the current graph and conditions on the event thread; the planner itself is built by the background
     * task that calls {@code get()}, since building a conditions weighting fills arrays over every edge (up to a
     * second on the merged graph) and reads config files.
     *
     * @return a supplier of a planner over the current graph and conditions
     */
    Supplier<RoutePlanner> planner() {
        WeightingFactory w = weightings;
        return plannerFor(model.graph(), model.lookup(), w != null ? () -> w : this::awaitWeightings);
    }

    /** @return the first weightings, waiting for the conditions model to load; call off the event thread */
    private WeightingFactory awaitWeightings() {
        try {
            return loaded.join();
        } catch (java.util.concurrent.CompletionException e) {
            throw e.getCause() instanceof DataException d ? d : e;
        }
    }

    /**
     * @return the conditions in force, for a background task: read now when the model is loaded, else (off the
     * event thread) once it is; null with plain fastest routing
     */
    Supplier<Conditions> conditionsWhenLoaded() {
        Conditions c = conditions();
        return weightings != null ? () -> c
                : () -> awaitWeightings() instanceof ConditionsWeightingFactory cf ? cf.conditions() : null;
    }

    /**
     * @param c the conditions to plan under, or null for plain fastest routing
     * @return a supplier (to call off the event thread) of a planner over the graph under the conditions
     */
    Supplier<RoutePlanner> plannerFor(Graph g, LocationIndex lookup, Conditions c) {
        return plannerFor(g, lookup, () -> {
            WeightingFactory w = awaitWeightings();  // off the event thread; done at once after the start-up
            return c != null && w instanceof ConditionsWeightingFactory cf ? cf.with(c) : w;
        });
    }

    private Supplier<RoutePlanner> plannerFor(Graph g, LocationIndex lookup, Supplier<WeightingFactory> factory) {
        ConfigSource cs = config;
        return () -> {
            RoutingConfig rc = RoutingConfig.load(cs);
            return new RoutePlanner(g, lookup, factory.get().create(g), rc.algorithm(), rc.snapMaxDistanceM())
                    .withAlternativeParams(AlternativeConfig.load(cs)).withActiveLandmarks(rc.activeLandmarks());
        };
    }

    /** Puts conditions in force without planning the listed routes again (a plan brings its own routes). */
    void putInForce(Conditions c) {
        if (weightings instanceof ConditionsWeightingFactory cf) {
            weightings = cf.with(c);
            listeners.forEach(Runnable::run);
            model.conditionsChanged();
        }
    }

    private void replan() {
        List<PlannedRoute> routes = model.routes();
        if (routes.isEmpty() || model.graph() == null) {
            return;
        }
        model.markSimulationsStale();
        List<PlannedRoute> staleRoutes = model.routes();
        Supplier<RoutePlanner> plannerFactory = planner();
        BackgroundTask.start("Re-planning under new conditions", p -> {
            RoutePlanner planner = plannerFactory.get();
            List<PlannedRoute> out = new ArrayList<>();
            List<String> dropped = new ArrayList<>();
            for (int i = 0; i < staleRoutes.size(); i++) {
                p.update("route " + staleRoutes.get(i).label(), i, staleRoutes.size());
                PlannedRoute r = staleRoutes.get(i);
                try {
                    EdgePath path = planner.route(r.checkpoints());
                    RobustnessView rob = planner.robustness(path);
                    if (rob != null && r.simulation() != null && r.simulation().source() != null) {
                        // the stale simulation's re-route factor stays in the index until it is run again
                        rob = rob.withIndex(rob.source().with(r.simulation().source().rerouteFactor()));
                    }
                    out.add(r.replanned(path, rob));
                } catch (DataException e) {
                    dropped.add(r.label() + " (" + e.getMessage() + ")");
                }
            }
            return new Replanned(out, dropped);
        }, res -> {
            if (model.routes() != staleRoutes) {
                history.replaced(staleRoutes, List.copyOf(res.routes));  // for a redo of the undone change
                return;  // the operator changed the routes meanwhile; theirs win
            }
            model.setRoutes(res.routes);
            history.replaced(staleRoutes, model.routes());
            if (!res.dropped.isEmpty()) {
                ErrorDialogs.advise(parent, "Re-planning", "These routes cannot be driven under the new conditions "
                        + "and were removed: " + String.join("; ", res.dropped));
            }
        }, null, parent, tasks);
    }

    private record Replanned(List<PlannedRoute> routes, List<String> dropped) {
    }

    /** @return the vehicles of the config folder and of the packaged defaults; empty until the model loaded */
    List<String> vehicleNames() {
        return vehicleNames;
    }

    /** Loads the named vehicle and puts it in force. */
    void chooseVehicle(String name) {
        Conditions c = conditions();
        if (c == null || name == null || name.equals(c.vehicle().name())) {
            return;
        }
        try {
            setConditions(c.withVehicle(VehicleLoader.load(config, name)));
        } catch (DataException e) {
            ErrorDialogs.show(parent, "Loading vehicle " + name, e);
        }
    }

    /** Opens the weather dialog and puts its result in force. */
    void editWeather() {
        if (conditions() == null) {
            return;
        }
        ConfigSource cs = config;
        // the presets are files: read in the background, then the dialog opens once the task has ended
        BackgroundTask.start("Reading the weather presets", p -> WeatherDialog.loadPresets(cs),
                presets -> javax.swing.SwingUtilities.invokeLater(() -> {
                    Conditions c = conditions();
                    WeatherDialog d = new WeatherDialog(parent, presets, c.weather());
                    d.setVisible(true);
                    if (d.result() != null) {
                        setConditions(c.withWeather(d.result()));
                    }
                }), null, parent, tasks);
    }

    /** Asks for a point threat at the position and adds it. */
    void placeThreatAt(LatLon p) {
        Conditions c = conditions();
        if (c == null) {
            return;
        }
        ThreatDialog d = new ThreatDialog(parent, p, c.settings().threatHeightM());
        d.setVisible(true);
        if (d.result() != null) {
            List<PointThreat> pts = new ArrayList<>(c.threats().points());
            pts.add(d.result());
            setConditions(c.withThreats(new Threats(pts, c.threats().zones(), "drawn in the GUI")));
        }
    }

    /**
     * Adds a no-go area through the corners.
     *
     * @return false (after telling the operator) when there are fewer than three corners
     */
    boolean addNoGo(List<LatLon> corners) {
        Conditions c = conditions();
        if (c == null) {
            return true;
        }
        if (corners.size() < 3) {
            ErrorDialogs.advise(parent, "No-go area", "An area needs at least three corners: press No-go area and "
                    + "click them on the map first.");
            return false;
        }
        double[] lats = corners.stream().mapToDouble(LatLon::lat).toArray();
        double[] lons = corners.stream().mapToDouble(LatLon::lon).toArray();
        List<ThreatZone> zones = new ArrayList<>(c.threats().zones());
        zones.add(new ThreatZone("no-go " + (zones.size() + 1), ThreatZone.Mode.NO_GO, 0,
                Collections.singletonList(new double[][]{lats, lons})));
        setConditions(c.withThreats(new Threats(c.threats().points(), zones, "drawn in the GUI")));
        return true;
    }

    /** Removes every threat. */
    void clearThreats() {
        if (conditions() != null) {
            setConditions(conditions().withThreats(Threats.NONE));
        }
    }
}
