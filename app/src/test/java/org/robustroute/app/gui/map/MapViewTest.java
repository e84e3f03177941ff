package org.robustroute.app.gui.map;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import org.junit.jupiter.api.Test;

/** Paints the view into an image, no display needed. */
class MapViewTest {

    private static final class FillLayer extends AbstractMapLayer {
        final Color color;
        final boolean fail;
        final boolean cache;
        volatile int paints;

        FillLayer(String name, Color color, boolean fail, boolean cache) {
            super(name, true);
            this.color = color;
            this.fail = fail;
            this.cache = cache;
        }

        @Override
        public void paint(Graphics2D g, MapViewState state) {
            paints++;
            if (fail) {
                throw new IllegalStateException("broken on purpose");
            }
            g.setColor(color);
            g.fillRect(0, 0, state.width() / 2, state.height() / 2);
        }

        @Override
        public boolean cacheable() {
            return cache;
        }

        void touch() {
            changed();
        }
    }

    private static BufferedImage paint(MapView v) {
        BufferedImage img = new BufferedImage(200, 100, BufferedImage.TYPE_INT_ARGB);
        Graphics2D g = img.createGraphics();
        v.paint(g);
        g.dispose();
        return img;
    }

    /** Paints, waits for the pictures drawn off the event thread to arrive, and paints again. */
    private static BufferedImage settled(MapView v) throws Exception {
        paint(v);
        long end = System.currentTimeMillis() + 10_000;
        do {
            javax.swing.SwingUtilities.invokeAndWait(() -> { });
        } while (v.isRendering() && System.currentTimeMillis() < end);
        javax.swing.SwingUtilities.invokeAndWait(() -> { });
        assertThat(v.isRendering()).as("pictures drawn within 10 s").isFalse();
        return paint(v);
    }

    private static MapView view() {
        MapView v = new MapView();
        v.setSize(200, 100);
        v.setState(MapViewState.of(49.98, 11.6, 5, 200, 100));
        return v;
    }

    @Test
    void failingLayerDoesNotBlankTheLayersBelowOrAbove() {
        MapView v = view();
        FillLayer below = new FillLayer("below", Color.RED, false, false);
        FillLayer broken = new FillLayer("broken", Color.GREEN, true, false);
        v.addLayer(below);
        v.addLayer(broken);
        BufferedImage img = paint(v);
        assertThat(new Color(img.getRGB(10, 10), true)).isEqualTo(Color.RED);
        assertThat(v.failureOf(broken)).contains("broken on purpose");
        assertThat(v.failureOf(below)).isNull();
    }

    @Test
    void hiddenLayerIsNotPainted() {
        MapView v = view();
        FillLayer l = new FillLayer("l", Color.BLUE, false, false);
        v.addLayer(l);
        l.setVisible(false);
        BufferedImage img = paint(v);
        assertThat(l.paints).isZero();
        assertThat(new Color(img.getRGB(10, 10), true)).isEqualTo(v.getBackground());
    }

    @Test
    void cacheableLayerIsRepaintedOnlyWhenStateOrContentChanges() throws Exception {
        MapView v = view();
        FillLayer l = new FillLayer("roads", Color.BLUE, false, true);
        v.addLayer(l);
        settled(v);
        settled(v);
        assertThat(l.paints).isEqualTo(1);
        v.setState(v.state().panBy(5, 0));
        settled(v);
        assertThat(l.paints).isEqualTo(2);
        l.touch();
        BufferedImage img = settled(v);
        assertThat(l.paints).isEqualTo(3);
        assertThat(new Color(img.getRGB(10, 10), true)).isEqualTo(Color.BLUE);
    }

    @Test
    void untilTheNewPictureIsDrawnTheLastOneShowsMovedWithTheView() throws Exception {
        MapView v = view();
        FillLayer l = new FillLayer("roads", Color.BLUE, false, true);
        v.addLayer(l);
        settled(v);
        // the layer fills the upper left quarter (100 x 50 px); panned 40 px right, the old picture moves along
        v.setState(v.state().panBy(40, 0));
        BufferedImage img = paint(v);
        assertThat(new Color(img.getRGB(120, 10), true)).isEqualTo(Color.BLUE);
        assertThat(new Color(img.getRGB(20, 10), true)).isEqualTo(v.getBackground());
    }

    @Test
    void aFailingCacheableLayerIsReportedAndNotDrawnAgainForTheSameView() throws Exception {
        MapView v = view();
        FillLayer broken = new FillLayer("broken", Color.GREEN, true, true);
        v.addLayer(broken);
        settled(v);
        settled(v);
        assertThat(v.failureOf(broken)).contains("broken on purpose");
        assertThat(broken.paints).isEqualTo(1);
    }

    @Test
    void layersPaintInOrderTopLast() throws Exception {
        MapView v = view();
        v.addLayer(new FillLayer("a", Color.RED, false, false));
        v.addLayer(new FillLayer("b", Color.BLUE, false, true));
        BufferedImage img = settled(v);
        assertThat(new Color(img.getRGB(10, 10), true)).isEqualTo(Color.BLUE);
    }

    @Test
    void scaleBarLengthsAreRoundNumbers() {
        assertThat(MapView.niceLength(730)).isEqualTo(500);
        assertThat(MapView.niceLength(0.27)).isEqualTo(0.2, org.assertj.core.api.Assertions.within(1e-12));
        assertThat(MapView.niceLength(1999)).isEqualTo(1000);
        assertThat(MapView.formatLength(2000)).isEqualTo("2 km");
        assertThat(MapView.formatLength(50)).isEqualTo("50 m");
    }
}
