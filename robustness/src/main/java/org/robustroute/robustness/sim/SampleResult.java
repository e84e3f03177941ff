package org.robustroute.robustness.sim;

/**
 * One sample point and what a block there does to the route.
 *
 * @param point   where the block is
 * @param verdict its outcome
 */
public record SampleResult(SamplePoint point, BlockVerdict verdict) {
}
