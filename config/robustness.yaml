# Robustness index and success probabilities (MODELS.md sections 1, 2, 8, 9). See robustness/README.md.

# reliability: P = Phi(beta), bearing beta = ln(C_design / D) / sqrt(ln(1 + V^2)) (V per soil, config/soils.yaml
#   capacity_cov), slope beta = (theta_max - theta) / sigma_theta, ice beta = (h - h_needed) / sigma_h.
# study: the study's P = erf(max(0, margin) / (sigma sqrt 2)) with the bearing sigma below; for its figures only.
probability_form: reliability

# What decides whether soft ground carries (MODELS.md section 5): terzaghi (q_f against the ground pressure, the
# study's criterion) | cone_index (the soil's rating cone index RCI(w) of config/soils.yaml against the vehicle cone
# index vehicle_cone_index_kpa of config/vehicles/*.yaml, NRMM go/no-go; same probability form and capacity_cov).
bearing_criterion: terzaghi

sigma:
  slope_deg: 1.0                    # standard deviation of a measured slope, degrees (both forms), on a DEM of ...
  slope_reference_dem_pixel_m: 30   # ... this pixel side, metres (about 1 deg for 30 m SRTM on gentle ground); a
                                    # coarser DEM smooths more away: sigma = slope_deg * pixel / this (SRTM3 at
                                    # 50 N, 93 m: 3.1 deg), never below slope_deg; a graph without DEM: slope_deg
  bearing_moisture_delta_pct: 2     # reliability: C_design is the lowest q_f over w +- this; study: the sigma is
                                    # the change of q_f caused by +-this moisture ...
  bearing_temperature_delta_c: 2    # ... and +-2 degrees C (study 3.1.2.8; study form only) ...
  bearing_min_relative: 0.05        # ... but never below 5 % of q_f (study form only)

# Along a route the uncertainty is shared over space (MODELS.md section 2): a ground unit of length l counts as
# 1 + l / L_c independent trials of its weakest edge. Searches use (l_e / L_c) * (-ln P_e) per edge.
correlation_length_m:
  slope: 100                        # one DEM error covers a slope, m
  bearing: 250                      # one moisture error covers a field, m

# Mean maximum pressure (MODELS.md section 3), the default ground pressure of config/vehicles/*.yaml.
# Wheels, Larminie (J. Terramechanics 29(2), 1992): MMP = K W / (n b^0.85 d^1.15 sqrt(delta / d)),
# W kN, b tyre width m, d tyre diameter m, delta deflection m, n wheels -> kPa; K per number of axles.
# Tracks, Rowland (1972): MMP = K_t W / (2 n_r b sqrt(p d)), n_r road wheels per track, b belt width m,
# p track pitch m, d road wheel diameter m -> kPa.
ground_pressure:
  mmp_wheeled_k_by_axles: { 2: 3.65, 3: 3.90, 4: 4.35 }
  mmp_tracked_k: 1.26

# The default route of `route --vehicle/--weather/--threats`, the demo and the GUI (MODELS.md section 2): the fastest
# route whose success probability (slope x bearing x exposure) reaches min_success_probability, taken from the time
# vs robustness front; where none does, the most robust candidate, with a message. `route --min-success P` overrides.
default_route:
  min_success_probability: 0.9
  candidates: 8                     # routes of the front scored exactly, at most (fastest and most robust included)

combination:
  method: geometric_mean            # product | geometric_mean (weighted, eq. 3.2-3.3) | minimum
  weights:                          # factor weights of the geometric mean (non-negative)
    slope: 1
    bearing: 1
    exposure: 1
    reroute: 1
  default_weight: 1                 # weight of a factor not listed

edges:
  min_success_probability: 0.05     # an edge less likely than this to succeed is closed (0 closes only P = 0)
  bearing_on_unpaved_roads: true    # check bearing capacity on road edges with an off-road surface too

exposure:
  threat_height_m: 2                # observer or radar height above the ground, m
  target_height_m: 3                # vehicle height for line of sight, m
  line_of_sight_step_m: 30          # terrain check step between threat and vehicle, m (about the DEM spacing)
  edge_sample_step_m: 25            # largest distance between exposure samples along an edge, m

# The re-routability factor's tolerance lives with the roadblock simulation: config/simulation.yaml tolerance_min.
