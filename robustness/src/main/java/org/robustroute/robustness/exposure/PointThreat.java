package org.robustroute.robustness.exposure;

/**
 * An observer or radar at a position.
 *
 * @param name        label for reports
 * @param lat         latitude, degrees
 * @param lon         longitude, degrees
 * @param rangeM      range r_max, metres
 * @param ratePerMin  detection rate lambda at the centre, per minute
 * @param heightM     height above the ground for line of sight, metres
 */
public record PointThreat(String name, ThreatKind kind, double lat, double lon, double rangeM, double ratePerMin,
                          double heightM) {
}
