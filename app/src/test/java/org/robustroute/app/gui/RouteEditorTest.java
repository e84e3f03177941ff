package org.robustroute.app.gui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.robustroute.app.gui.map.LatLon;

class RouteEditorTest {
    /** A route running east along latitude 50 from lon 11.0 to 11.1, as {lats, lons}. */
    private static final double[][] LINE = {{50, 50, 50, 50, 50}, {11.0, 11.025, 11.05, 11.075, 11.1}};

    @Test
    void positionAlongCountsSegmentsAndFractions() {
        assertThat(RouteEditor.positionAlong(LINE, new LatLon(50.001, 11.0))).isCloseTo(0, within(1e-9));
        assertThat(RouteEditor.positionAlong(LINE, new LatLon(49.999, 11.0375))).isCloseTo(1.5, within(1e-6));
        assertThat(RouteEditor.positionAlong(LINE, new LatLon(50, 11.2))).isCloseTo(4, within(1e-9));
    }

    @Test
    void addedCheckpointGoesBetweenTheCheckpointsAroundItInTravelOrder() {
        List<LatLon> cps = List.of(new LatLon(50, 11.0), new LatLon(50, 11.03), new LatLon(50, 11.08),
                new LatLon(50, 11.1));
        assertThat(RouteEditor.insertionIndex(cps, LINE, new LatLon(50, 11.01))).isEqualTo(1);
        assertThat(RouteEditor.insertionIndex(cps, LINE, new LatLon(50, 11.05))).isEqualTo(2);
        assertThat(RouteEditor.insertionIndex(cps, LINE, new LatLon(50, 11.09))).isEqualTo(3);
    }

    @Test
    void addedCheckpointOnATwoPointRouteGoesBetweenStartAndDestination() {
        List<LatLon> cps = List.of(new LatLon(50, 11.0), new LatLon(50, 11.1));
        assertThat(RouteEditor.insertionIndex(cps, LINE, new LatLon(50, 11.09))).isEqualTo(1);
        assertThat(RouteEditor.insertionIndex(cps, null, new LatLon(50, 11.09))).isEqualTo(1);
    }
}
