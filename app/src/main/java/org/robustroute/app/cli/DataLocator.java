package org.robustroute.app.cli;

import java.net.URISyntaxException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import org.robustroute.graph.DataException;

/**
 * Finds the North Bayreuth data set: {@code --data DIR}, else the environment variable {@code ROBUSTROUTE_DATA},
 * else {@code ../shared/data} beside the project root (found from the working directory and from the jar).
 */
public final class DataLocator {
    /** The files the demo needs. */
    public static final String OSM = "north-bayreuth.osm.pbf";
    public static final String DEM = "north-bayreuth_srtm3_dem.tif";
    public static final String CLASSES = "north-bayreuth_landclass_las.tif";

    private DataLocator() {
    }

    /**
     * @param explicit the {@code --data} option, or null
     * @return the first directory that holds the OSM file
     * @throws DataException listing every place it looked and what it needs
     */
    public static Path locate(Path explicit) {
        Set<Path> tried = new LinkedHashSet<>();
        if (explicit != null) {
            tried.add(explicit.toAbsolutePath().normalize());
        } else {
            String env = System.getenv("ROBUSTROUTE_DATA");
            if (env != null && !env.isBlank()) {
                tried.add(Path.of(env).toAbsolutePath().normalize());
            }
            for (Path root : projectRoots()) {
                tried.add(root.resolve("../shared/data").toAbsolutePath().normalize());
            }
        }
        for (Path dir : tried) {
            if (Files.isRegularFile(dir.resolve(OSM))) {
                return dir;
            }
        }
        throw new DataException("the North Bayreuth data set was not found; looked in " + tried + " for " + OSM
                + " (and " + DEM + ", " + CLASSES + "). Pass --data DIR or set ROBUSTROUTE_DATA.");
    }

    private static List<Path> projectRoots() {
        List<Path> roots = new ArrayList<>();
        String prop = System.getProperty("robustroute.root");
        if (prop != null) {
            roots.add(Path.of(prop));
        }
        Path cwd = Path.of("").toAbsolutePath();
        roots.add(cwd);
        if (cwd.getParent() != null) {
            roots.add(cwd.getParent());
        }
        try {
            Path jar = Path.of(DataLocator.class.getProtectionDomain().getCodeSource().getLocation().toURI());
            // <root>/app/target/robustroute.jar or <root>/app/target/classes
            Path p = jar.getParent();
            for (int i = 0; i < 3 && p != null; i++) {
                roots.add(p);
                p = p.getParent();
            }
        } catch (URISyntaxException | SecurityException | NullPointerException e) {
            // no code source: the working directory must do
        }
        return roots;
    }
}
