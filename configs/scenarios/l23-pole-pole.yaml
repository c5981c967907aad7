# A downstream fault for R12 with correct adjacent operation (Table IV, L23 row): R23 and
# R32 clear it by rule 1. R12 does not trip: its pickup sits above what it carries for this
# fault and after the clearing. Upstream relays that do pick up (R43 arms rule 2) drop off
# when the grid condition shows L23 open at both ends.
name: pole-pole fault on L23 at 50 %
duration_ms: 250
fault: {type: pole_pole, line: L23, position_pct: 50, resistance_ohm: 0.01, inception_ms: 100}
expect:
  trips: {R23: 1, R32: 1}
  breakers_open: [R23, R32]
