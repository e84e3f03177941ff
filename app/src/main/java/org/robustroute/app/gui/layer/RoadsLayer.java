package org.robustroute.app.gui.layer;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.geom.Path2D;
import java.util.EnumMap;
import java.util.Map;
import org.robustroute.graph.index.LocationIndex;
import org.robustroute.app.gui.map.AbstractMapLayer;
import org.robustroute.app.gui.map.MapViewState;
import org.robustroute.graph.EdgeKind;
import org.robustroute.graph.Graph;

/**
 * The road network styled by OSM class; minor classes are left out when zoomed far out. Only edges in view are
 * drawn (asked from the spatial index); the view buffers the picture.
 */
public final class RoadsLayer extends AbstractMapLayer {
    private final Graph graph;
    private final LocationIndex lookup;

    public RoadsLayer(Graph graph, LocationIndex lookup) {
        super("Roads", true);
        this.graph = graph;
        this.lookup = lookup;
    }

    @Override
    public boolean cacheable() {
        return true;
    }

    @Override
    public void paint(Graphics2D g, MapViewState s) {
        Map<RoadStyle, Path2D.Float> paths = new EnumMap<>(RoadStyle.class);
        double scale = s.scale();
        lookup.edgesInBox(s.visibleBox(), e -> {
            if (graph.edgeKind(e) != EdgeKind.ROAD) {
                return;
            }
            RoadStyle st = RoadStyle.of(graph.roadClass(e));
            if (scale > st.maxScale || !EdgePainter.drawnDirection(graph, e)) {
                return;
            }
            EdgePainter.append(paths.computeIfAbsent(st, k -> new Path2D.Float()), graph, e, s);
        });
        RoadStyle[] order = RoadStyle.values();
        // casing under the minor roads first, then from least to most important so that main roads stay on top
        for (int i = order.length - 1; i >= 0; i--) {
            Path2D.Float p = paths.get(order[i]);
            if (p == null) {
                continue;
            }
            if (order[i] != RoadStyle.TRACK) {
                g.setColor(new Color(0, 0, 0, 60));
                g.setStroke(new BasicStroke(((BasicStroke) order[i].stroke).getLineWidth() + 1.5f,
                        BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
                g.draw(p);
            }
            g.setColor(order[i].color);
            g.setStroke(order[i].stroke);
            g.draw(p);
        }
    }
}
