package org.robustroute.robustness.sim;

/**
 * Consecutive sample points with the same outcome (same closed edges, same detour), reported as one verdict for a
 * stretch of route: a bridge is one verdict, not twenty.
 *
 * @param fromM       start of the stretch, metres from the route's start
 * @param toM         end of the stretch, metres from the route's start
 * @param firstSample index of its first sample point
 * @param lastSample  index of its last sample point (inclusive)
 * @param verdict     the shared outcome
 */
public record Stretch(double fromM, double toM, int firstSample, int lastSample, BlockVerdict verdict) {
}
