package org.robustroute.app.gui.layer;

import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import org.robustroute.app.gui.map.AbstractMapLayer;
import org.robustroute.app.gui.map.MapViewState;
import org.robustroute.terrain.ElevationSource;

/**
 * Shaded relief from the DEM: heights are sampled on a grid of {@link #STEP_PX} screen pixels, shaded with light
 * from the north-west and drawn scaled up. Only the visible area is sampled; the view buffers the picture.
 * Reads the raster on the event thread only (the raster's block cache is not shared with other threads).
 */
public final class HillshadeLayer extends AbstractMapLayer {
    /** Screen pixels between height samples. */
    public static final int STEP_PX = 4;
    /** Light direction: azimuth clockwise from north and altitude above the horizon, degrees (cartographic). */
    public static final double AZIMUTH_DEG = 315;
    public static final double ALTITUDE_DEG = 45;
    /** Vertical exaggeration, so that gentle hills show. */
    public static final double Z_FACTOR = 2.5;
    private final ElevationSource dem;

    public HillshadeLayer(ElevationSource dem) {
        super("Hillshade", true);
        this.dem = dem;
    }

    @Override
    public boolean cacheable() {
        return true;
    }

    @Override
    public void paint(Graphics2D g, MapViewState s) {
        int nx = s.width() / STEP_PX + 2;
        int ny = s.height() / STEP_PX + 2;
        double[] h = new double[nx * ny];
        for (int j = 0; j < ny; j++) {
            double lat = s.latAt(j * STEP_PX);
            for (int i = 0; i < nx; i++) {
                h[j * nx + i] = dem.elevation(s.lonAt(i * STEP_PX), lat);
            }
        }
        double cell = Math.max(1e-6, s.groundMetresPerPixel() * STEP_PX);
        double zen = Math.toRadians(90 - ALTITUDE_DEG);
        double az = Math.toRadians(360 - AZIMUTH_DEG + 90);
        BufferedImage img = new BufferedImage(nx, ny, BufferedImage.TYPE_INT_ARGB);
        for (int j = 1; j < ny - 1; j++) {
            for (int i = 1; i < nx - 1; i++) {
                double c = h[j * nx + i];
                double dzdx = (h[j * nx + i + 1] - h[j * nx + i - 1]) / (2 * cell) * Z_FACTOR;
                double dzdy = (h[(j - 1) * nx + i] - h[(j + 1) * nx + i]) / (2 * cell) * Z_FACTOR;
                if (Double.isNaN(c) || Double.isNaN(dzdx) || Double.isNaN(dzdy)) {
                    continue;
                }
                // Horn-style hillshade (Burrough & McDonnell 1998): cos(zen) cos(slope) + sin(zen) sin(slope) cos(az - aspect)
                double slope = Math.atan(Math.hypot(dzdx, dzdy));
                double aspect = Math.atan2(dzdy, -dzdx);
                double shade = Math.cos(zen) * Math.cos(slope) + Math.sin(zen) * Math.sin(slope) * Math.cos(az - aspect);
                shade = Math.max(0, Math.min(1, shade));
                // dark where shaded, transparent where lit as a flat plain is, a light veil on lit slopes
                double flat = Math.cos(zen);
                int alpha;
                int grey;
                if (shade < flat) {
                    alpha = (int) Math.round(170 * (flat - shade) / flat);
                    grey = 40;
                } else {
                    alpha = (int) Math.round(90 * (shade - flat) / (1 - flat));
                    grey = 255;
                }
                img.setRGB(i, j, (alpha << 24) | (grey << 16) | (grey << 8) | grey);
            }
        }
        g.setRenderingHint(RenderingHints.KEY_INTERPOLATION, RenderingHints.VALUE_INTERPOLATION_BILINEAR);
        g.drawImage(img, 0, 0, nx * STEP_PX, ny * STEP_PX, null);
    }
}
