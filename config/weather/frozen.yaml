# Weather preset (MODELS.md section 10): deep winter, ground and lakes frozen.
name: frozen
season_moisture_pct: 25       # seasonal soil moisture w0, percent, 0 .. 100
rain_24h_mm: 0                # rain in the last 24 h, mm
temperature_c: -8             # degrees C
days_below_zero: 10           # days below 0 C (frozen ground from config/soils.yaml frost.days_below_zero_min)
ice_thickness_cm: 70          # ice on lakes, cm (the 15 t truck needs 65.5 cm at A = 3.5)
