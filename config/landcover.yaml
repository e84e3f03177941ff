# Land classes derived from OpenStreetMap when no classification raster is given (config/landcover.yaml).
# Read by org.robustroute.terrain.OsmLandcover. Codes are LAS 1.4 classes (DESIGN.md, Terrain), the same codes
# and burn order as the shipped north-bayreuth_landclass_las.tif (see shared/data/PROVENANCE.md).

# Pixel size of the derived class grid, metres (the grid is regular in longitude/latitude, so pixels are this
# size at the area's centre latitude). Edges are validated against every pixel they cross.
pixel_m: 10

# Class of every pixel no step below burns: open or unmapped land counts as ground.
base_class: 2

# Burn steps, in order: a later step overwrites an earlier one.
#   class:       LAS code burned
#   geometry:    area (closed ways and multipolygon relations, pixels whose centre lies inside) or
#                line (every way, along its centre line)
#   all_touched: true also burns every pixel the outline or line touches (buildings, rivers: a gap of one
#                diagonal pixel must not open a way through)
#   tags:        key -> values; a feature matches when one of its tags has one of the values
#                ("*" = any value except "no")
#   exclude:     key -> values; a matching feature with one of these tags is skipped
steps:
  - class: 3          # low vegetation
    geometry: area
    tags:
      landuse: [farmland, meadow, grass, greenfield, recreation_ground, allotments, village_green, cemetery]
      natural: [grassland, heath, wetland]
      leisure: [park, garden, common, pitch, playground]
  - class: 4          # medium vegetation
    geometry: area
    tags:
      natural: [scrub]
      landuse: [orchard, vineyard]
  - class: 5          # high vegetation
    geometry: area
    tags:
      landuse: [forest]
      natural: [wood]
  - class: 9          # water areas
    geometry: area
    tags:
      natural: [water]
      landuse: [basin, reservoir]
      waterway: [riverbank, dock]
  - class: 9          # rivers and canals as lines
    geometry: line
    all_touched: true
    tags:
      waterway: [river, canal]
  - class: 6          # buildings
    geometry: area
    all_touched: true
    tags:
      building: ["*"]
  - class: 11         # road surface (tunnels left out, so bridges show as road across the water)
    geometry: line
    tags:
      highway: [motorway, motorway_link, trunk, trunk_link, primary, primary_link, secondary, secondary_link,
                tertiary, tertiary_link, unclassified, residential, living_street, service, road]
    exclude:
      tunnel: ["*"]
