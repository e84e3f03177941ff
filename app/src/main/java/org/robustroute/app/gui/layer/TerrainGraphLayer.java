package org.robustroute.app.gui.layer;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.geom.Path2D;
import org.robustroute.graph.index.LocationIndex;
import org.robustroute.app.gui.map.AbstractMapLayer;
import org.robustroute.app.gui.map.MapViewState;
import org.robustroute.graph.EdgeKind;
import org.robustroute.graph.Graph;

/** The off-road part of the graph: terrain grid edges (green) and road-terrain links (blue). Off by default. */
public final class TerrainGraphLayer extends AbstractMapLayer {
    /** Projected metres per pixel above which the grid is not drawn: it would be a solid smear. */
    public static final double MAX_SCALE = 15;
    private final Graph graph;
    private final LocationIndex lookup;

    public TerrainGraphLayer(Graph graph, LocationIndex lookup) {
        super("Terrain graph", false);
        this.graph = graph;
        this.lookup = lookup;
    }

    @Override
    public boolean cacheable() {
        return true;
    }

    @Override
    public void paint(Graphics2D g, MapViewState s) {
        if (s.scale() > MAX_SCALE) {
            g.setColor(new Color(0x2E7D32));
            g.drawString("Terrain graph: zoom in to see it", 12, 20);
            return;
        }
        Path2D.Float terrain = new Path2D.Float();
        Path2D.Float links = new Path2D.Float();
        lookup.edgesInBox(s.visibleBox(), e -> {
            EdgeKind k = graph.edgeKind(e);
            if (k == EdgeKind.ROAD || !EdgePainter.drawnDirection(graph, e)) {
                return;
            }
            EdgePainter.append(k == EdgeKind.TERRAIN ? terrain : links, graph, e, s);
        });
        g.setStroke(new BasicStroke(0.8f));
        g.setColor(new Color(46, 125, 50, 140));
        g.draw(terrain);
        g.setColor(new Color(21, 101, 192, 170));
        g.draw(links);
    }
}
