# Ground friction coefficients mu (dimensionless), dry and wet: the study's Table 4.1 from Wong's handbook,
# MODELS.md section 4. Snow and ice are what frozen weather makes of off-road and wet paved surfaces.
friction:
  asphalt:  { mu_dry: 0.75, mu_wet: 0.45 }
  concrete: { mu_dry: 0.75, mu_wet: 0.70 }
  gravel:   { mu_dry: 0.55, mu_wet: 0.55 }   # no wet value given: assume dry
  offroad:  { mu_dry: 0.65, mu_wet: 0.40 }
  snow:     { mu_dry: 0.15, mu_wet: 0.15 }
  ice:      { mu_dry: 0.07, mu_wet: 0.07 }

# How wet the surface is after rain. threshold: wet when the rain of the last 24 h exceeds
# threshold_rain_24h_mm (the study's binary model). continuous: wet share s = clamp(rain / full_wet, 0, 1),
# mu = mu_dry - s * (mu_dry - mu_wet). A weather preset may choose the model with wetness_model.
wetness:
  model: threshold
  threshold_rain_24h_mm: 2            # mm in 24 h
  continuous_full_wet_rain_24h_mm: 10 # mm in 24 h
