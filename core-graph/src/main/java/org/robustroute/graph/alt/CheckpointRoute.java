package org.robustroute.graph.alt;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.function.BiFunction;
import org.robustroute.graph.Weighting;
import org.robustroute.graph.routing.EdgePath;
import org.robustroute.graph.routing.Router;
import org.robustroute.graph.routing.Snap;

/**
 * A route forced through ordered checkpoints (the route editor's via points): the fastest path of each leg between
 * consecutive points, joined. Adding, moving or deleting a checkpoint recomputes only the legs that touch it; the
 * other legs are kept. Legs are immutable paths, so {@link #copy()} is cheap (the editor's cancel keeps one).
 * Not thread-safe.
 */
public final class CheckpointRoute {
    private final Weighting weighting;
    private final BiFunction<Snap, Snap, EdgePath> legRouter;
    private final List<Snap> points;
    /** legs.get(i) runs from points.get(i) to points.get(i + 1); null when there is no path. */
    private final List<EdgePath> legs;
    private int legSearches;

    /**
     * @param router routes one leg (snap to snap)
     * @param points start, checkpoints in order, destination: at least two points
     */
    public CheckpointRoute(Router router, List<Snap> points) {
        this(router.weighting(), router::route, points);
    }

    /**
     * @param weighting the weighting the legs are costed with (for joining them)
     * @param legRouter the cheapest path between two points, or null when there is none
     * @param points    start, checkpoints in order, destination: at least two points
     */
    public CheckpointRoute(Weighting weighting, BiFunction<Snap, Snap, EdgePath> legRouter, List<Snap> points) {
        if (points == null || points.size() < 2) {
            throw new IllegalArgumentException("a route needs at least a start and a destination, got "
                    + (points == null ? 0 : points.size()) + " point(s)");
        }
        this.weighting = weighting;
        this.legRouter = legRouter;
        this.points = new ArrayList<>(points);
        this.legs = new ArrayList<>();
        for (int i = 1; i < points.size(); i++) {
            legs.add(search(points.get(i - 1), points.get(i)));
        }
    }

    private CheckpointRoute(CheckpointRoute o) {
        this.weighting = o.weighting;
        this.legRouter = o.legRouter;
        this.points = new ArrayList<>(o.points);
        this.legs = new ArrayList<>(o.legs);
        this.legSearches = o.legSearches;
    }

    private EdgePath search(Snap a, Snap b) {
        legSearches++;
        return legRouter.apply(a, b);
    }

    /** @return an independent copy with the same points and legs (no search is run) */
    public CheckpointRoute copy() {
        return new CheckpointRoute(this);
    }

    /** @return the points in order: start, checkpoints, destination (unmodifiable) */
    public List<Snap> points() {
        return Collections.unmodifiableList(points);
    }

    /** @return the legs in order, a null entry where a leg has no path (unmodifiable) */
    public List<EdgePath> legs() {
        return Collections.unmodifiableList(legs);
    }

    /** @return true when every leg has a path */
    public boolean isComplete() {
        return !legs.contains(null);
    }

    /** @return the legs joined, or null when a leg has no path */
    public EdgePath route() {
        return isComplete() ? EdgePath.concat(weighting, legs) : null;
    }

    /** @return leg searches run since construction (construction included), to show what an edit cost */
    public int legSearches() {
        return legSearches;
    }

    /**
     * Inserts a point so that it becomes {@code points().get(index)}: 0 makes it the new start, {@code size} the
     * new destination. Recomputes the one or two legs touching it.
     */
    public void add(int index, Snap point) {
        if (index < 0 || index > points.size()) {
            throw new IndexOutOfBoundsException("checkpoint index " + index + " outside 0.." + points.size());
        }
        points.add(index, point);
        if (index == 0) {
            legs.add(0, search(point, points.get(1)));
        } else if (index == points.size() - 1) {
            legs.add(search(points.get(index - 1), point));
        } else {
            legs.set(index - 1, search(points.get(index - 1), point));
            legs.add(index, search(point, points.get(index + 1)));
        }
    }

    /** Moves point {@code index} (start and destination included) and recomputes the legs touching it. */
    public void move(int index, Snap point) {
        checkIndex(index);
        points.set(index, point);
        if (index > 0) {
            legs.set(index - 1, search(points.get(index - 1), point));
        }
        if (index < points.size() - 1) {
            legs.set(index, search(point, points.get(index + 1)));
        }
    }

    /**
     * Deletes point {@code index}. A checkpoint's two legs become one new leg; deleting the start or the
     * destination drops its leg without a search. At least two points must remain.
     */
    public void remove(int index) {
        checkIndex(index);
        if (points.size() <= 2) {
            throw new IllegalArgumentException("cannot delete point " + index + ": a route needs at least a start "
                    + "and a destination");
        }
        points.remove(index);
        if (index == 0) {
            legs.remove(0);
        } else if (index == points.size()) {
            legs.remove(legs.size() - 1);
        } else {
            legs.remove(index);
            legs.set(index - 1, search(points.get(index - 1), points.get(index)));
        }
    }

    private void checkIndex(int index) {
        if (index < 0 || index >= points.size()) {
            throw new IndexOutOfBoundsException("checkpoint index " + index + " outside 0.." + (points.size() - 1));
        }
    }
}
