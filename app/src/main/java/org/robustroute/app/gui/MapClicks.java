package org.robustroute.app.gui;

import java.awt.Cursor;
import java.awt.Point;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.Consumer;
import javax.swing.JLabel;
import javax.swing.SwingUtilities;
import org.robustroute.app.gui.layer.MarkersLayer;
import org.robustroute.app.gui.layer.ThreatsLayer;
import org.robustroute.app.gui.map.LatLon;
import org.robustroute.app.gui.map.MapMover;
import org.robustroute.app.gui.map.MapView;
import org.robustroute.app.gui.map.MapViewState;

/**
 * What a plain left click on the map does (place the start or destination, a threat, a corner of a no-go area, or
 * show the simulated sample under it), and the cursor position in the status bar. Event thread only.
 */
final class MapClicks {
    /** What a plain left click on the map does. */
    enum ClickMode { NONE, START, DESTINATION, THREAT, NO_GO }

    /** Pixels within which a click hits a simulated sample point. */
    static final int SAMPLE_HIT_PX = 10;

    private final MapView map;
    private final MapMover mover;
    private final PlanningModel model;
    private final ConditionsController conditions;
    private final UndoHistory history;
    private final MarkersLayer markers;
    private final ThreatsLayer threats;
    private final RouteEditor editor;
    private final Consumer<String> details;
    private final List<Consumer<ClickMode>> modeListeners = new CopyOnWriteArrayList<>();
    private final List<LatLon> noGoPoints = new ArrayList<>();
    private ClickMode mode = ClickMode.NONE;

    /**
     * @param details shows a text in the route details box
     */
    MapClicks(MapView map, MapMover mover, PlanningModel model, ConditionsController conditions, UndoHistory history,
              MarkersLayer markers, ThreatsLayer threats, RouteEditor editor, Consumer<String> details) {
        this.history = history;
        this.map = map;
        this.mover = mover;
        this.model = model;
        this.conditions = conditions;
        this.markers = markers;
        this.threats = threats;
        this.editor = editor;
        this.details = details;
    }

    /** Shows the cursor position in the label and handles clicks. */
    void install(JLabel cursorLabel) {
        map.addMouseMotionListener(new MouseAdapter() {
            @Override
            public void mouseMoved(MouseEvent e) {
                showCursor(cursorLabel, e);
            }

            @Override
            public void mouseDragged(MouseEvent e) {
                showCursor(cursorLabel, e);
            }
        });
        map.addMouseListener(new MouseAdapter() {
            @Override
            public void mouseClicked(MouseEvent e) {
                if (!mover.isDragging() && SwingUtilities.isLeftMouseButton(e)) {
                    clicked(map.state().toLatLon(e.getX(), e.getY()), e.getPoint());
                }
            }
        });
    }

    private void showCursor(JLabel label, MouseEvent e) {
        LatLon p = map.state().toLatLon(e.getX(), e.getY());
        label.setText(String.format(Locale.ROOT, "%.5f N  %.5f E   (%.1f m/px)", p.lat(), p.lon(),
                map.state().groundMetresPerPixel()));
    }

    /** Calls the listener with every new mode (the toggle buttons follow it). */
    void addModeListener(Consumer<ClickMode> l) {
        modeListeners.add(l);
    }

    ClickMode mode() {
        return mode;
    }

    /** Sets what the next plain left click on the map does. */
    void setMode(ClickMode m) {
        mode = m;
        modeListeners.forEach(l -> l.accept(m));
        map.setCursor(Cursor.getPredefinedCursor(m == ClickMode.NONE ? Cursor.DEFAULT_CURSOR
                : Cursor.CROSSHAIR_CURSOR));
    }

    /** Starts drawing a no-go area: the next clicks are its corners. */
    void startNoGo(boolean on) {
        noGoPoints.clear();
        threats.setDrawing(noGoPoints);
        setMode(on ? ClickMode.NO_GO : ClickMode.NONE);
    }

