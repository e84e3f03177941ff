package org.robustroute.app.gui;

import java.awt.Component;
import java.awt.GridLayout;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Consumer;
import java.util.function.Supplier;
import javax.swing.JButton;
import javax.swing.JPanel;
import org.robustroute.app.gui.map.LatLon;
import org.robustroute.graph.routing.EdgePath;

/**
 * The buttons of the route editor (Edit route, Draw new, Save, Cancel) and what they do: Save routes through the
 * edited checkpoints in the background and replaces the route, or adds the drawn one (refused when it runs exactly
 * like another listed route). Deleting and renaming routes; undo and redo of the checkpoints while editing, and
 * otherwise of the plan's steps ({@link UndoHistory}: route list, conditions, end points). Event thread only.
 */
final class RouteEditActions {
    private final PlanningModel model;
    private final ConditionsController conditions;
    private final TaskPanel tasks;
    private final Supplier<Component> parent;
    private final JButton editRoute = new JButton("Edit route");
    private final JButton drawRoute = new JButton("Draw new");
    private final JButton saveEdit = new JButton("Save");
    private final JButton cancelEdit = new JButton("Cancel");
    private final JPanel row = new JPanel(new GridLayout(1, 4, 4, 0));
    private final List<Consumer<Boolean>> activeListeners = new ArrayList<>();
    private RouteEditor editor;
    private int editedIndex = -1;
    private final UndoHistory history;

    RouteEditActions(PlanningModel model, ConditionsController conditions, TaskPanel tasks,
                     Supplier<Component> parent, UndoHistory history) {
        this.model = model;
        this.history = history;
        this.conditions = conditions;
        this.tasks = tasks;
        this.parent = parent;
        editRoute.setName("editRoute");
        drawRoute.setName("drawRoute");
        saveEdit.setName("saveEdit");
        cancelEdit.setName("cancelEdit");
        editRoute.setToolTipText("Drag checkpoints to move them, right-click to delete, Alt+click on the route to add");
        drawRoute.setToolTipText("Click the map to place checkpoints in order, then Save");
        editRoute.setMnemonic(java.awt.event.KeyEvent.VK_E);
        drawRoute.setMnemonic(java.awt.event.KeyEvent.VK_N);
        saveEdit.setMnemonic(java.awt.event.KeyEvent.VK_V);
        cancelEdit.setToolTipText("Drop the changes (Esc)");
        editRoute.addActionListener(e -> startEdit());
        drawRoute.addActionListener(e -> startDraw());
        saveEdit.addActionListener(e -> saveEdit());
        cancelEdit.addActionListener(e -> cancelEdit());
        row.add(editRoute);
        row.add(drawRoute);
        row.add(saveEdit);
        row.add(cancelEdit);
    }

    /** Connects the editor the buttons drive; its changes update the buttons. */
    void attach(RouteEditor e) {
        editor = e;
        editorChanged();
    }

    /** @return the row of buttons */
    JPanel row() {
        return row;
    }

    /** Calls the listener with true while an edit runs and false after it. */
    void addActiveListener(Consumer<Boolean> l) {
        activeListeners.add(l);
    }

    private void startEdit() {
        PlannedRoute r = model.selectedRoute();
        if (r == null) {
            ErrorDialogs.advise(parent.get(), "Edit route", "Select a route in the list first.");
            return;
        }
        editedIndex = model.selectedIndex();
        editor.edit(r.checkpoints(), r.path().polyline());
        editor.previewWith(conditions.planner());
    }

    private void startDraw() {
        if (model.graph() == null) {
            ErrorDialogs.advise(parent.get(), "Draw route", "Open a graph file first (File > Open graph...).");
            return;
        }
        editedIndex = -1;
        editor.draw();
        editor.previewWith(conditions.planner());
    }

    /** Ends the edit without saving (Cancel, Esc). */
    void cancel() {
        if (editor.isActive()) {
            cancelEdit();
        }
    }

    private void cancelEdit() {
        editor.stop();
        editedIndex = -1;
    }

    private void saveEdit() {
        List<LatLon> cps = editor.checkpoints();
        if (cps.size() < 2) {
            ErrorDialogs.advise(parent.get(), "Save route", "A route needs at least two checkpoints: click the map to "
                    + "add more, or Cancel.");
            return;
        }
        Supplier<RoutePlanner> plannerFactory = conditions.planner();
        int index = editedIndex;
        saveEdit.setEnabled(false);
        BackgroundTask.start("Routing through " + cps.size() + " checkpoints", p -> {
            RoutePlanner planner = plannerFactory.get();
            EdgePath path = planner.route(cps);
            return new Routed(path, planner.robustness(path));
        }, routed -> {
            EdgePath path = routed.path;
            String same = sameAs(path, index);
            if (same != null) {
                ErrorDialogs.advise(parent.get(), "Save route", "Through these checkpoints the route runs exactly "
                        + "like route " + same + ", which is listed already: move a checkpoint, or Cancel.");
                return;
            }
            editor.stop();
            List<PlannedRoute> l = new ArrayList<>(model.routes());
            if (index >= 0 && index < l.size()) {
                l.set(index, l.get(index).withPath(cps, path, routed.robustness));
                changeRoutes(l, index);
            } else {
                int free = freeSlot(l);
                l.add(new PlannedRoute(RouteColours.label(free), RouteColours.colour(free), cps, path,
                        routed.robustness, null, false));
                changeRoutes(l, l.size() - 1);
            }
            editedIndex = -1;
        }, this::editorChanged, parent.get(), tasks);
    }

