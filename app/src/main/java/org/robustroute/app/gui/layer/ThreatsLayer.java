package org.robustroute.app.gui.layer;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Path2D;
import java.util.List;
import java.util.function.Supplier;
import org.robustroute.app.gui.map.AbstractMapLayer;
import org.robustroute.app.gui.map.LatLon;
import org.robustroute.app.gui.map.MapViewState;
import org.robustroute.graph.GeoMath;
import org.robustroute.robustness.exposure.PointThreat;
import org.robustroute.robustness.exposure.ThreatZone;
import org.robustroute.robustness.exposure.Threats;

/**
 * Threats in force: point threats as their range circle (red) with a label, no-go areas filled magenta, penalty
 * zones orange; and the no-go polygon being drawn.
 */
public final class ThreatsLayer extends AbstractMapLayer {
    private final Supplier<Threats> threats;
    private volatile List<LatLon> drawing = List.of();

    /** @param threats the threats in force, read at paint time */
    public ThreatsLayer(Supplier<Threats> threats) {
        super("Threats", true);
        this.threats = threats;
    }

    /** Call when the threats changed. */
    public void refresh() {
        changed();
    }

    /** Shows the polygon being drawn (empty to hide it). */
    public void setDrawing(List<LatLon> points) {
        drawing = List.copyOf(points);
        changed();
    }

    @Override
    public void paint(Graphics2D g, MapViewState s) {
        Threats t = threats.get();
        if (t != null) {
            for (ThreatZone z : t.zones()) {
                Path2D.Double p = new Path2D.Double(Path2D.WIND_EVEN_ODD);
                for (double[][] ring : z.rings()) {
                    for (int i = 0; i < ring[0].length; i++) {
                        double x = s.screenX(ring[1][i]);
                        double y = s.screenY(ring[0][i]);
                        if (i == 0) {
                            p.moveTo(x, y);
                        } else {
                            p.lineTo(x, y);
                        }
                    }
                    p.closePath();
                }
                boolean noGo = z.mode() == ThreatZone.Mode.NO_GO;
                g.setColor(noGo ? new Color(224, 0, 224, 70) : new Color(255, 140, 0, 60));
                g.fill(p);
                g.setColor(noGo ? new Color(0xB000B0) : new Color(0xE65100));
                g.setStroke(new BasicStroke(2.5f));
                g.draw(p);
            }
            for (PointThreat pt : t.points()) {
                double x = s.screenX(pt.lon());
                double y = s.screenY(pt.lat());
                double rPx = pt.rangeM() / s.groundMetresPerPixel();
                // the ground scale at the threat's latitude differs from the centre's by well under 1 % here
                rPx *= GeoMath.metresPerDegreeLon(s.center().lat()) / GeoMath.metresPerDegreeLon(pt.lat());
                g.setColor(new Color(211, 47, 47, 45));
                g.fill(new Ellipse2D.Double(x - rPx, y - rPx, 2 * rPx, 2 * rPx));
                g.setColor(new Color(0xC62828));
                g.setStroke(new BasicStroke(1.8f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 1f,
                        new float[]{7f, 5f}, 0f));
                g.draw(new Ellipse2D.Double(x - rPx, y - rPx, 2 * rPx, 2 * rPx));
                g.setStroke(new BasicStroke(2f));
                g.fill(new Ellipse2D.Double(x - 5, y - 5, 10, 10));
                g.setFont(g.getFont().deriveFont(Font.BOLD, 11f));
                g.drawString(pt.name() + " (" + pt.kind().configName() + ")", (float) x + 8, (float) y - 6);
            }
        }
        List<LatLon> d = drawing;
        if (!d.isEmpty()) {
            Path2D.Double p = new Path2D.Double();
            for (int i = 0; i < d.size(); i++) {
                double x = s.screenX(d.get(i).lon());
                double y = s.screenY(d.get(i).lat());
                if (i == 0) {
                    p.moveTo(x, y);
                } else {
                    p.lineTo(x, y);
                }
                g.setColor(new Color(0xB000B0));
                g.fill(new Ellipse2D.Double(x - 4, y - 4, 8, 8));
            }
            g.setStroke(new BasicStroke(2f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND, 1f, new float[]{6f, 4f},
                    0f));
            g.draw(p);
        }
    }
}
