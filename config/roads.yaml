# Road network settings for the OSM import (config/roads.yaml).
#
# highways: the OSM highway=* classes a truck may drive. A class missing here is not imported.
#   speed_kmh: typical travel speed on the class where a way has no usable maxspeed, km/h.
#              The weighting caps it by the vehicle's top speed.
#   default_surface: friction category (see osm_surfaces) of a way of this class without a known surface tag;
#              asphalt when not given.
highways:
  motorway:       { speed_kmh: 100 }
  motorway_link:  { speed_kmh: 60 }
  trunk:          { speed_kmh: 80 }
  trunk_link:     { speed_kmh: 50 }
  primary:        { speed_kmh: 70 }
  primary_link:   { speed_kmh: 45 }
  secondary:      { speed_kmh: 60 }
  secondary_link: { speed_kmh: 40 }
  tertiary:       { speed_kmh: 50 }
  tertiary_link:  { speed_kmh: 35 }
  unclassified:   { speed_kmh: 40 }
  residential:    { speed_kmh: 30 }
  living_street:  { speed_kmh: 7 }
  service:        { speed_kmh: 20 }
  road:           { speed_kmh: 30 }
  track:          { speed_kmh: 15, default_surface: offroad }

# implicit_maxspeed_kmh: what an implicit maxspeed value stands for, km/h
# (https://wiki.openstreetmap.org/wiki/Key:maxspeed#Implicit_maxspeed_values).
# "none" (no limit) and the motorway codes without a limit use the typical speed driven there
# (German advisory speed, Richtgeschwindigkeit, 130 km/h). Values of the form CC:zoneNN or
# CC:zone:NN (for example DE:zone30) are read as NN km/h without an entry here.
implicit_maxspeed_kmh:
  "none": 130
  "walk": 7
  "DE:urban": 50
  "DE:rural": 100
  "DE:trunk": 100
  "DE:motorway": 130
  "DE:living_street": 7
  "DE:bicycle_road": 30
  "DE:walk": 7
  "AT:urban": 50
  "AT:rural": 100
  "AT:trunk": 100
  "AT:motorway": 130
  "AT:living_street": 5
  "AT:bicycle_road": 30
  "AT:walk": 5
  "CH:urban": 50
  "CH:rural": 80
  "CH:trunk": 100
  "CH:motorway": 120
  "CH:living_street": 20
  "CH:walk": 5

# osm_surfaces: which OSM surface=* values count as which friction category of config/surfaces.yaml
# (MODELS.md section 4). Values starting with "concrete" (concrete:plates, concrete:lanes) count as concrete.
# A value not listed gives the class's default_surface.
osm_surfaces:
  asphalt:  [paved, asphalt, chipseal, paving_stones, sett, cobblestone, unhewn_cobblestone, bricks, metal, wood]
  concrete: [concrete]
  gravel:   [gravel, compacted, fine_gravel, pebblestone]
  offroad:  [unpaved, ground, dirt, earth, grass, grass_paver, mud, sand]

# osm_track_types: the friction category of a track (any way) with an OSM tracktype=* but no known surface=*
# (MODELS.md section 4; surface wins where both are tagged). grade1 is solid (paved or heavily compacted), grade2
# mostly gravel, grade3 an even mix of hard and soft material (mixed: gravel friction, and a soil checked for
# bearing with a reduced moisture effect, see mixed_track in soils.yaml), grade4 and grade5 mostly soil and
# grass: off-road soil, checked for bearing capacity. Categories: asphalt, concrete, gravel, offroad, mixed.
osm_track_types:
  grade1: asphalt
  grade2: gravel
  grade3: mixed
  grade4: offroad
  grade5: offroad
