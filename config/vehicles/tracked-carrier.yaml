# A tracked armoured carrier of about 12 t (dimensions of the M113 family). Units are in the key names.
name: tracked-carrier
kind: tracked
mass_kg: 12300
track_contact_length_m: 2.67  # length of one track on the ground, m
track_belt_width_m: 0.38      # width of one track belt, m
pressure_model: mmp           # mmp (Rowland's mean maximum pressure, default) | nominal (weight over the two prints)
road_wheels_per_track: 5      # M113: five road wheels a side
track_pitch_m: 0.152          # track pitch, m (6 in)
road_wheel_diameter_m: 0.61   # road wheel diameter, m (24 in)
vehicle_cone_index_kpa: 180   # VCI1 for bearing_criterion: cone_index, kPa (26 NRMM units): the class of 12 t tracked
                              # carriers; compute it from the NRMM mobility index for a real vehicle
width_m: 2.69
track_width_m: 2.3            # distance between the track centres, m (for the tipping angle)
height_m: 2.5
com_height_m: 1.1
length_m: 4.9
top_speed_kmh: 64
offroad_speed_kmh: 35
# LAS land class -> off-road speed factor; not listed = impassable (6 buildings never).
land_classes:
  1: 0.7
  2: 1.0
  3: 0.9
  4: 0.6
  5: 0.15                     # high vegetation: a tracked vehicle can push through light forest, slowly
  9: 0.5                      # water: on thick ice only
  11: 1.0
  17: 1.0
# Road rules (config/access.yaml): access categories it counts as and permits it holds (none by default).
# A tracked vehicle has no axles: maxaxleload limits compare its whole mass. military_load_class is compared with
# maxweight:military (STANAG 2021; about 13 for the M113 family).
access_categories: [hgv]
access_permits: []
military_load_class: 13
