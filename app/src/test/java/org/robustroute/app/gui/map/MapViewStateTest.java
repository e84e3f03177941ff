package org.robustroute.app.gui.map;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.awt.geom.Point2D;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.robustroute.graph.BBox;

class MapViewStateTest {

    @Test
    void screenToMapAndBackReturnsTheSamePixel() {
        Random rnd = new Random(7);
        for (int i = 0; i < 500; i++) {
            MapViewState s = MapViewState.of(-80 + 160 * rnd.nextDouble(), -179 + 358 * rnd.nextDouble(),
                    Math.exp(Math.log(MapViewState.MIN_SCALE) + rnd.nextDouble() * 10), 200 + rnd.nextInt(1500),
                    200 + rnd.nextInt(1000));
            double x = rnd.nextDouble() * s.width();
            double y = rnd.nextDouble() * s.height();
            LatLon ll = s.toLatLon(x, y);
            Point2D.Double p = s.toScreen(ll.lat(), ll.lon());
            assertThat(p.x).isCloseTo(x, within(1e-6));
            assertThat(p.y).isCloseTo(y, within(1e-6));
        }
    }

    @Test
    void mapToScreenAndBackReturnsTheSamePoint() {
        MapViewState s = MapViewState.of(49.98, 11.60, 3.0, 1000, 700);
        Random rnd = new Random(3);
        for (int i = 0; i < 200; i++) {
            double lat = 49.95 + 0.06 * rnd.nextDouble();
            double lon = 11.55 + 0.1 * rnd.nextDouble();
            Point2D.Double p = s.toScreen(lat, lon);
            LatLon back = s.toLatLon(p.x, p.y);
            assertThat(back.lat()).isCloseTo(lat, within(1e-9));
            assertThat(back.lon()).isCloseTo(lon, within(1e-9));
        }
    }

    @Test
    void centreOfTheComponentShowsTheCentrePoint() {
        MapViewState s = MapViewState.of(49.98, 11.60, 3.0, 1000, 700);
        assertThat(s.screenX(11.60)).isCloseTo(500, within(1e-9));
        assertThat(s.screenY(49.98)).isCloseTo(350, within(1e-9));
        assertThat(s.screenY(50.0)).isLessThan(350);  // north is up
        assertThat(s.screenX(11.7)).isGreaterThan(500);  // east is right
    }

    @Test
    void zoomKeepsThePointUnderTheCursor() {
        MapViewState s = MapViewState.of(49.98, 11.60, 5.0, 1000, 700);
        LatLon before = s.toLatLon(123, 456);
        MapViewState z = s.zoomAt(2, 123, 456);
        assertThat(z.scale()).isCloseTo(2.5, within(1e-12));
        LatLon after = z.toLatLon(123, 456);
        assertThat(after.lat()).isCloseTo(before.lat(), within(1e-9));
        assertThat(after.lon()).isCloseTo(before.lon(), within(1e-9));
    }

    @Test
    void zoomStopsAtTheLimits() {
        MapViewState s = MapViewState.of(49.98, 11.60, 1.0, 800, 600);
        MapViewState in = s;
        MapViewState out = s;
        for (int i = 0; i < 100; i++) {
            in = in.zoomAt(2, 400, 300);
            out = out.zoomAt(0.5, 400, 300);
        }
        assertThat(in.scale()).isEqualTo(MapViewState.MIN_SCALE);
        assertThat(out.scale()).isEqualTo(MapViewState.MAX_SCALE);
        assertThat(MapViewState.of(0, 0, 0, 10, 10).scale()).isEqualTo(MapViewState.MAX_SCALE);
        assertThat(MapViewState.of(0, 0, 1e-9, 10, 10).scale()).isEqualTo(MapViewState.MIN_SCALE);
    }

    @Test
    void panMovesTheContentWithTheMouse() {
        MapViewState s = MapViewState.of(49.98, 11.60, 5.0, 1000, 700);
        LatLon under = s.toLatLon(300, 200);
        MapViewState p = s.panBy(40, -25);
        Point2D.Double moved = p.toScreen(under.lat(), under.lon());
        assertThat(moved.x).isCloseTo(340, within(1e-6));
        assertThat(moved.y).isCloseTo(175, within(1e-6));
    }

    @Test
    void zoomToBoxShowsTheWholeBoxWithTheMargin() {
        BBox box = new BBox(11.52, 49.93, 11.68, 50.02);
        MapViewState s = MapViewState.fit(box, 900, 600, 30);
        BBox v = s.visibleBox();
        assertThat(v.minLon()).isLessThanOrEqualTo(box.minLon());
        assertThat(v.maxLon()).isGreaterThanOrEqualTo(box.maxLon());
        assertThat(v.minLat()).isLessThanOrEqualTo(box.minLat());
        assertThat(v.maxLat()).isGreaterThanOrEqualTo(box.maxLat());
        // the limiting side touches the margin
        double left = s.screenX(box.minLon());
        double top = s.screenY(box.maxLat());
        assertThat(Math.min(left, top)).isCloseTo(30, within(1e-6));
    }

    @Test
    void groundScaleAtBayreuthIsProjectedScaleTimesCosineOfLatitude() {
        MapViewState s = MapViewState.of(50, 11.6, 10, 800, 600);
        assertThat(s.groundMetresPerPixel()).isCloseTo(10 * Math.cos(Math.toRadians(50)), within(1e-9));
    }

    @Test
    void resizingKeepsCentreAndScale() {
        MapViewState s = MapViewState.of(49.98, 11.60, 5.0, 1000, 700).withSize(400, 300);
        assertThat(s.center().lat()).isCloseTo(49.98, within(1e-9));
        assertThat(s.center().lon()).isCloseTo(11.60, within(1e-9));
        assertThat(s.scale()).isEqualTo(5.0);
        assertThat(s.width()).isEqualTo(400);
    }
}
