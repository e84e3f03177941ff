package org.robustroute.app.gui.layer;

import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import org.robustroute.app.gui.map.AbstractMapLayer;
import org.robustroute.app.gui.map.MapViewState;
import org.robustroute.graph.LasClass;
import org.robustroute.terrain.ClassSource;

/**
 * The land-class raster (LAS codes) as translucent colours: fields, forest, buildings, water, roads. Sampled every
 * {@link #STEP_PX} screen pixels over the visible area; the view buffers the picture. Event thread only.
 */
public final class LandClassLayer extends AbstractMapLayer {
    /** Screen pixels between class samples. */
    public static final int STEP_PX = 3;
    private final ClassSource classes;

    public LandClassLayer(ClassSource classes) {
        super("Land classes", true);
        this.classes = classes;
    }

    @Override
    public boolean cacheable() {
        return true;
    }

    /** @return ARGB of a class code; 0 (transparent) for open ground and unknown codes */
    static int colour(int code) {
        return switch (code) {
            case LasClass.LOW_VEGETATION -> 0x50B5D67A;
            case LasClass.MEDIUM_VEGETATION -> 0x6093C36B;
            case LasClass.HIGH_VEGETATION -> 0x7A5E9E50;
            case LasClass.BUILDING -> 0x90B89A8C;
            case LasClass.WATER -> 0xC06FA8DC;
            case LasClass.ROAD_SURFACE, LasClass.BRIDGE_DECK -> 0x40FFFFFF;
            default -> 0;
        };
    }

    @Override
    public void paint(Graphics2D g, MapViewState s) {
        int nx = s.width() / STEP_PX + 1;
        int ny = s.height() / STEP_PX + 1;
        BufferedImage img = new BufferedImage(nx, ny, BufferedImage.TYPE_INT_ARGB);
        for (int j = 0; j < ny; j++) {
            double lat = s.latAt(j * STEP_PX + STEP_PX / 2.0);
            for (int i = 0; i < nx; i++) {
                int c = classes.classAt(s.lonAt(i * STEP_PX + STEP_PX / 2.0), lat);
                if (c != ClassSource.NO_DATA) {
                    img.setRGB(i, j, colour(c));
                }
            }
        }
        g.drawImage(img, 0, 0, nx * STEP_PX, ny * STEP_PX, null);
    }
}
