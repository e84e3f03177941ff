# Off-road terrain grid settings for preprocessing (config/terrain.yaml).
# Read by org.robustroute.terrain.TerrainParams; the command line may override spacing, neighbours and bbox.

# Distance between neighbouring terrain nodes in the local metric frame, metres.
spacing_m: 20

# Neighbours each terrain node is joined to: 8 (the ring) or 16 (adds the knight's moves).
neighbours: 8

# LAS 1.4 class codes (see DESIGN.md, Terrain) any vehicle may cross. Which of these a given vehicle really
# crosses (a truck not through forest 5, water only on thick ice) is decided later by the weighting from the
# class stored on each edge. A terrain node needs one of these classes under it; every class pixel a terrain
# or link edge crosses must be one of these.
buildable_classes: [2, 3, 4, 5, 9, 11]

# Classes that are water: edges crossing them get the WATER flag (only a frozen lake with thick ice opens them).
water_classes: [9]

# Every class code the raster may legitimately hold. A code not listed here is unknown: it is counted in a
# warning and treated as impassable.
known_classes: [1, 2, 3, 4, 5, 6, 9, 11, 17]

# From least to most restrictive. The class stored on an edge is the most restrictive buildable class it
# crosses. Every buildable class must appear here.
restrictiveness_order: [11, 2, 3, 4, 5, 9]

# Links from each road node to nearby terrain nodes (both directions).
link_max_per_road_node: 4
# Search radius for link targets, in grid diagonals (1 = spacing_m * sqrt(2)).
link_radius_diagonals: 1.0

# Memory for decoded raster blocks, per raster file, megabytes. Rasters are read block by block, so memory
# stays bounded by this however large the raster is.
tile_cache_mb: 48

# Road grades (MODELS.md section 3): the largest grade sustained over this window along the road's geometry,
# sampled at the DEM's resolution; bridges and tunnels take the straight line between their ends. Metres.
road_grade_window_m: 50
# The window is never shorter than this many of the DEM's largest pixel sides: a slope estimate from a DEM spans
# at least two pixel spacings (Horn's 3x3 estimator), a grade over less is below the DEM's resolution and mostly its
# noise. SRTM3 at 50 N has 93 m pixels, so the window is 185 m there. Measured on North Bayreuth (share of road
# length over 12 % / over 25 %): net rise 2.4 % / 0.017 %; window 50 m 1.19 % over 25 %; 93 m 14.4 % / 0.12 %;
# 185 m 6.9 % / 0.003 %.
# 0 turns the floor off.
road_grade_window_min_dem_pixels: 2

# Cross-slope of road edges (MODELS.md section 3), checked against tipping and sliding like a terrain edge's: read
# from the DEM, one pixel to each side of the road's centre line along its geometry, only where the DEM shows the
# road itself, that is where its largest pixel side is at most this many metres (a lidar DEM of 1-5 m). A coarser
# DEM shows the hillside the road is cut into, while a road is built level across: SRTM's 30-93 m pixels would close
# every hillside road, so there the cross-slope stays unknown (read as 0). Metres; 0 never reads it.
road_cross_slope_max_dem_pixel_m: 5
