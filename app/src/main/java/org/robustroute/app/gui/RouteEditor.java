package org.robustroute.app.gui;

import java.awt.Point;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.geom.Point2D;
import java.util.ArrayList;
import java.util.List;
import javax.swing.SwingUtilities;
import org.robustroute.app.gui.layer.MarkersLayer;
import org.robustroute.app.gui.map.LatLon;
import org.robustroute.app.gui.map.MapMover;
import org.robustroute.app.gui.map.MapView;
import org.robustroute.app.gui.map.MapViewState;

/**
 * The working copy of checkpoints while a route is edited or drawn. Drag a checkpoint to move it, right-click
 * it to delete it, drag the route (or Alt+click on it) to add one there (in travel order). When drawing a new
 * route every plain click appends a checkpoint. Every change can be undone and redone; the route through the
 * checkpoints is searched again as they move ({@link LivePreview}). {@link #checkpoints()} is what Save routes
 * through; Cancel just drops the copy, the route in the model is untouched until then.
 */
public final class RouteEditor extends MouseAdapter {
    /** Pixels within which a click hits the route for Alt+click. */
    public static final int ROUTE_HIT_PX = 10;

    private final MapView map;
    private final MarkersLayer markers;
    private final Runnable onChange;
    private List<LatLon> points = new ArrayList<>();
    private double[][] routeLine;
    private boolean active;
    private boolean drawing;
    private int dragged = -1;
    private LatLon insertOnDrag;
    /** The checkpoint moved last and when (ns): moves of it in a row are one undo step, as one drag is. */
    private int lastMoved = -1;
    private long lastMoveNs;
    private final java.util.ArrayDeque<List<LatLon>> undo = new java.util.ArrayDeque<>();
    private final java.util.ArrayDeque<List<LatLon>> redo = new java.util.ArrayDeque<>();
    private final LivePreview preview = new LivePreview();

    public RouteEditor(MapView map, MarkersLayer markers, Runnable onChange) {
        this.map = map;
        this.markers = markers;
        this.onChange = onChange;
        map.addMouseListener(this);
        map.addMouseMotionListener(this);
    }

    /**
     * Routes the checkpoints again while they change, with planners from the factory (one per edit session).
     *
     * @param planner supplier of a planner under the current conditions, called off the event thread
     */
    public void previewWith(java.util.function.Supplier<RoutePlanner> planner) {
        preview.begin(planner, line -> {
            if (active) {
                routeLine = line;
                markers.setPreview(line);
            }
        });
    }

    /** @return the route through the checkpoints as last searched while editing, {lats, lons}, or null */
    public double[][] previewLine() {
        return markers.preview();
    }

    /** Takes back the last change of the checkpoints. @return false when there is none */
    public boolean undo() {
        return swap(undo, redo);
    }

    /** Makes the last undone change again. @return false when there is none */
    public boolean redo() {
        return swap(redo, undo);
    }

    private boolean swap(java.util.ArrayDeque<List<LatLon>> from, java.util.ArrayDeque<List<LatLon>> to) {
        if (!active || from.isEmpty()) {
            return false;
        }
        to.push(List.copyOf(points));
        points = new ArrayList<>(from.pop());
        lastMoved = -1;
        publish();
        return true;
    }

    /** Remembers the checkpoints before a change, for undo. */
    private void snapshot() {
        undo.push(List.copyOf(points));
        redo.clear();
        lastMoved = -1;
    }

    /** Milliseconds within which moves of the same checkpoint count as one undo step. */
    static final int MOVE_MERGE_MS = 1500;

    /** Starts editing a route through its checkpoints; {@code line} is its polyline {lats, lons}. */
    public void edit(List<LatLon> checkpoints, double[][] line) {
        points = new ArrayList<>(checkpoints);
        routeLine = line;
        active = true;
        drawing = false;
        undo.clear();
        redo.clear();
        markers.setPreview(null);
        publish();
    }

    /** Starts drawing a new route: every click adds the next checkpoint. */
    public void draw() {
        points = new ArrayList<>();
        routeLine = null;
        active = true;
        drawing = true;
        undo.clear();
        redo.clear();
        markers.setPreview(null);
        publish();
    }

    /** Ends editing (after Save or Cancel) and hides the checkpoints. */
    public void stop() {
        active = false;
        drawing = false;
        dragged = -1;
        insertOnDrag = null;
        points = new ArrayList<>();
        undo.clear();
        redo.clear();
        preview.end();
        markers.setPreview(null);
        map.putClientProperty(MapMover.DRAG_CLAIMED, Boolean.FALSE);
        publish();
    }

    public boolean isActive() {
        return active;
    }

    public boolean isDrawing() {
        return drawing;
    }

    /** @return the working checkpoints in order */
    public List<LatLon> checkpoints() {
        return List.copyOf(points);
    }

    /** Moves checkpoint i; moves of the same checkpoint in a row (a drag) are one undo step. */
    public void move(int i, LatLon p) {
        long now = System.nanoTime();
        // while the mouse holds the checkpoint every move belongs to the drag; otherwise moves close in time do
        if (i != lastMoved || dragged != i && now - lastMoveNs > MOVE_MERGE_MS * 1_000_000L) {
            snapshot();
        }
        lastMoved = i;
        lastMoveNs = now;
        points.set(i, p);
        publish();
    }

    /** Deletes checkpoint i; start and destination of an edited route cannot go below two points. */
    public boolean delete(int i) {
        if (!drawing && points.size() <= 2) {
            return false;
        }
        snapshot();
        points.remove(i);
        publish();
        return true;
    }

