# Frozen lakes (LAS class 9 water), MODELS.md section 7: the ice carries P = A * h^2 kg (Gold's formula,
# h ice thickness in cm). The study's A ranges 3.5 .. 7 kg/cm2; 3.5 is the careful end.
gold_a_kg_per_cm2: 3.5
thickness_sigma_cm: 2         # standard deviation of the ice thickness, cm (success probability on ice)
