# The paper's Fig. 12 case (Table V, L23 row): R23 fails, so R12 trips as backup by rule 3.
name: pole-pole fault on L23 at 50 %, R23 silent
duration_ms: 250
fault: {type: pole_pole, line: L23, position_pct: 50, resistance_ohm: 0.01, inception_ms: 100}
silenced_relays: [R23]
