# Defaults of plain routing (the fastest/shortest weightings without a vehicle or weather model).
algorithm: bidijkstra          # dijkstra | bidijkstra | astar | biastar (bidirectional A*)
top_speed_kmh: 90              # cap on road speeds, km/h (the default radar truck's top speed)
offroad_speed_kmh: 30          # speed on terrain and link edges, km/h
snap_max_distance_m: 1000      # a start, via point or destination farther than this from every edge is refused, m
