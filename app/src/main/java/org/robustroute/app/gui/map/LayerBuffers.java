package org.robustroute.app.gui.map;

import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Point2D;
import java.awt.image.BufferedImage;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.atomic.AtomicInteger;
import javax.swing.SwingUtilities;

/**
 * The off-screen pictures of the cacheable layers, drawn by one worker thread so that a pan or zoom never waits
 * for the roads or rasters to be drawn: until the picture of the new view is ready, the last one is shown moved
 * and scaled to where it belongs. Only the newest request per layer is drawn; older ones are skipped. The worker
 * is the only thread that paints cacheable layers, so their data sources need not be thread-safe.
 */
final class LayerBuffers {
    private final MapView view;
    private final ExecutorService worker = Executors.newSingleThreadExecutor(r -> {
        Thread t = new Thread(r, "map-layer-renderer");
        t.setDaemon(true);
        return t;
    });
    private final Map<MapLayer, Buffer> buffers = new ConcurrentHashMap<>();
    /** The newest request per layer; the worker skips a request that is no longer the newest. */
    private final Map<MapLayer, Request> newest = new ConcurrentHashMap<>();
    private final AtomicInteger inFlight = new AtomicInteger();

    private record Buffer(MapViewState state, long version, BufferedImage image) {
    }

    private record Request(MapViewState state, long version) {
    }

    LayerBuffers(MapView view) {
        this.view = view;
    }

    /** @return true while a picture is being drawn */
    boolean isRendering() {
        return inFlight.get() > 0;
    }

    /** Forgets a layer's picture. */
    void remove(MapLayer layer) {
        buffers.remove(layer);
        newest.remove(layer);
    }

    /**
     * Draws the layer's picture for the state, or the last one moved and scaled into place while the new one is
     * drawn. Call on the event thread.
     */
    void draw(Graphics2D g, MapLayer layer, MapViewState s) {
        Buffer b = buffers.get(layer);
        long v = layer.version();
        if (b != null && b.state.equals(s) && b.version == v) {
            g.drawImage(b.image, 0, 0, null);
            return;
        }
        request(layer, s, v);
        if (b != null) {
            Point2D.Double p0 = s.toScreen(b.state.latAt(0), b.state.lonAt(0));
            Point2D.Double p1 = s.toScreen(b.state.latAt(b.state.height()), b.state.lonAt(b.state.width()));
            g.drawImage(b.image, (int) Math.round(p0.x), (int) Math.round(p0.y),
                    (int) Math.round(p1.x - p0.x), (int) Math.round(p1.y - p0.y), null);
        }
    }

    private void request(MapLayer layer, MapViewState s, long v) {
        Request r = new Request(s, v);
        if (r.equals(newest.put(layer, r))) {
            return;  // already on its way
        }
        inFlight.incrementAndGet();
        worker.execute(() -> {
            if (!r.equals(newest.get(layer))) {
                inFlight.decrementAndGet();
                return;  // a newer view came meanwhile
            }
            try {
                BufferedImage img = new BufferedImage(Math.max(1, s.width()), Math.max(1, s.height()),
                        BufferedImage.TYPE_INT_ARGB);
                Graphics2D ig = img.createGraphics();
                try {
                    ig.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
                    ig.setRenderingHint(RenderingHints.KEY_STROKE_CONTROL, RenderingHints.VALUE_STROKE_PURE);
                    layer.paint(ig, s);
                } finally {
                    ig.dispose();
                }
                SwingUtilities.invokeLater(() -> {
                    inFlight.decrementAndGet();
                    if (newest.containsKey(layer)) {
                        buffers.put(layer, new Buffer(s, v, img));
                        view.layerPainted(layer);
                    }
                });
            } catch (RuntimeException | LinkageError e) {
                // the failed request stays the newest: the same view of the same layer is not tried again
                SwingUtilities.invokeLater(() -> {
                    inFlight.decrementAndGet();
                    buffers.remove(layer);
                    view.layerFailed(layer, e);
                });
            }
        });
    }
}
