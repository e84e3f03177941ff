package org.robustroute.app.gui.map;

import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicLong;
import javax.swing.SwingUtilities;

/** Visibility, version counter and change listeners shared by the layers. */
public abstract class AbstractMapLayer implements MapLayer {
    private final String name;
    private volatile boolean visible;
    private final AtomicLong version = new AtomicLong();
    private final List<Runnable> listeners = new CopyOnWriteArrayList<>();

    protected AbstractMapLayer(String name, boolean visible) {
        this.name = name;
        this.visible = visible;
    }

    @Override
    public String name() {
        return name;
    }

    @Override
    public boolean isVisible() {
        return visible;
    }

    @Override
    public void setVisible(boolean visible) {
        if (this.visible != visible) {
            this.visible = visible;
            changed();
        }
    }

    @Override
    public long version() {
        return version.get();
    }

    @Override
    public void addChangeListener(Runnable listener) {
        listeners.add(listener);
    }

    /** Marks the content as changed: caches are dropped and the view repaints. Safe from any thread. */
    protected void changed() {
        version.incrementAndGet();
        if (SwingUtilities.isEventDispatchThread()) {
            listeners.forEach(Runnable::run);
        } else {
            SwingUtilities.invokeLater(() -> listeners.forEach(Runnable::run));
        }
    }
}
