package org.robustroute.app.gui.layer;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Path2D;
import java.util.List;
import java.util.function.Supplier;
import org.robustroute.app.gui.PlanningModel;
import org.robustroute.app.gui.SimulationView;
import org.robustroute.app.gui.map.AbstractMapLayer;
import org.robustroute.app.gui.map.LatLon;
import org.robustroute.app.gui.map.MapViewState;

/**
 * Start (green pin with a dot), destination (red pin with a square), the checkpoints of the route being edited
 * or drawn (numbered white circles), and the sample point the user clicked with its detour (dashed cyan) and penalty.
 */
public final class MarkersLayer extends AbstractMapLayer {
    /** Radius of a checkpoint marker, pixels; clicks within it hit the checkpoint. */
    public static final int CHECKPOINT_RADIUS_PX = 7;
    /** Colour of the start pin (a white dot in it). */
    public static final Color START_COLOUR = new Color(0x2E7D32);
    /** Colour of the destination pin (a white square in it). */
    public static final Color DESTINATION_COLOUR = new Color(0xC62828);
    private final PlanningModel model;
    private volatile List<LatLon> checkpoints = List.of();
    private volatile SimulationView.Sample sample;
    private volatile double[][] preview;
    private volatile Supplier<String> sampleLabel = () -> "";

    public MarkersLayer(PlanningModel model) {
        super("Checkpoints", true);
        this.model = model;
        model.addListener(c -> changed());
    }

    /** Shows these checkpoints (the route editor's working copy); an empty list hides them. */
    public void setCheckpoints(List<LatLon> points) {
        checkpoints = List.copyOf(points);
        changed();
    }

    /** Shows a clicked sample point with its detour and a label, or nothing for null. */
    public void setSample(SimulationView.Sample s, String label) {
        sample = s;
        sampleLabel = () -> label;
        changed();
    }

    public SimulationView.Sample sample() {
        return sample;
    }

    /** Shows the route through the edited checkpoints as last searched ({lats, lons}), or nothing for null. */
    public void setPreview(double[][] line) {
        preview = line;
        changed();
    }

    /** @return the previewed route, or null */
    public double[][] preview() {
        return preview;
    }

    @Override
    public void paint(Graphics2D g, MapViewState s) {
        SimulationView.Sample smp = sample;
        if (smp != null) {
            if (smp.detourLats().length > 1) {
                Path2D.Float p = new Path2D.Float();
                EdgePainter.append(p, smp.detourLats(), smp.detourLons(), s);
                g.setStroke(new BasicStroke(4f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND, 1f,
                        new float[]{8f, 6f}, 0f));
                g.setColor(new Color(0x00, 0xB8, 0xD4));
                g.draw(p);
            }
            double x = s.screenX(smp.lon());
            double y = s.screenY(smp.lat());
            g.setColor(PenaltyColours.of(smp.penaltyS(), PenaltyColours.worstFinite(model.routes())));
            g.fill(new Ellipse2D.Double(x - 7, y - 7, 14, 14));
            g.setColor(Color.BLACK);
            g.setStroke(new BasicStroke(2f));
            g.draw(new Ellipse2D.Double(x - 7, y - 7, 14, 14));
            g.drawLine((int) x - 10, (int) y - 10, (int) x + 10, (int) y + 10);
            String text = sampleLabel.get();
            g.setFont(g.getFont().deriveFont(Font.BOLD, 12f));
            int w = g.getFontMetrics().stringWidth(text);
            g.setColor(new Color(255, 255, 255, 225));
            g.fillRoundRect((int) x + 12, (int) y - 24, w + 10, 20, 6, 6);
            g.setColor(Color.BLACK);
            g.drawString(text, (int) x + 17, (int) y - 9);
        }
        double[][] pv = preview;
        if (pv != null && pv[0].length > 1 && !checkpoints.isEmpty()) {
            Path2D.Float p = new Path2D.Float();
            EdgePainter.append(p, pv[0], pv[1], s);
            g.setStroke(new BasicStroke(5f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND, 1f,
                    new float[]{10f, 6f}, 0f));
            g.setColor(new Color(0x15, 0x65, 0xC0, 200));
            g.draw(p);
        }
        List<LatLon> cps = checkpoints;
        for (int i = 0; i < cps.size(); i++) {
            LatLon c = cps.get(i);
            double x = s.screenX(c.lon());
            double y = s.screenY(c.lat());
            int r = CHECKPOINT_RADIUS_PX;
            g.setColor(Color.WHITE);
            g.fill(new Ellipse2D.Double(x - r, y - r, 2 * r, 2 * r));
            g.setColor(new Color(0x1565C0));
            g.setStroke(new BasicStroke(2.5f));
            g.draw(new Ellipse2D.Double(x - r, y - r, 2 * r, 2 * r));
            g.setFont(g.getFont().deriveFont(Font.BOLD, 9f));
            String n = Integer.toString(i + 1);
            g.drawString(n, (float) (x - g.getFontMetrics().stringWidth(n) / 2.0), (float) (y + 3.5));
        }
        // symbols, not letters: the routes are lettered A, B, C, D, ...
        pin(g, s, model.start(), START_COLOUR, false);
        pin(g, s, model.destination(), DESTINATION_COLOUR, true);
    }

    private static void pin(Graphics2D g, MapViewState s, LatLon p, Color c, boolean square) {
        if (p == null) {
            return;
        }
        double x = s.screenX(p.lon());
        double y = s.screenY(p.lat());
        Path2D.Double pin = new Path2D.Double();
        pin.moveTo(x, y);
        pin.lineTo(x - 8, y - 14);
        pin.curveTo(x - 12, y - 30, x + 12, y - 30, x + 8, y - 14);
        pin.closePath();
        g.setColor(c);
        g.fill(pin);
        g.setColor(Color.WHITE);
        g.setStroke(new BasicStroke(1.5f));
        g.draw(pin);
        if (square) {
            g.fill(new java.awt.geom.Rectangle2D.Double(x - 3.5, y - 23.5, 7, 7));
        } else {
            g.fill(new Ellipse2D.Double(x - 4, y - 24, 8, 8));
        }
    }
}
