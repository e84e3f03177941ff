# Defaults of plain routing (the fastest/shortest weightings without a vehicle or weather model).
algorithm: alt                 # dijkstra | bidijkstra | astar | biastar (bidirectional A*) | alt | bialt (landmarks)
top_speed_kmh: 90              # cap on road speeds, km/h, 1 .. 300 (the default radar truck's top speed)
offroad_speed_kmh: 30          # speed on terrain and link edges, km/h, 0.1 .. 300
snap_max_distance_m: 1000      # a start, via point or destination farther than this from every edge is refused, m, 1 .. 1000000

# Goal-directed exact search (ALT): landmarks computed once at preprocessing on a lower-bound metric, so one
# preparation serves every vehicle, weather and threat set. Roads count at their legal speed, else their class's
# speed of roads.yaml, at most landmark_road_speed_kmh; terrain and link edges at the off-road bound of their land
# class. No vehicle of config/vehicles and no plain weighting may be faster (top_speed_kmh, offroad_speed_kmh
# times land-class factor); a weighting that is faster on some edge is refused the landmarks at query time and
# searched without them (geodesic A* bound, bidirectional Dijkstra) instead.
# 32 landmarks: on the 540 km2 bench scale graph alt settles 12 % of bidirectional Dijkstra's nodes (8: 24 %, 16:
# 15 %, 48: 11 %); the rest of the gap to the exact cost is the metric's, where a vehicle may be faster off-road
# than the weighting asked for (tracked carrier 35 km/h on ground against the plain weighting's 30 km/h).
landmarks: 32                  # landmarks per graph, 0 .. 64 (0: none); memory 8 bytes per node and landmark
# Per query a landmark search evaluates only the landmarks that bound the cost between its ends best (active
# landmarks, as GraphHopper does): any subset gives an exact search; fewer read less per node but bound less
# tightly. On the 540 km2 bench scale graph 6 of 32 are the fastest (alt settles 50 k nodes instead of 45 k, bialt
# as many as with all 32).
landmarks_active: 6            # landmarks evaluated per query, 1 .. 64 (all of the graph's when it has fewer)
landmark_road_speed_kmh: 90    # km/h, 1 .. 300
landmark_offroad_speed_kmh: 35 # km/h, 0.1 .. 300, terrain and link edges of classes not listed below
# Off-road bound per LAS class, km/h: the fastest of offroad_speed_kmh above and every vehicle's off-road speed
# times its factor for the class (radar truck 30 km/h, tracked carrier 35 km/h; class 0 counts as 1).
landmark_offroad_speed_kmh_by_class: {1: 30, 3: 31.5, 4: 30, 5: 30, 9: 30}
