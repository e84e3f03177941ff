package org.robustroute.app.gui.layer;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.GradientPaint;
import java.awt.Graphics2D;
import java.awt.Rectangle;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.function.Supplier;
import org.robustroute.app.gui.PlanningModel;
import org.robustroute.app.gui.map.AbstractMapLayer;
import org.robustroute.app.gui.map.MapLayer;
import org.robustroute.app.gui.map.MapViewState;
import org.robustroute.graph.LasClass;

/**
 * The key to the map's colours in the lower right corner: the penalty scale (green to the worst finite penalty
 * over all routes in red, magenta for a cut) while penalty colours are on, the land classes while that layer
 * shows, and the road classes. Painted last, over everything else.
 */
public final class LegendLayer extends AbstractMapLayer {
    private static final int PAD = 8;
    private static final int ROW = 16;
    private static final int SWATCH = 12;
    private static final int BAR_W = 120;

    private final PlanningModel model;
    private final RoutesLayer routes;
    private final Supplier<List<MapLayer>> layers;
    private volatile Rectangle cutSwatch;
    private volatile List<String> lastLines = List.of();

    /**
     * @param layers the map's layers, to see which are shown
     */
    public LegendLayer(PlanningModel model, RoutesLayer routes, Supplier<List<MapLayer>> layers) {
        super("Legend", true);
        this.model = model;
        this.routes = routes;
        this.layers = layers;
        model.addListener(c -> changed());
        routes.addChangeListener(this::changed);
    }

    /** One line of the legend: a swatch (or the penalty bar) and its text. */
    private record Line(String text, Color colour, boolean bar, boolean heading) {
    }

    private boolean shows(Class<?> type) {
        return layers.get().stream().anyMatch(l -> type.isInstance(l) && l.isVisible());
    }

    private List<Line> lines() {
        List<Line> out = new ArrayList<>();
        if (routes.isPenaltyMode() && routes.isVisible()) {
            double worst = PenaltyColours.worstFinite(model.routes());
            out.add(new Line("Roadblock penalty", null, false, true));
            out.add(new Line(String.format(Locale.ROOT, "0 to +%.1f min (worst of all routes)", worst / 60), null,
                    true, false));
            out.add(new Line("cut: no detour", PenaltyColours.CUT, false, false));
        }
        if (model.start() != null || model.destination() != null) {
            out.add(new Line("start (pin with a dot)", MarkersLayer.START_COLOUR, false, false));
            out.add(new Line("destination (pin with a square)", MarkersLayer.DESTINATION_COLOUR, false, false));
        }
        if (shows(LandClassLayer.class)) {
            out.add(new Line("Land classes", null, false, true));
            out.add(new Line("fields and grass", opaque(LandClassLayer.colour(LasClass.LOW_VEGETATION)), false, false));
            out.add(new Line("scrub", opaque(LandClassLayer.colour(LasClass.MEDIUM_VEGETATION)), false, false));
            out.add(new Line("forest", opaque(LandClassLayer.colour(LasClass.HIGH_VEGETATION)), false, false));
            out.add(new Line("buildings", opaque(LandClassLayer.colour(LasClass.BUILDING)), false, false));
            out.add(new Line("water", opaque(LandClassLayer.colour(LasClass.WATER)), false, false));
        }
        if (shows(RoadsLayer.class)) {
            out.add(new Line("Roads", null, false, true));
            out.add(new Line("motorway, trunk", RoadStyle.MAJOR.color, false, false));
            out.add(new Line("primary", RoadStyle.PRIMARY.color, false, false));
            out.add(new Line("secondary", RoadStyle.SECONDARY.color, false, false));
            out.add(new Line("tertiary", RoadStyle.TERTIARY.color, false, false));
            out.add(new Line("minor, residential", RoadStyle.MINOR.color, false, false));
            out.add(new Line("track", RoadStyle.TRACK.color, false, false));
        }
        return out;
    }

    private static Color opaque(int argb) {
        return new Color(argb & 0xFFFFFF);
    }

    /** @return the texts of the legend as last painted, headings included (tests read them) */
    public List<String> lastLines() {
        return lastLines;
    }

    /** @return where the cut swatch was last painted in view pixels, or null when the penalty key is not shown */
    public Rectangle cutSwatch() {
        return cutSwatch;
    }

    @Override
    public void paint(Graphics2D g, MapViewState s) {
        List<Line> lines = lines();
        lastLines = lines.stream().map(Line::text).toList();
        cutSwatch = null;
        if (lines.isEmpty()) {
            return;
        }
        Font plain = g.getFont().deriveFont(Font.PLAIN, 11f);
        Font bold = plain.deriveFont(Font.BOLD);
        int textW = 0;
        for (Line l : lines) {
            textW = Math.max(textW, g.getFontMetrics(l.heading ? bold : plain).stringWidth(l.text)
                    + (l.heading ? 0 : SWATCH + 6));
        }
        int w = Math.max(textW, BAR_W) + 2 * PAD;
        int barRows = (int) lines.stream().filter(Line::bar).count();
        int h = lines.size() * ROW + barRows * ROW + 2 * PAD;
        int x0 = s.width() - w - 10;
        int y0 = s.height() - h - 10;
        g.setColor(new Color(255, 255, 255, 225));
        g.fillRoundRect(x0, y0, w, h, 8, 8);
        g.setColor(new Color(0x999999));
        g.setStroke(new BasicStroke(1f));
        g.drawRoundRect(x0, y0, w, h, 8, 8);
        int y = y0 + PAD;
        for (Line l : lines) {
            int base = y + ROW - 4;
            if (l.heading) {
                g.setFont(bold);
                g.setColor(Color.BLACK);
                g.drawString(l.text, x0 + PAD, base);
            } else if (l.bar) {
                int mid = x0 + PAD + BAR_W / 2;
                g.setPaint(new GradientPaint(x0 + PAD, 0, PenaltyColours.of(0, 1), mid, 0, PenaltyColours.of(0.5, 1)));
                g.fillRect(x0 + PAD, y + 2, BAR_W / 2, SWATCH);
                g.setPaint(new GradientPaint(mid, 0, PenaltyColours.of(0.5, 1), x0 + PAD + BAR_W, 0,
                        PenaltyColours.of(1, 1)));
                g.fillRect(mid, y + 2, BAR_W - BAR_W / 2, SWATCH);
                g.setFont(plain);
                g.setColor(Color.BLACK);
                g.drawString(l.text, x0 + PAD, base + ROW);
                y += ROW;
            } else {
                g.setColor(l.colour);
                g.fillRect(x0 + PAD, y + 2, SWATCH, SWATCH);
                g.setColor(new Color(0x555555));
                g.drawRect(x0 + PAD, y + 2, SWATCH, SWATCH);
                if (l.colour == PenaltyColours.CUT) {
                    cutSwatch = new Rectangle(x0 + PAD, y + 2, SWATCH, SWATCH);
                }
                g.setFont(plain);
                g.setColor(Color.BLACK);
                g.drawString(l.text, x0 + PAD + SWATCH + 6, base);
            }
            y += ROW;
        }
    }
}
