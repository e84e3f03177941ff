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
        int paints;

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
    void cacheableLayerIsRepaintedOnlyWhenStateOrContentChanges() {
        MapView v = view();
        FillLayer l = new FillLayer("roads", Color.BLUE, false, true);
        v.addLayer(l);
        paint(v);
        paint(v);
        assertThat(l.paints).isEqualTo(1);
        v.setState(v.state().panBy(5, 0));
        paint(v);
        assertThat(l.paints).isEqualTo(2);
        l.touch();
        BufferedImage img = paint(v);
        assertThat(l.paints).isEqualTo(3);
        assertThat(new Color(img.getRGB(10, 10), true)).isEqualTo(Color.BLUE);
    }

    @Test
    void layersPaintInOrderTopLast() {
        MapView v = view();
        v.addLayer(new FillLayer("a", Color.RED, false, false));
        v.addLayer(new FillLayer("b", Color.BLUE, false, true));
        BufferedImage img = paint(v);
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
