package org.robustroute.app.gui;

import org.robustroute.graph.index.LocationIndex;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import org.robustroute.app.gui.map.LatLon;
import org.robustroute.graph.Graph;

/**
 * What the operator is working on: the graph, start and destination, the listed routes and which one is
 * selected. Lives on the event thread; background work hands results back there. Listeners hear every change.
 */
public final class PlanningModel {
    /** What changed, so listeners can skip work. */
    public enum Change { GRAPH, ENDPOINTS, ROUTES, SELECTION, CONDITIONS }

    private Graph graph;
    private LocationIndex lookup;
    private String graphName;
    private LatLon start;
    private LatLon destination;
    private List<PlannedRoute> routes = List.of();
    private int selected = -1;
    private final List<java.util.function.Consumer<Change>> listeners = new CopyOnWriteArrayList<>();

    public void addListener(java.util.function.Consumer<Change> l) {
        listeners.add(l);
    }

    private void fire(Change c) {
        listeners.forEach(l -> l.accept(c));
    }

    /** Replaces the graph; routes and end points are cleared. */
    public void setGraph(Graph g, LocationIndex l, String name) {
        this.graph = g;
        this.lookup = l;
        this.graphName = name;
        this.start = null;
        this.destination = null;
        this.routes = List.of();
        this.selected = -1;
        fire(Change.GRAPH);
    }

    public Graph graph() {
        return graph;
    }

    public LocationIndex lookup() {
        return lookup;
    }

    public String graphName() {
        return graphName;
    }

    public LatLon start() {
        return start;
    }

    public LatLon destination() {
        return destination;
    }

    public void setStart(LatLon p) {
        start = p;
        fire(Change.ENDPOINTS);
    }

    public void setDestination(LatLon p) {
        destination = p;
        fire(Change.ENDPOINTS);
    }

    /** @return the listed routes, unmodifiable */
    public List<PlannedRoute> routes() {
        return routes;
    }

    /** Replaces the listed routes; the selection is kept when it still exists. */
    public void setRoutes(List<PlannedRoute> r) {
        routes = List.copyOf(r);
        if (selected >= routes.size()) {
            selected = -1;
        }
        fire(Change.ROUTES);
    }

    /** Replaces one route. */
    public void setRoute(int index, PlannedRoute r) {
        List<PlannedRoute> copy = new ArrayList<>(routes);
        copy.set(index, r);
        routes = List.copyOf(copy);
        fire(Change.ROUTES);
    }

    /** Marks every simulation result as belonging to older conditions. */
    public void markSimulationsStale() {
        routes = routes.stream().map(PlannedRoute::markedStale).toList();
        fire(Change.ROUTES);
    }

    /** Tells listeners that the conditions (vehicle, weather, threats) changed. */
    public void conditionsChanged() {
        fire(Change.CONDITIONS);
    }

    /** @return the box around the listed routes and, when there are routes, the start and destination pins */
    public org.robustroute.graph.BBox routesBounds() {
        org.robustroute.graph.BBox b = org.robustroute.graph.BBox.empty();
        for (PlannedRoute r : routes) {
            double[][] pl = r.path().polyline();
            for (int i = 0; i < pl[0].length; i++) {
                b = b.extend(pl[0][i], pl[1][i]);
            }
        }
        for (LatLon p : new LatLon[]{start, destination}) {
            if (p != null && !b.isEmpty()) {
                b = b.extend(p.lat(), p.lon());
            }
        }
        return b;
    }

    /** @return index of the selected route, -1 when none */
    public int selectedIndex() {
        return selected;
    }

    /** @return the selected route or null */
    public PlannedRoute selectedRoute() {
        return selected >= 0 && selected < routes.size() ? routes.get(selected) : null;
    }

    public void setSelectedIndex(int i) {
        int n = i >= 0 && i < routes.size() ? i : -1;
        if (n != selected) {
            selected = n;
            fire(Change.SELECTION);
        }
    }
}
