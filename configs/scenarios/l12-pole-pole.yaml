# The paper's Fig. 11 case: pole-pole fault on L12, no outage. R12 and R21 trip by rule 1
# and clear it; no other relay trips, before or after the clearing (the main job).
name: pole-pole fault on L12 at 50 %
duration_ms: 250
fault: {type: pole_pole, line: L12, position_pct: 50, resistance_ohm: 0.01, inception_ms: 100}
expect:
  trips: {R12: 1, R21: 1}
  breakers_open: [R12, R21]
