# Weather preset (MODELS.md section 10).
name: dry-summer
season_moisture_pct: 18       # seasonal soil moisture w0, percent (mass of water / mass of dry soil), 0 .. 100
rain_24h_mm: 0                # rain in the last 24 h, mm, 0 .. 500
temperature_c: 20             # air temperature, degrees C
days_below_zero: 0            # days the temperature has stayed below 0 C
ice_thickness_cm: 0           # ice on lakes, cm
# wetness_model: threshold    # optional: threshold | continuous (default from config/surfaces.yaml)
