package org.robustroute.app.gui.map;

import java.awt.Point;
import java.awt.event.ActionEvent;
import java.awt.event.KeyEvent;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.event.MouseWheelEvent;
import javax.swing.AbstractAction;
import javax.swing.InputMap;
import javax.swing.JComponent;
import javax.swing.KeyStroke;
import javax.swing.SwingUtilities;

/**
 * Pan and zoom of a {@link MapView} (JOSM's {@code MapMover}): drag with the left or right button to pan, wheel
 * to zoom at the cursor, keys + and - to zoom at the centre, arrow keys to pan. A press-drag that moved less
 * than a few pixels is left to the click handlers.
 */
public final class MapMover extends MouseAdapter {
    /** Zoom factor per wheel notch or key press. */
    public static final double ZOOM_STEP = 1.5;
    /** Pixels a key press pans. */
    public static final int KEY_PAN_PX = 100;
    private static final int DRAG_THRESHOLD_PX = 3;

    private final MapView view;
    private Point pressed;
    private Point last;
    private boolean dragging;

    private MapMover(MapView view) {
        this.view = view;
    }

    /** Attaches pan and zoom handling to the view. */
    public static MapMover install(MapView view) {
        MapMover m = new MapMover(view);
        view.addMouseListener(m);
        view.addMouseMotionListener(m);
        view.addMouseWheelListener(m);
        InputMap im = view.getInputMap(JComponent.WHEN_FOCUSED);  // typing "-" in a text field must not zoom
        bind(view, im, "zoomIn", () -> m.zoomCentre(ZOOM_STEP), KeyEvent.VK_PLUS, KeyEvent.VK_ADD, KeyEvent.VK_EQUALS);
        bind(view, im, "zoomOut", () -> m.zoomCentre(1 / ZOOM_STEP), KeyEvent.VK_MINUS, KeyEvent.VK_SUBTRACT);
        bind(view, im, "panLeft", () -> view.setState(view.state().panBy(KEY_PAN_PX, 0)), KeyEvent.VK_LEFT);
        bind(view, im, "panRight", () -> view.setState(view.state().panBy(-KEY_PAN_PX, 0)), KeyEvent.VK_RIGHT);
        bind(view, im, "panUp", () -> view.setState(view.state().panBy(0, KEY_PAN_PX)), KeyEvent.VK_UP);
        bind(view, im, "panDown", () -> view.setState(view.state().panBy(0, -KEY_PAN_PX)), KeyEvent.VK_DOWN);
        return m;
    }

    private static void bind(MapView view, InputMap im, String name, Runnable r, int... keys) {
        for (int k : keys) {
            im.put(KeyStroke.getKeyStroke(k, 0), name);
            im.put(KeyStroke.getKeyStroke(k, java.awt.event.InputEvent.SHIFT_DOWN_MASK), name);
        }
        view.getActionMap().put(name, new AbstractAction(name) {
            private static final long serialVersionUID = 1L;

            @Override
            public void actionPerformed(ActionEvent e) {
                r.run();
            }
        });
    }

    private void zoomCentre(double factor) {
        MapViewState s = view.state();
        view.setState(s.zoomAt(factor, s.width() / 2.0, s.height() / 2.0));
    }

    /** @return true while a drag is panning (click handlers ignore the release) */
    public boolean isDragging() {
        return dragging;
    }

    @Override
    public void mousePressed(MouseEvent e) {
        view.requestFocusInWindow();
        pressed = e.getPoint();
        last = e.getPoint();
        dragging = false;
    }

    @Override
    public void mouseDragged(MouseEvent e) {
        if (pressed == null || e.isAltDown() || (!SwingUtilities.isLeftMouseButton(e)
                && !SwingUtilities.isRightMouseButton(e))) {
            return;
        }
        if (!dragging && pressed.distance(e.getPoint()) < DRAG_THRESHOLD_PX) {
            return;
        }
        if (!dragging && Boolean.TRUE.equals(view.getClientProperty(DRAG_CLAIMED))) {
            return;
        }
        dragging = true;
        view.setState(view.state().panBy(e.getX() - last.x, e.getY() - last.y));
        last = e.getPoint();
    }

    /** Client property a tool sets on the view while it drags something itself (a checkpoint), so no pan. */
    public static final String DRAG_CLAIMED = "robustroute.dragClaimed";

    @Override
    public void mouseReleased(MouseEvent e) {
        pressed = null;
        SwingUtilities.invokeLater(() -> dragging = false);
    }

    @Override
    public void mouseWheelMoved(MouseWheelEvent e) {
        double notches = e.getPreciseWheelRotation();
        view.setState(view.state().zoomAt(Math.pow(ZOOM_STEP, -notches), e.getX(), e.getY()));
    }
}
