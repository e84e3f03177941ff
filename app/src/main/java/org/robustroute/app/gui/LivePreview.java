package org.robustroute.app.gui;

import java.util.List;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.Consumer;
import java.util.function.Supplier;
import java.util.logging.Logger;
import javax.swing.SwingUtilities;
import javax.swing.Timer;
import org.robustroute.app.gui.map.LatLon;
import org.robustroute.graph.DataException;

/**
 * The route through the editor's checkpoints while they move: requests are debounced ({@link #DELAY_MS} after the
 * last one) and routed on a worker thread by one planner per edit session, built on first use; only the answer to
 * the newest request is shown. The event thread never waits for it.
 */
final class LivePreview {
    /** Milliseconds without a new request before the route is searched. */
    static final int DELAY_MS = 120;
    private static final Logger LOG = Logger.getLogger(LivePreview.class.getName());

    private final ExecutorService worker = Executors.newSingleThreadExecutor(r -> {
        Thread t = new Thread(r, "live-route-preview");
        t.setDaemon(true);
        return t;
    });
    private final Timer timer;
    private final AtomicLong sequence = new AtomicLong();
    private Session session;
    private List<LatLon> pending;

    /** One edit session: its planner is built by the worker on first use and used by the worker only. */
    private static final class Session {
        final Supplier<RoutePlanner> factory;
        final Consumer<double[][]> onLine;
        RoutePlanner planner;

        Session(Supplier<RoutePlanner> factory, Consumer<double[][]> onLine) {
            this.factory = factory;
            this.onLine = onLine;
        }
    }

    LivePreview() {
        timer = new Timer(DELAY_MS, e -> search());
        timer.setRepeats(false);
    }

    /**
     * Starts a session: requests are routed by a planner from the factory (called once, off the event thread).
     *
     * @param onLine gets each newest route as {lats, lons} on the event thread
     */
    void begin(Supplier<RoutePlanner> factory, Consumer<double[][]> onLine) {
        sequence.incrementAndGet();
        session = new Session(factory, onLine);
    }

    /** Ends the session: answers still on their way are dropped. */
    void end() {
        timer.stop();
        sequence.incrementAndGet();
        session = null;
        pending = null;
    }

    /** Asks for the route through the checkpoints (debounced). Call on the event thread. */
    void request(List<LatLon> checkpoints) {
        if (session == null || checkpoints.size() < 2) {
            return;
        }
        pending = List.copyOf(checkpoints);
        timer.restart();
    }

    private void search() {
        if (session == null || pending == null) {
            return;
        }
        long seq = sequence.incrementAndGet();
        List<LatLon> cps = pending;
        Session s = session;
        worker.execute(() -> {
            try {
                if (s.planner == null) {
                    s.planner = s.factory.get();
                }
                double[][] line = s.planner.route(cps).polyline();
                SwingUtilities.invokeLater(() -> {
                    if (sequence.get() == seq) {
                        s.onLine.accept(line);
                    }
                });
            } catch (DataException e) {
                LOG.fine("no preview route: " + e.getMessage());  // a point off the network while dragging
            }
        });
    }
}
