# The time against robustness front (route --pareto, the demo; DESIGN.md "Alternative routes").
# Two routes of the front are both offered only when they differ by at least one of these gaps; of two that
# differ by less in both, the faster is kept (the most robust route is kept in place of a trade-off).
min_time_gap_s: 5             # routes closer in travel time than this, seconds ...
min_probability_gap: 0.01     # ... are both offered only when their success probabilities differ by more than this
