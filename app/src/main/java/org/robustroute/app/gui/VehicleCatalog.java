package org.robustroute.app.gui;

import java.io.IOException;
import java.net.JarURLConnection;
import java.net.URISyntaxException;
import java.net.URL;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Enumeration;
import java.util.List;
import java.util.TreeSet;
import java.util.jar.JarEntry;
import java.util.jar.JarFile;
import java.util.logging.Logger;
import java.util.stream.Stream;
import org.robustroute.graph.ConfigSource;
import org.robustroute.robustness.config.VehicleLoader;

/**
 * The vehicles the operator can choose: every {@code vehicles/NAME.yaml} of the config directory and of the
 * packaged defaults (inside the jar when the application runs from it, or the build's classes folder).
 */
final class VehicleCatalog {
    private static final Logger LOG = Logger.getLogger(VehicleCatalog.class.getName());
    private static final String PACKAGED = "config/vehicles/";

    private VehicleCatalog() {
    }

    /** @return the vehicle names, sorted; the default vehicle alone when none can be listed */
    static List<String> names(ConfigSource config) {
        return names(config.directory() == null ? null : config.directory().resolve("vehicles"),
                ConfigSource.class.getResource("/" + PACKAGED));
    }

    /**
     * @param dir      a folder of vehicle files, or null
     * @param packaged the packaged vehicles folder as a class-path URL (file: or jar:), or null
     */
    static List<String> names(Path dir, URL packaged) {
        TreeSet<String> names = new TreeSet<>();
        if (dir != null && Files.isDirectory(dir)) {
            addFolder(dir, names);
        }
        if (packaged != null) {
            try {
                if ("jar".equals(packaged.getProtocol())) {
                    // the jar itself, not the folder's entry: a jar need not list its folders
                    URL jarUrl = ((JarURLConnection) packaged.openConnection()).getJarFileURL();
                    try (JarFile jar = new JarFile(Path.of(jarUrl.toURI()).toFile())) {
                        for (Enumeration<JarEntry> e = jar.entries(); e.hasMoreElements(); ) {
                            add(e.nextElement().getName(), names);
                        }
                    }
                } else if ("file".equals(packaged.getProtocol())) {
                    addFolder(Path.of(packaged.toURI()), names);
                }
            } catch (IOException | URISyntaxException e) {
                LOG.warning("cannot list the packaged vehicles at " + packaged + ": " + e.getMessage());
            }
        }
        if (names.isEmpty()) {
            names.add(VehicleLoader.DEFAULT);
        }
        return new ArrayList<>(names);
    }

    private static void addFolder(Path dir, TreeSet<String> names) {
        try (Stream<Path> s = Files.list(dir)) {
            s.forEach(p -> add(PACKAGED + p.getFileName(), names));
        } catch (IOException e) {
            LOG.warning("cannot list " + dir + ": " + e.getMessage());
        }
    }

    private static void add(String entry, TreeSet<String> names) {
        if (entry.startsWith(PACKAGED) && entry.endsWith(".yaml") && entry.indexOf('/', PACKAGED.length()) < 0) {
            names.add(entry.substring(PACKAGED.length(), entry.length() - ".yaml".length()));
        }
    }
}
