# A downstream fault for R12 with correct adjacent operation (Table IV, L23 row): R23 and
# R32 clear it; R12 arms rule 2 and drops off when R23's breaker opens.
name: pole-pole fault on L23 at 50 %
duration_ms: 250
fault: {type: pole_pole, line: L23, position_pct: 50, resistance_ohm: 0.01, inception_ms: 100}