    /** Adds a checkpoint at the end (drawing). */
    public void append(LatLon p) {
        snapshot();
        points.add(p);
        publish();
    }

    /**
     * Inserts a checkpoint between the two existing checkpoints around the point's position along the route.
     *
     * @return the index of the new checkpoint
     */
    public int insertOnRoute(LatLon p) {
        int at = insertionIndex(points, routeLine, p);
        snapshot();
        points.add(at, p);
        publish();
        return at;
    }

    /**
     * @return where a point near the route goes among the checkpoints: after every checkpoint whose nearest
     * polyline position comes before the point's own nearest position
     */
    static int insertionIndex(List<LatLon> cps, double[][] line, LatLon p) {
        if (line == null || line[0].length < 2) {
            return Math.max(1, cps.size() - 1);
        }
        double pos = positionAlong(line, p);
        int at = 1;
        for (int i = 1; i < cps.size() - 1; i++) {
            if (positionAlong(line, cps.get(i)) < pos) {
                at = i + 1;
            }
        }
        return Math.min(at, Math.max(1, cps.size() - 1));
    }

    /** @return the nearest position on the polyline as segment index plus fraction (planar, local scale) */
    static double positionAlong(double[][] line, LatLon p) {
        double k = Math.cos(Math.toRadians(p.lat()));
        double best = Double.POSITIVE_INFINITY;
        double bestPos = 0;
        for (int i = 1; i < line[0].length; i++) {
            double ax = line[1][i - 1] * k;
            double ay = line[0][i - 1];
            double bx = line[1][i] * k - ax;
            double by = line[0][i] - ay;
            double px = p.lon() * k - ax;
            double py = p.lat() - ay;
            double len2 = bx * bx + by * by;
            double t = len2 > 0 ? Math.max(0, Math.min(1, (px * bx + py * by) / len2)) : 0;
            double dx = px - t * bx;
            double dy = py - t * by;
            double d = dx * dx + dy * dy;
            if (d < best) {
                best = d;
                bestPos = i - 1 + t;
            }
        }
        return bestPos;
    }

    /** @return the index of the checkpoint drawn under the screen point, or -1 */
    public int checkpointAt(Point pt) {
        MapViewState s = map.state();
        for (int i = points.size() - 1; i >= 0; i--) {
            Point2D.Double q = s.toScreen(points.get(i).lat(), points.get(i).lon());
            if (q.distance(pt) <= MarkersLayer.CHECKPOINT_RADIUS_PX + 2) {
                return i;
            }
        }
        return -1;
    }

    /** @return true when the screen point is within {@link #ROUTE_HIT_PX} of the edited route */
    public boolean isOnRoute(Point pt) {
        if (routeLine == null) {
            return false;
        }
        MapViewState s = map.state();
        for (int i = 1; i < routeLine[0].length; i++) {
            double d = java.awt.geom.Line2D.ptSegDist(s.screenX(routeLine[1][i - 1]), s.screenY(routeLine[0][i - 1]),
                    s.screenX(routeLine[1][i]), s.screenY(routeLine[0][i]), pt.x, pt.y);
            if (d <= ROUTE_HIT_PX) {
                return true;
            }
        }
        return false;
    }

    private void publish() {
        markers.setCheckpoints(active ? points : List.of());
        if (active) {
            preview.request(points);
        }
        onChange.run();
    }

    @Override
    public void mousePressed(MouseEvent e) {
        if (!active || !SwingUtilities.isLeftMouseButton(e) || e.isAltDown()) {
            return;
        }
        dragged = checkpointAt(e.getPoint());
        // pressing on the route (not on a checkpoint) and dragging adds a checkpoint there, as in web route planners
        insertOnDrag = dragged < 0 && !drawing && isOnRoute(e.getPoint())
                ? map.state().toLatLon(e.getX(), e.getY()) : null;
        map.putClientProperty(MapMover.DRAG_CLAIMED, dragged >= 0 || insertOnDrag != null);
    }

    @Override
    public void mouseDragged(MouseEvent e) {
        if (!active) {
            return;
        }
        if (dragged < 0 && insertOnDrag != null) {
            dragged = insertOnRoute(insertOnDrag);
            insertOnDrag = null;
            lastMoved = dragged;  // the insertion is the undo step of this drag
            lastMoveNs = System.nanoTime();
        }
        if (dragged >= 0) {
            move(dragged, map.state().toLatLon(e.getX(), e.getY()));
        }
    }

    @Override
    public void mouseReleased(MouseEvent e) {
        insertOnDrag = null;
        if (dragged >= 0) {
            dragged = -1;
            map.putClientProperty(MapMover.DRAG_CLAIMED, Boolean.FALSE);
        }
    }

    @Override
    public void mouseClicked(MouseEvent e) {
        if (!active) {
            return;
        }
        LatLon p = map.state().toLatLon(e.getX(), e.getY());
        if (SwingUtilities.isRightMouseButton(e)) {
            int i = checkpointAt(e.getPoint());
            if (i >= 0) {
                delete(i);
            }
        } else if (SwingUtilities.isLeftMouseButton(e)) {
            if (e.isAltDown() && !drawing && isOnRoute(e.getPoint())) {
                insertOnRoute(p);
            } else if (drawing && checkpointAt(e.getPoint()) < 0) {
                append(p);
            }
        }
    }
}
