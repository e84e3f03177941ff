package org.robustroute.app.gui;

import java.awt.Component;
import java.nio.file.Path;
import org.robustroute.app.gui.layer.HillshadeLayer;
import org.robustroute.app.gui.layer.LandClassLayer;
import org.robustroute.app.gui.map.MapLayer;
import org.robustroute.app.gui.map.MapView;
import org.robustroute.terrain.ClassSource;
import org.robustroute.terrain.ElevationSource;
import org.robustroute.terrain.Rasters;

/**
 * The hillshade and land-class layers under the roads, from rasters opened in the background. They stay when
 * another graph is opened. Event thread only.
 */
final class TerrainLayers {
    private final MapView map;
    private final TaskPanel tasks;
    private final Component parent;
    private ElevationSource demSource;
    private ClassSource classSource;
    private MapLayer hillshadeLayer;
    private MapLayer landClassLayer;
    private Runnable onChange = () -> { };

    TerrainLayers(MapView map, TaskPanel tasks, Component parent) {
        this.map = map;
        this.tasks = tasks;
        this.parent = parent;
    }

    /** Runs after the layers changed (the Layers menu lists them again). */
    void onLayersChanged(Runnable r) {
        onChange = r;
    }

    /** @return the land-class raster shown, or null */
    ClassSource classes() {
        return classSource;
    }

    /** Puts the terrain layers at the bottom of a view that was emptied. */
    void addTo(MapView view) {
        if (landClassLayer != null) {
            view.addLayer(landClassLayer);
        }
        if (hillshadeLayer != null) {
            view.addLayer(0, hillshadeLayer);
        }
    }

    /**
     * Opens the rasters in the background and shows them.
     *
     * @param dem     elevation raster, or null to keep the current one
     * @param classes land-class raster (LAS codes), or null to keep the current one
     */
    void show(Path dem, Path classes) {
        if (dem == null && classes == null) {
            return;
        }
        BackgroundTask.start("Opening terrain rasters", p -> new Opened(
                dem == null ? null : Rasters.openElevation(dem),
                classes == null ? null : Rasters.openClasses(classes)), r -> {
                    if (r.dem != null) {
                        if (hillshadeLayer != null) {
                            map.removeLayer(hillshadeLayer);
                            demSource.close();
                        }
                        demSource = r.dem;
                        hillshadeLayer = new HillshadeLayer(demSource);
                        map.addLayer(0, hillshadeLayer);
                    }
                    if (r.classes != null) {
                        if (landClassLayer != null) {
                            map.removeLayer(landClassLayer);
                            classSource.close();
                        }
                        classSource = r.classes;
                        landClassLayer = new LandClassLayer(classSource);
                        map.addLayer(hillshadeLayer != null ? 1 : 0, landClassLayer);
                    }
                    onChange.run();
                }, null, parent, tasks);
    }

    private record Opened(ElevationSource dem, ClassSource classes) {
    }
}
