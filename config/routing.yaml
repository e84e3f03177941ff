# Defaults of plain routing (the fastest/shortest weightings without a vehicle or weather model).
algorithm: bidijkstra          # dijkstra | bidijkstra | astar | biastar (bidirectional A*)
top_speed_kmh: 90              # cap on road speeds, km/h, 1 .. 300 (the default radar truck's top speed)
offroad_speed_kmh: 30          # speed on terrain and link edges, km/h, 0.1 .. 300
snap_max_distance_m: 1000      # a start, via point or destination farther than this from every edge is refused, m, 1 .. 1000000
