# Weather preset (MODELS.md section 10): a wet spring day after a heavy shower.
name: after-rain
season_moisture_pct: 26       # seasonal soil moisture w0, percent, 0 .. 100
rain_24h_mm: 15               # rain in the last 24 h, mm, 0 .. 500
temperature_c: 12             # degrees C
days_below_zero: 0
ice_thickness_cm: 0           # cm
