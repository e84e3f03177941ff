# Roadblock simulation defaults (DESIGN.md section "Simulation", MODELS.md section 9).
spacing_m: 50            # distance between equidistant sample points along a route, metres
random_points: 0         # > 0: that many random (Monte Carlo) sample points per route instead of equidistant ones
random_seed: 1           # seed of the random sample points; the same seed gives the same points
radius_m: 30             # radius of the circular roadblock around each sample point, metres
tolerance_min: 15        # a block whose penalty stays within this is re-routable (MODELS.md 9), minutes
model: discovered        # discovered (re-plan at the last node before the block) | known (known before departure)
threads: 0               # worker threads; 0 = one per available processor
merge_runs: true         # consecutive points closing the same edges are searched once and reported as one stretch
histogram_bins: 20       # bins of the penalty histogram between 0 and the route's worst finite penalty
confidence_z: 1.96       # normal quantile of the confidence interval of the Monte Carlo mean penalty (1.96 = 95 %)
