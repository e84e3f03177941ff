# Default vehicle: a 6x6 terrain truck carrying a radar shelter (the study's Scania SBA 111 with the
# ARTHUR radar), MODELS.md section 3. Units are in the key names.
name: radar-truck
kind: wheeled                 # wheeled | tracked
mass_kg: 15000                # total mass, kg
axles: 3
axle_loads_kg: [5000, 5000, 5000]  # load per axle, kg; optional (default: mass spread evenly); must sum to mass_kg
wheels_per_axle: 2
tyre_radius_m: 0.55
tyre_width_m: 0.37
tyre_pressure_kpa: 350        # inflation pressure, kPa
pressure_model: mmp           # mmp (mean maximum pressure, Larminie; default) | mellgren (nominal ground pressure) |
                              # pca (Oloo et al. PCA contact area, corrected b = 0.6 L: the tyre pressure)
# tyre_deflection_m: 0.035    # optional: tyre deflection under load for the MMP, m; default from the wheel load and
                              # tyre pressure (membrane estimate, 35 mm here)
vehicle_cone_index_kpa: 310   # VCI1 for bearing_criterion: cone_index, kPa (45 NRMM cone index units): a value of the
                              # class of 15 t 6x6 cross-country trucks; compute it from the NRMM mobility index for a
                              # real vehicle
width_m: 2.5                  # vehicle width, m; also the track width for the tipping angle unless track_width_m
height_m: 2.9                 # m; the centre of mass sits at half the height unless com_height_m is given
length_m: 8.0
top_speed_kmh: 90             # on roads, km/h
offroad_speed_kmh: 30         # off-road on open ground, km/h, times the factor of the land class below
# LAS land class -> off-road speed factor (0 < factor <= 1). A class not listed is impassable:
# 5 (high vegetation, forest) and 6 (building, never allowed) are left out on purpose.
# 9 (water) is only ever driven on ice that carries the vehicle by Gold's formula (config/ice.yaml).
land_classes:
  1: 0.6                      # unclassified
  2: 1.0                      # ground
  3: 0.8                      # low vegetation
  4: 0.4                      # medium vegetation: slow
  9: 0.5                      # water: on thick ice only
  11: 1.0                     # road surface
  17: 1.0                     # bridge deck
# Road rules (config/access.yaml): the OSM access categories the vehicle counts as, most specific first (hgv=no
# closes a road to it, motorcar=no does not), and the permits it holds: private, agricultural, forestry, emergency.
# None by default: an operator adds them per vehicle (a military or emergency vehicle may use forestry tracks).
# Limits compare mass_kg, the heaviest of axle_loads_kg, height_m, width_m and length_m.
access_categories: [hgv, goods]
access_permits: []
