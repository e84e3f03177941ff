package org.robustroute.app.gui;

import java.util.ArrayDeque;
import java.util.Deque;
import java.util.List;
import java.util.Objects;
import java.util.function.Consumer;
import java.util.function.Supplier;
import org.robustroute.app.gui.map.LatLon;
import org.robustroute.robustness.Conditions;

/**
 * Undo and redo of the plan outside the route editor: the route list (saved edits, added, deleted and renamed
 * routes), the conditions (weather, vehicle, threats) and the end points. A step keeps the whole state before it,
 * so that undoing new conditions gives back the routes as they were planned before, with their simulations, not
 * routes planned again. When the state is changed by something that is not a step (Generate, a simulation, a
 * plan opened), the older steps no longer apply and are dropped. Event thread only.
 */
final class UndoHistory {
    /**
     * What a step changes.
     *
     * @param routes      the listed routes (compared by identity: the model copies every new list)
     * @param conditions  the conditions in force (identity), or null with plain fastest routing
     * @param start       start, or null
     * @param destination destination, or null
     */
    record State(List<PlannedRoute> routes, Conditions conditions, LatLon start, LatLon destination) {
        boolean same(State o) {
            return o != null && routes == o.routes && conditions == o.conditions && Objects.equals(start, o.start)
                    && Objects.equals(destination, o.destination);
        }

        State withRoutes(List<PlannedRoute> r) {
            return new State(r, conditions, start, destination);
        }
    }

    private final PlanningModel model;
    private Supplier<Conditions> conditions = () -> null;
    private Consumer<Conditions> putInForce = c -> { };
    private final Deque<State> undo = new ArrayDeque<>();
    private final Deque<State> redo = new ArrayDeque<>();
    /** The state the last step or undo ended in; when the model shows another, something else changed it. */
    private State lastAfter;

    UndoHistory(PlanningModel model) {
        this.model = model;
    }

    /** Connects the conditions: how to read them, and how to put them back in force without re-planning. */
    void bindConditions(Supplier<Conditions> get, Consumer<Conditions> put) {
        conditions = get;
        putInForce = put;
    }

    private State current() {
        return new State(model.routes(), conditions.get(), model.start(), model.destination());
    }

    /** Runs the change as one undo step; a change that changes nothing is no step. */
    void step(Runnable change) {
        State before = current();
        change.run();
        State after = current();
        if (after.same(before)) {
            return;
        }
        if (!before.same(lastAfter)) {
            undo.clear();  // the state changed otherwise since the last step: older steps do not apply
        }
        undo.push(before);
        redo.clear();
        lastAfter = after;
    }

    /**
     * Background work that belongs to a step replaced its routes (re-planning under new conditions): the step,
     * and a step undone meanwhile, end in the new routes.
     */
    void replaced(List<PlannedRoute> old, List<PlannedRoute> now) {
        if (lastAfter != null && lastAfter.routes == old) {
            lastAfter = lastAfter.withRoutes(now);
        }
        for (Deque<State> d : List.of(undo, redo)) {
            List<State> states = List.copyOf(d);
            d.clear();
            for (State s : states) {
                d.addLast(s.routes == old ? s.withRoutes(now) : s);
            }
        }
    }

    /** @return true when there is a step to undo that still applies */
    boolean canUndo() {
        return !undo.isEmpty() && current().same(lastAfter);
    }

    /** @return true when there is an undone step to redo that still applies */
    boolean canRedo() {
        return !redo.isEmpty() && current().same(lastAfter);
    }

    /** Takes the last step back. @return false when there is none (or it no longer applies) */
    boolean undo() {
        return swap(undo, redo);
    }

    /** Makes the last undone step again. @return false when there is none */
    boolean redo() {
        return swap(redo, undo);
    }

    private boolean swap(Deque<State> from, Deque<State> to) {
        if (from.isEmpty() || !current().same(lastAfter)) {
            return false;
        }
        to.push(current());
        State s = from.pop();
        int sel = model.selectedIndex();
        if (s.conditions != conditions.get() && s.conditions != null) {
            putInForce.accept(s.conditions);
        }
        if (!Objects.equals(s.start, model.start())) {
            model.setStart(s.start);
        }
        if (!Objects.equals(s.destination, model.destination())) {
            model.setDestination(s.destination);
        }
        if (s.routes != model.routes()) {
            model.setRoutes(s.routes);
            model.setSelectedIndex(Math.min(sel, model.routes().size() - 1));
        }
        lastAfter = current();
        // the model copied the list: the states that hold the restored one must hold the copy
        if (lastAfter.routes != s.routes) {
            replaced(s.routes, lastAfter.routes);
        }
        return true;
    }
}
