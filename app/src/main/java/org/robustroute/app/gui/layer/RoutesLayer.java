package org.robustroute.app.gui.layer;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.geom.Path2D;
import java.util.List;
import org.robustroute.app.gui.PlannedRoute;
import org.robustroute.app.gui.PlanningModel;
import org.robustroute.app.gui.SimulationView;
import org.robustroute.app.gui.map.AbstractMapLayer;
import org.robustroute.app.gui.map.MapViewState;

/**
 * The listed routes in their colours. When a route is selected the others are dimmed and it is drawn on top.
 * In penalty mode the selected route is coloured piece by piece by the penalty of the nearest sample
 * ({@link PenaltyColours}) and the others are grey, so that a road shared by two routes shows one route's
 * penalties; with no route selected every simulated route is coloured. Routes without a simulation keep their
 * own colour.
 */
public final class RoutesLayer extends AbstractMapLayer {
    /** Colour of the routes not selected while penalty colours are on. */
    public static final Color OTHER_ROUTE_GREY = new Color(0x37474F);
    private final PlanningModel model;
    private volatile boolean penaltyMode;

    public RoutesLayer(PlanningModel model) {
        super("Routes", true);
        this.model = model;
        model.addListener(c -> changed());
    }

    /** Switches between route colours and penalty colours. */
    public void setPenaltyMode(boolean on) {
        if (penaltyMode != on) {
            penaltyMode = on;
            changed();
        }
    }

    public boolean isPenaltyMode() {
        return penaltyMode;
    }

    @Override
    public void paint(Graphics2D g, MapViewState s) {
        List<PlannedRoute> routes = model.routes();
        int sel = model.selectedIndex();
        double worst = PenaltyColours.worstFinite(routes);
        for (int i = 0; i < routes.size(); i++) {
            if (i != sel) {
                paintRoute(g, s, routes.get(i), sel >= 0, false, worst);
            }
        }
        if (sel >= 0 && sel < routes.size()) {
            paintRoute(g, s, routes.get(sel), false, true, worst);
        }
    }

    private void paintRoute(Graphics2D g, MapViewState s, PlannedRoute r, boolean dim, boolean selected,
                            double worstS) {
        double[][] pl = r.path().polyline();
        if (pl[0].length < 2) {
            return;
        }
        float width = selected ? 7f : 5f;
        Path2D.Float path = new Path2D.Float();
        EdgePainter.append(path, pl[0], pl[1], s);
        g.setStroke(new BasicStroke(width + 2.5f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.setColor(new Color(255, 255, 255, dim ? 70 : 200));
        g.draw(path);
        SimulationView sim = r.simulation();
        if (penaltyMode && sim != null && !sim.samples().isEmpty() && !dim) {
            paintPenalties(g, s, pl, sim, width, worstS);
            return;
        }
        g.setStroke(new BasicStroke(width, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        Color c = penaltyMode && dim ? OTHER_ROUTE_GREY : r.colour();
        g.setColor(dim ? new Color(c.getRed(), c.getGreen(), c.getBlue(), penaltyMode ? 150 : 80) : c);
        g.draw(path);
    }

    private static void paintPenalties(Graphics2D g, MapViewState s, double[][] pl, SimulationView sim,
                                       float width, double worstS) {
        List<SimulationView.Sample> samples = sim.samples();
        int k = 0;
        g.setStroke(new BasicStroke(width, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        for (int i = 1; i < pl[0].length; i++) {
            double midLat = (pl[0][i - 1] + pl[0][i]) / 2;
            double midLon = (pl[1][i - 1] + pl[1][i]) / 2;
            // samples are in travel order: move on while the next one is nearer to this piece
            while (k + 1 < samples.size() && dist2(samples.get(k + 1), midLat, midLon)
                    <= dist2(samples.get(k), midLat, midLon)) {
                k++;
            }
            g.setColor(PenaltyColours.of(samples.get(k).penaltyS(), worstS));
            g.draw(new java.awt.geom.Line2D.Double(s.screenX(pl[1][i - 1]), s.screenY(pl[0][i - 1]),
                    s.screenX(pl[1][i]), s.screenY(pl[0][i])));
        }
    }

    private static double dist2(SimulationView.Sample a, double lat, double lon) {
        double dy = a.lat() - lat;
        double dx = (a.lon() - lon) * Math.cos(Math.toRadians(lat));
        return dx * dx + dy * dy;
    }
}
