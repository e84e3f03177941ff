# Soils for the bearing capacity of off-road ground (MODELS.md sections 5-7).
# q_f = c * Nc + 0.5 * B * gamma * Ngamma (Terzaghi, Oloo et al. form at depth 0).

top_layer_m: 0.1              # d_T, depth of the top layer whose moisture rain raises (study eq. 3.18), m
capacity_cov: 0.3             # coefficient of variation V of q_f (MODELS.md 1; 0.2-0.4 usual), unless a soil has its own
specific_gravity: 2.65        # G_s of the solids, for the saturation moisture w_sat = 100 (rho_w / rho_d - 1 / G_s)

# Frost (MODELS.md section 7). depth: frost depth z = k sqrt(F), F the freezing index in C days (weather
# freezing_index_c_days, else days_below_zero * -temperature_c); frost deeper than bearing_depth_m carries with
# frozen_strength_kpa; a thaw (temperature above 0 with a freezing index) multiplies q_f by thaw_capacity_factor.
# study: the study's frozen cohesion = cohesion_factor * cohesion after days_below_zero_min days below 0 C.
frost:
  form: depth
  days_below_zero_min: 3      # days below 0 C after which the ground counts as frozen (study form; also snow friction)
  cohesion_factor: 10         # study form: cohesion of frozen ground = factor * unfrozen cohesion (the study cites 10-100)
  bearing_depth_m: 0.3        # frost shallower than this does not carry the wheel load, m
  frozen_strength_kpa: 3000   # bearing capacity of frozen ground, kPa (frozen silts and clays at a few degrees below 0
                              # have an unconfined strength of 2-10 MPa, Andersland and Ladanyi; the careful end)
  thaw_capacity_factor: 0.5   # q_f share left during a thaw after frost: melt water cannot drain through the frost below
  stefan_k_cm_per_sqrt_c_day: 4   # Stefan coefficient k, cm per sqrt(C day) (about 2-5; the middle), unless a soil has its own

soils:
  # Black soil of north-east China, Dong et al. (study eq. 3.7), built in as its fitted formulas.
  black-soil:
    model: dong-black-soil
    unit_weight_kn_m3: 18     # gamma, kN/m3
    dry_density_kg_m3: 1300   # rho_T, kg/m3
    # Rating cone index RCI (cone index x remoulding index) against moisture, [w %, RCI kPa], for
    # bearing_criterion: cone_index (config/robustness.yaml). 1 NRMM cone index unit = 1 psi = 6.895 kPa.
    cone_index:
      source: "ILLUSTRATIVE: the falling shape of rating cone index against moisture of fine-grained soils in the
        NRMM soil-strength relations (Rula and Nuttall, WES TR 3-726, 1971), placed so that it ends near this soil's
        saturation; not measured for this soil. Replace with field cone-penetrometer data for real use."
      points: [[10, 2400], [20, 1400], [26, 700], [30, 380], [34, 190], [39, 70]]
  # Table soils: points [moisture w %, cohesion c kPa, friction angle phi degrees], interpolated linearly,
  # constant beyond the first and last point. The two below are ILLUSTRATIVE: they reproduce the behaviour the
  # study reports (3.1.2.4) for the red soil of Zhang et al. (stronger than black soil, wider moisture window)
  # and the gypseous soil of Al-Obaydi (peak strength at 10-15 %, weak when too dry as well as too wet), not
  # the papers' measured values. Replace them with laboratory data for real use.
  red-soil:
    model: table
    unit_weight_kn_m3: 17.5
    dry_density_kg_m3: 1350
    cone_index:
      source: "ILLUSTRATIVE: the falling shape of rating cone index against moisture of fine-grained soils in the
        NRMM soil-strength relations (Rula and Nuttall, WES TR 3-726, 1971), placed so that it ends near this soil's
        saturation; not measured for this soil. Replace with field cone-penetrometer data for real use."
      points: [[10, 2800], [20, 1900], [30, 1000], [36, 450], [40, 150]]
    points:
      - [10, 120, 35]
      - [20, 95, 32]
      - [30, 60, 29]
      - [38, 25, 26]
      - [45, 8, 24]
      - [50, 2, 22]
  gypseous-soil:
    model: table
    unit_weight_kn_m3: 16
    dry_density_kg_m3: 1450
    cone_index:
      source: "ILLUSTRATIVE: low when too dry (loose gypsum sand), highest near 12 %, falling when wet, after the
        behaviour the study reports (3.1.2.4); not measured. Replace with field data for real use."
      points: [[3, 150], [8, 600], [12, 900], [16, 600], [22, 200], [28, 60]]
    points:
      - [3, 4, 30]
      - [8, 15, 32]
      - [12, 28, 33]
      - [16, 20, 31]
      - [22, 6, 28]
      - [28, 2, 25]

# Which soil lies under which LAS land class of terrain edges; 'default' also serves unpaved roads.
land_class_soil:
  default: black-soil
  1: black-soil
  2: black-soil
  3: black-soil
  4: black-soil

# Tracks of mixed hard and soft material (tracktype=grade3, MODELS.md section 4; surface "mixed" in roads.yaml):
# gravel friction, and the unpaved roads' soil (land_class_soil default) checked for bearing at a moisture pulled
# towards its strongest state, w_eff = reference_moisture_pct + moisture_effect_factor * (w - reference_moisture_pct):
# the hard part holds no water and keeps its strength. A decision, not a measured law (no source gives a graded
# track's strength against moisture): 1 makes a grade3 track a field, 0 a track moisture never weakens.
mixed_track:
  reference_moisture_pct: 12      # black soil's cohesion peak (Dong et al., MODELS.md section 5), %
  moisture_effect_factor: 0.5     # share of the moisture's distance from the reference the mixture feels
