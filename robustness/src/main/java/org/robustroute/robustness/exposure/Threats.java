package org.robustroute.robustness.exposure;

import java.util.List;

/**
 * The threats of a scenario: point threats (observers, radars) and polygon zones.
 *
 * @param source where they were read from, for messages
 */
public record Threats(List<PointThreat> points, List<ThreatZone> zones, String source) {
    /** No threats. */
    public static final Threats NONE = new Threats(List.of(), List.of(), "none");

    public Threats {
        points = List.copyOf(points);
        zones = List.copyOf(zones);
    }

    /** @return true when there is nothing to avoid */
    public boolean isEmpty() {
        return points.isEmpty() && zones.isEmpty();
    }
}
