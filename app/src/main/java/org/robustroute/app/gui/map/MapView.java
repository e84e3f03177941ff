package org.robustroute.app.gui.map;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.Font;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.event.ComponentAdapter;
import java.awt.event.ComponentEvent;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.Consumer;
import java.util.logging.Level;
import java.util.logging.Logger;
import javax.swing.JComponent;
import org.robustroute.graph.BBox;

/**
 * The map component. It owns the one {@link MapViewState}; a pan or zoom replaces it and repaints. Layers are
 * painted in list order; the picture of each cacheable layer is drawn off the event thread and kept off-screen
 * until the state or the layer changes ({@link LayerBuffers}). A layer that throws is skipped, its error is
 * logged once and written at the bottom of the map, and the other layers still show. A scale bar is drawn on top.
 */
public final class MapView extends JComponent {
    private static final Logger LOG = Logger.getLogger(MapView.class.getName());
    private static final long serialVersionUID = 1L;

    private transient MapViewState state = MapViewState.of(49.97, 11.58, 10, 800, 600);
    private final transient List<MapLayer> layers = new CopyOnWriteArrayList<>();
    private final transient LayerBuffers buffers = new LayerBuffers(this);
    private final transient Map<MapLayer, String> failures = new HashMap<>();
    private final transient List<Consumer<MapViewState>> stateListeners = new CopyOnWriteArrayList<>();
    private transient BBox home;

    public MapView() {
        setPreferredSize(new Dimension(900, 650));
        setOpaque(true);
        setBackground(new Color(0xF2EFE9));
        setFocusable(true);
        addComponentListener(new ComponentAdapter() {
            @Override
            public void componentResized(ComponentEvent e) {
                setState(state.withSize(getWidth(), getHeight()));
            }
        });
    }

    /** @return the current view state */
    public MapViewState state() {
        return state;
    }

    /** Replaces the view state (the size is always the component's) and repaints. */
    public void setState(MapViewState s) {
        MapViewState n = getWidth() > 0 ? s.withSize(getWidth(), getHeight()) : s;
        if (!n.equals(state)) {
            state = n;
            stateListeners.forEach(l -> l.accept(n));
            repaint();
        }
    }

    /** Adds a callback told about every new view state. */
    public void addStateListener(Consumer<MapViewState> l) {
        stateListeners.add(l);
    }

    /** Adds a layer on top of the others. */
    public void addLayer(MapLayer layer) {
        layers.add(layer);
        layer.addChangeListener(this::repaint);
        repaint();
    }

    /** Adds a layer at a position of the paint order (0 = painted first, at the bottom). */
    public void addLayer(int index, MapLayer layer) {
        layers.add(Math.max(0, Math.min(index, layers.size())), layer);
        layer.addChangeListener(this::repaint);
        repaint();
    }

    /** Removes a layer and its buffered picture. */
    public void removeLayer(MapLayer layer) {
        layers.remove(layer);
        buffers.remove(layer);
        failures.remove(layer);
        repaint();
    }

    /** @return the layers in paint order */
    public List<MapLayer> layers() {
        return new ArrayList<>(layers);
    }

    /** Sets the area "zoom to data" goes back to. */
    public void setHome(BBox box) {
        this.home = box;
    }

    /** Zooms so that the box fills the view with a margin. */
    public void zoomTo(BBox box) {
        zoomTo(box, 30);
    }

    /** Zooms so that the box fills the view with the margin on every side, pixels. */
    public void zoomTo(BBox box, int marginPx) {
        if (box != null && !box.isEmpty()) {
            setState(state.withSize(Math.max(1, getWidth()), Math.max(1, getHeight())).zoomTo(box, marginPx));
        }
    }

    /** Zooms to the area set with {@link #setHome}. */
    public void zoomHome() {
        zoomTo(home);
    }

    /** @return the last error message of a layer that failed to paint, or null */
    public String failureOf(MapLayer layer) {
        return failures.get(layer);
    }