    /** Closes the no-go area drawn so far and puts it in force. */
    void finishNoGo() {
        if (conditions.conditions() == null || !conditions.addNoGo(List.copyOf(noGoPoints))) {
            return;
        }
        noGoPoints.clear();
        threats.setDrawing(noGoPoints);
        setMode(ClickMode.NONE);
    }

    private void clicked(LatLon p, Point screen) {
        if (editor.isActive()) {
            return;  // the route editor handles clicks while it runs
        }
        switch (mode) {
            case START -> {
                history.step(() -> model.setStart(p));
                setMode(model.destination() == null ? ClickMode.DESTINATION : ClickMode.NONE);
            }
            case DESTINATION -> {
                history.step(() -> model.setDestination(p));
                setMode(ClickMode.NONE);
            }
            case THREAT -> {
                setMode(ClickMode.NONE);
                conditions.placeThreatAt(p);
            }
            case NO_GO -> {
                noGoPoints.add(p);
                threats.setDrawing(noGoPoints);
            }
            default -> showSampleAt(screen);
        }
    }

    /** Pixels within which a click hits a route and selects it. */
    static final int ROUTE_HIT_PX = 8;

    /**
     * @return the index of the listed route drawn nearest the screen point within {@link #ROUTE_HIT_PX}, the
     * selected one first when it is hit; -1 when none
     */
    int routeAt(Point pt) {
        MapViewState s = map.state();
        List<PlannedRoute> routes = model.routes();
        int sel = model.selectedIndex();
        if (sel >= 0 && distance(routes.get(sel), s, pt) <= ROUTE_HIT_PX) {
            return sel;
        }
        int best = -1;
        double bestD = ROUTE_HIT_PX;
        for (int i = 0; i < routes.size(); i++) {
            double d = distance(routes.get(i), s, pt);
            if (d <= bestD) {
                bestD = d;
                best = i;
            }
        }
        return best;
    }

    private static double distance(PlannedRoute r, MapViewState s, Point pt) {
        double[][] l = r.path().polyline();
        double best = Double.POSITIVE_INFINITY;
        for (int i = 1; i < l[0].length; i++) {
            best = Math.min(best, java.awt.geom.Line2D.ptSegDist(s.screenX(l[1][i - 1]), s.screenY(l[0][i - 1]),
                    s.screenX(l[1][i]), s.screenY(l[0][i]), pt.x, pt.y));
        }
        return best;
    }

    /**
     * Shows the detour and penalty of the selected route's sample nearest the click, within a few pixels; a click
     * on another route selects it.
     */
    private void showSampleAt(Point pt) {
        PlannedRoute r = model.selectedRoute();
        if (r == null || r.simulation() == null || !showSample(r, pt)) {
            markers.setSample(null, "");
            int hit = routeAt(pt);
            if (hit >= 0 && hit != model.selectedIndex()) {
                model.setSelectedIndex(hit);
            }
        }
    }

    /** @return true when a sample of the route is within {@link #SAMPLE_HIT_PX} of the point (and now shown) */
    private boolean showSample(PlannedRoute r, Point pt) {
        MapViewState s = map.state();
        SimulationView.Sample best = null;
        double bestD = SAMPLE_HIT_PX;
        for (SimulationView.Sample smp : r.simulation().samples()) {
            double d = s.toScreen(smp.lat(), smp.lon()).distance(pt);
            if (d <= bestD) {
                bestD = d;
                best = smp;
            }
        }
        if (best == null) {
            return false;
        }
        String label = best.isCut() ? "cut: no detour" : best.detourLats().length == 0
                ? "not affected: +0.0 min" : String.format(Locale.ROOT, "detour +%.1f min", best.penaltyS() / 60);
        markers.setSample(best, label);
        details.accept(String.format(Locale.ROOT, "Roadblock at %.5f, %.5f on route %s%n%s%n", best.lat(),
                best.lon(), r.label(), best.isCut() ? "The block cuts the route: no detour reaches the destination."
                        : String.format(Locale.ROOT, "Penalty %.0f s (%.1f min); detour drawn dashed, %d points",
                        best.penaltyS(), best.penaltyS() / 60, best.detourLats().length)));
        return true;
    }
}
