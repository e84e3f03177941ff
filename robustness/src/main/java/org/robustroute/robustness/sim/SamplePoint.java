package org.robustroute.robustness.sim;

/**
 * Where a roadblock is placed along a route.
 *
 * @param index   position in the route's sample list (ordered by distance along the route)
 * @param lat     latitude of the block's centre on the route, degrees
 * @param lon     longitude, degrees
 * @param alongM  metres from the route's start
 * @param fromM   start of the stretch of route the point stands for, metres from the start
 * @param toM     end of that stretch, metres from the start
 * @param weightM route length the point counts for in the length shares, metres (the stretch for equidistant
 *                points; route length / count for random points, so shares are unbiased Monte Carlo estimates)
 */
public record SamplePoint(int index, double lat, double lon, double alongM, double fromM, double toM,
                          double weightM) {
}