    private record Routed(EdgePath path, RobustnessView robustness) {
    }

    /** @return the label of another listed route with the same edges, or null */
    private String sameAs(EdgePath path, int except) {
        List<PlannedRoute> routes = model.routes();
        for (int i = 0; i < routes.size(); i++) {
            if (i != except && java.util.Arrays.equals(routes.get(i).path().edges(), path.edges())) {
                return routes.get(i).label();
            }
        }
        return null;
    }

    /** @return the first route number whose label no listed route uses */
    private static int freeSlot(List<PlannedRoute> routes) {
        java.util.Set<String> used = new java.util.HashSet<>();
        routes.forEach(r -> used.add(r.label()));
        int i = 0;
        while (used.contains(RouteColours.label(i))) {
            i++;
        }
        return i;
    }

    /** Replaces the route list as one undo step and selects a route. */
    private void changeRoutes(List<PlannedRoute> next, int select) {
        history.step(() -> {
            model.setRoutes(next);
            model.setSelectedIndex(select);
        });
    }

    /**
     * Undoes the last change of the checkpoints while editing, otherwise the last step of the plan: a change of
     * the route list, the conditions (weather, vehicle, threats) or the end points.
     */
    boolean undo() {
        return editor.isActive() ? editor.undo() : history.undo();
    }

    /** Redoes what {@link #undo} took back. */
    boolean redo() {
        return editor.isActive() ? editor.redo() : history.redo();
    }

    /** Shows a route of the trade-off view: selects it when it is listed, else adds it to the list. */
    void showOrAdd(RoutePlanner.FrontRoute f) {
        List<PlannedRoute> routes = model.routes();
        for (int k = 0; k < routes.size(); k++) {
            if (java.util.Arrays.equals(routes.get(k).path().edges(), f.route().path().edges())) {
                model.setSelectedIndex(k);
                return;
            }
        }
        addRoute(f.checkpoints(), f.route().path(), f.robustness());
    }

    /** Adds a route (from the trade-off view) to the list and selects it (one undo step). */
    void addRoute(List<LatLon> checkpoints, EdgePath path, RobustnessView robustness) {
        List<PlannedRoute> l = new ArrayList<>(model.routes());
        int free = freeSlot(l);
        l.add(new PlannedRoute(RouteColours.label(free), RouteColours.colour(free), checkpoints, path, robustness,
                null, false));
        changeRoutes(l, l.size() - 1);
    }

    /** Removes the selected route from the list (one undo step). */
    void deleteSelected() {
        int i = model.selectedIndex();
        if (i < 0 || editor.isActive()) {
            ErrorDialogs.advise(parent.get(), "Delete route", "Select a route in the list first (and finish an edit).");
            return;
        }
        List<PlannedRoute> l = new ArrayList<>(model.routes());
        l.remove(i);
        changeRoutes(l, Math.min(i, l.size() - 1));
    }

    /** Asks for a new name of the selected route. */
    void renameSelected() {
        PlannedRoute r = model.selectedRoute();
        if (r == null) {
            ErrorDialogs.advise(parent.get(), "Rename route", "Select a route in the list first.");
            return;
        }
        Object name = javax.swing.JOptionPane.showInputDialog(parent.get(), "New name of route " + r.label()
                + " (up to " + MAX_LABEL + " characters):", "Rename route", javax.swing.JOptionPane.PLAIN_MESSAGE,
                null, null, r.label());
        if (name != null) {
            String why = rename(model.selectedIndex(), name.toString());
            if (why != null) {
                ErrorDialogs.advise(parent.get(), "Rename route", why);
            }
        }
    }

    /** Longest route name, characters. */
    static final int MAX_LABEL = 16;

    /**
     * Renames route i (one undo step).
     *
     * @return why the name was refused, or null when the route was renamed
     */
    String rename(int i, String name) {
        String n = name.strip();
        if (n.isEmpty() || n.length() > MAX_LABEL) {
            return "A route name has 1 to " + MAX_LABEL + " characters; '" + n + "' has " + n.length() + ".";
        }
        for (int k = 0; k < model.routes().size(); k++) {
            if (k != i && model.routes().get(k).label().equals(n)) {
                return "Route " + n + " exists already: pick another name.";
            }
        }
        List<PlannedRoute> l = new ArrayList<>(model.routes());
        l.set(i, l.get(i).withLabel(n));
        changeRoutes(l, i);
        return null;
    }

    /** Enables the buttons that fit the editor's state. */
    void editorChanged() {
        boolean on = editor != null && editor.isActive();
        editRoute.setEnabled(!on);
        drawRoute.setEnabled(!on);
        saveEdit.setEnabled(on);
        cancelEdit.setEnabled(on);
        activeListeners.forEach(l -> l.accept(on));
    }
}
