package org.robustroute.app.gui.map;

import java.awt.Graphics2D;

/**
 * Something the {@link MapView} paints. The view orders layers (first painted first), skips hidden ones, buffers
 * the picture of a {@link #cacheable()} layer until the view state or the layer's {@link #version()} changes,
 * and catches a failure per layer so that one broken layer never blanks the map.
 */
public interface MapLayer {
    /** @return the name shown in the layer menu */
    String name();

    /** @return true when the layer is drawn */
    boolean isVisible();

    void setVisible(boolean visible);

    /**
     * Paints the layer in screen coordinates of the state; draw only what is inside {@code state.visibleBox()}.
     */
    void paint(Graphics2D g, MapViewState state);

    /** @return true when the layer's picture may be buffered off-screen (static data, costly to draw) */
    default boolean cacheable() {
        return false;
    }

    /** @return a counter that changes whenever the layer's content changes */
    long version();

    /** Adds a callback run (on the event thread) when the layer's content or visibility changes. */
    void addChangeListener(Runnable listener);
}
