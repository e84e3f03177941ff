# Alternative routes (DESIGN.md "Alternative routes"; Abraham, Delling, Goldberg, Werneck).
max_stretch: 1.4              # c: an alternative costs at most c times the best route (the study used 2)
max_share: 0.6                # gamma: share of length an alternative may repeat of any route accepted before it
local_optimality: 0.25        # alpha: the section of alpha * d(s,t) around the via node must be a shortest path
max_routes: 3                 # k: routes offered, the best one included
corridor_cell_m: 40           # grid cell side that compares off-road stretches (same field = same route), metres
ranking: plateau              # plateau (Abraham et al.'s 2l + sigma - pl) or cost (increasing cost)
max_candidate_checks: 500     # candidates fully checked per query at most
require_local_optimality: true  # false only flags candidates that fail the T-test
max_local_searches: 40        # T-test searches per query at most (bounds the time on terrain grids)