    @Override
    protected void paintComponent(Graphics graphics) {
        Graphics2D g = (Graphics2D) graphics.create();
        try {
            g.setColor(getBackground());
            g.fillRect(0, 0, getWidth(), getHeight());
            MapViewState s = state;
            List<String> errors = new ArrayList<>();
            for (MapLayer layer : layers) {
                if (!layer.isVisible()) {
                    continue;
                }
                if (layer.cacheable()) {
                    buffers.draw(g, layer, s);
                    if (failures.containsKey(layer)) {
                        errors.add(failureText(layer));
                    }
                    continue;
                }
                Graphics2D lg = (Graphics2D) g.create();
                try {
                    antialias(lg);
                    layer.paint(lg, s);
                    failures.remove(layer);
                } catch (RuntimeException | LinkageError e) {
                    recordFailure(layer, e);
                    errors.add(failureText(layer));
                } finally {
                    lg.dispose();
                }
            }
            paintScaleBar(g, s);
            g.setFont(g.getFont().deriveFont(Font.BOLD, 12f));
            int y = getHeight() - 40;
            for (String err : errors) {
                g.setColor(new Color(255, 255, 255, 200));
                g.fillRect(8, y - 14, g.getFontMetrics().stringWidth(err) + 8, 18);
                g.setColor(new Color(0xB00020));
                g.drawString(err, 12, y);
                y -= 20;
            }
        } finally {
            g.dispose();
        }
    }

    private final transient Map<MapLayer, String> failureMessages = new HashMap<>();

    private void recordFailure(MapLayer layer, Throwable e) {
        String msg = layer.name() + ": " + e;
        if (!msg.equals(failures.put(layer, msg))) {
            LOG.log(Level.WARNING, "layer '" + layer.name() + "' failed to paint; the others still show", e);
        }
        failureMessages.put(layer, String.valueOf(e.getMessage()));
    }

    private String failureText(MapLayer layer) {
        return "Layer '" + layer.name() + "' could not be drawn (" + failureMessages.get(layer)
                + "); hide it in the View menu.";
    }

    /** The renderer drew a cacheable layer's picture. Event thread. */
    void layerPainted(MapLayer layer) {
        failures.remove(layer);
        repaint();
    }

    /** The renderer failed to draw a cacheable layer. Event thread. */
    void layerFailed(MapLayer layer, Throwable e) {
        recordFailure(layer, e);
        repaint();
    }

    /** @return true while the picture of a layer is being drawn off the event thread (tests wait for it) */
    public boolean isRendering() {
        return buffers.isRendering();
    }

    private static void antialias(Graphics2D g) {
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_STROKE_CONTROL, RenderingHints.VALUE_STROKE_PURE);
    }

    private void paintScaleBar(Graphics2D g, MapViewState s) {
        double mpp = s.groundMetresPerPixel();
        double target = mpp * 120;
        double len = niceLength(target);
        int px = (int) Math.round(len / mpp);
        int x = 12;
        int y = getHeight() - 14;
        antialias(g);
        g.setColor(new Color(255, 255, 255, 190));
        g.fillRect(x - 4, y - 18, px + 60, 24);
        g.setColor(Color.DARK_GRAY);
        g.setStroke(new BasicStroke(2f));
        g.drawLine(x, y, x + px, y);
        g.drawLine(x, y - 5, x, y);
        g.drawLine(x + px, y - 5, x + px, y);
        g.setFont(g.getFont().deriveFont(Font.PLAIN, 11f));
        g.drawString(formatLength(len), x + px + 6, y);
    }

    /** @return the largest 1, 2 or 5 times a power of ten not above the given length, metres */
    static double niceLength(double metres) {
        double p = Math.pow(10, Math.floor(Math.log10(metres)));
        double m = metres / p;
        return (m >= 5 ? 5 : m >= 2 ? 2 : 1) * p;
    }

    static String formatLength(double metres) {
        return metres >= 1000 ? String.format(Locale.ROOT, "%.0f km", metres / 1000)
                : metres >= 1 ? String.format(Locale.ROOT, "%.0f m", metres)
                : String.format(Locale.ROOT, "%.1f m", metres);
    }
}
