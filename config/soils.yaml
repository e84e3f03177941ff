# Soils for the bearing capacity of off-road ground (MODELS.md sections 5-7).
# q_f = c * Nc + 0.5 * B * gamma * Ngamma (Terzaghi, Oloo et al. form at depth 0).

top_layer_m: 0.1              # d_T, depth of the top layer whose moisture rain raises (study eq. 3.18), m

frost:
  days_below_zero_min: 3      # days below 0 C after which the ground counts as frozen
  cohesion_factor: 10         # cohesion of frozen ground = factor * unfrozen cohesion (the study cites 10-100)

soils:
  # Black soil of north-east China, Dong et al. (study eq. 3.7), built in as its fitted formulas.
  black-soil:
    model: dong-black-soil
    unit_weight_kn_m3: 18     # gamma, kN/m3
    dry_density_kg_m3: 1300   # rho_T, kg/m3
  # Table soils: points [moisture w %, cohesion c kPa, friction angle phi degrees], interpolated linearly,
  # constant beyond the first and last point. The two below are ILLUSTRATIVE: they reproduce the behaviour the
  # study reports (3.1.2.4) for the red soil of Zhang et al. (stronger than black soil, wider moisture window)
  # and the gypseous soil of Al-Obaydi (peak strength at 10-15 %, weak when too dry as well as too wet), not
  # the papers' measured values. Replace them with laboratory data for real use.
  red-soil:
    model: table
    unit_weight_kn_m3: 17.5
    dry_density_kg_m3: 1350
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
