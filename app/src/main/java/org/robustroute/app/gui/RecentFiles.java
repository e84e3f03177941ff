package org.robustroute.app.gui;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.prefs.Preferences;

/** The graph (or plan) files opened last, newest first, remembered in the user's preferences (java.util.prefs). */
public final class RecentFiles {
    /** How many files are remembered. */
    public static final int MAX = 8;
    private final Preferences prefs;
    private final String key;

    /** @param prefs the node to store in (tests pass their own node) */
    public RecentFiles(Preferences prefs) {
        this(prefs, "recent.");
    }

    private RecentFiles(Preferences prefs, String key) {
        this.prefs = prefs;
        this.key = key;
    }

    /** @return the list of recent plan files, kept in the same node under other keys */
    public RecentFiles plans() {
        return new RecentFiles(prefs, "recent-plan.");
    }

    /** @return the default node of the application */
    public static RecentFiles forUser() {
        return new RecentFiles(Preferences.userRoot().node("org/robustroute/gui"));
    }

    /** @return the remembered files, newest first */
    public List<Path> list() {
        List<Path> out = new ArrayList<>();
        for (int i = 0; i < MAX; i++) {
            String v = prefs.get(key + i, null);
            if (v != null && !v.isBlank()) {
                out.add(Path.of(v));
            }
        }
        return out;
    }

    /** Puts the file first, dropping an older entry of it and the oldest entry beyond {@link #MAX}. */
    public void add(Path file) {
        Path abs = file.toAbsolutePath().normalize();
        List<Path> l = list();
        l.remove(abs);
        l.add(0, abs);
        for (int i = 0; i < MAX; i++) {
            if (i < l.size()) {
                prefs.put(key + i, l.get(i).toString());
            } else {
                prefs.remove(key + i);
            }
        }
        // written to disk on another thread: the preferences file is XML, and writing it held the event thread up
        // to a second on a busy machine; the list itself is in memory at once
        FLUSHER.execute(() -> {
            try {
                prefs.flush();
            } catch (java.util.prefs.BackingStoreException e) {
                java.util.logging.Logger.getLogger(RecentFiles.class.getName())
                        .warning("could not save the recent files list: " + e.getMessage());
            } catch (IllegalStateException e) {
                // the node was removed meanwhile (a test's own node): nothing left to save
            }
        });
    }

    /** One daemon thread that writes the preferences, in the order of the changes. */
    private static final java.util.concurrent.Executor FLUSHER = java.util.concurrent.Executors
            .newSingleThreadExecutor(r -> {
                Thread t = new Thread(r, "recent-files-flush");
                t.setDaemon(true);
                return t;
            });
}
