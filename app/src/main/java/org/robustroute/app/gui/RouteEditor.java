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
 * it to delete it, Alt+click on the route to add one where the click is (in travel order). When drawing a new
 * route every plain click appends a checkpoint. {@link #checkpoints()} is what Save routes through; Cancel just
 * drops the copy, the route in the model is untouched until then.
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

    public RouteEditor(MapView map, MarkersLayer markers, Runnable onChange) {
        this.map = map;
        this.markers = markers;
        this.onChange = onChange;
        map.addMouseListener(this);
        map.addMouseMotionListener(this);
    }

    /** Starts editing a route through its checkpoints; {@code line} is its polyline {lats, lons}. */
    public void edit(List<LatLon> checkpoints, double[][] line) {
        points = new ArrayList<>(checkpoints);
        routeLine = line;
        active = true;
        drawing = false;
        publish();
    }

    /** Starts drawing a new route: every click adds the next checkpoint. */
    public void draw() {
        points = new ArrayList<>();
        routeLine = null;
        active = true;
        drawing = true;
        publish();
    }

    /** Ends editing (after Save or Cancel) and hides the checkpoints. */
    public void stop() {
        active = false;
        drawing = false;
        dragged = -1;
        points = new ArrayList<>();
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

    /** Moves checkpoint i. */
    public void move(int i, LatLon p) {
        points.set(i, p);
        publish();
    }

    /** Deletes checkpoint i; start and destination of an edited route cannot go below two points. */
    public boolean delete(int i) {
        if (!drawing && points.size() <= 2) {
            return false;
        }
        points.remove(i);
        publish();
        return true;
    }

    /** Adds a checkpoint at the end (drawing). */
    public void append(LatLon p) {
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
        onChange.run();
    }

    @Override
    public void mousePressed(MouseEvent e) {
        if (!active || !SwingUtilities.isLeftMouseButton(e) || e.isAltDown()) {
            return;
        }
        dragged = checkpointAt(e.getPoint());
        map.putClientProperty(MapMover.DRAG_CLAIMED, dragged >= 0);
    }

    @Override
    public void mouseDragged(MouseEvent e) {
        if (active && dragged >= 0) {
            move(dragged, map.state().toLatLon(e.getX(), e.getY()));
        }
    }

    @Override
    public void mouseReleased(MouseEvent e) {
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
