# Robustness index and success probabilities (MODELS.md sections 1, 2, 8, 9).

sigma:
  slope_deg: 1.0                    # standard deviation of a measured slope, degrees
  bearing_moisture_delta_pct: 2     # the bearing sigma is the change of q_f caused by +-2 % moisture ...
  bearing_temperature_delta_c: 2    # ... and +-2 degrees C (study 3.1.2.8) ...
  bearing_min_relative: 0.05        # ... but never below 5 % of q_f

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
