# The issue's example: pole-pole fault on L23 at 50 %, S3 out, R23 silent.
name: pole-pole fault on L23 at 50 %, S3 out, R23 silent
duration_ms: 250
fault: {type: pole_pole, line: L23, position_pct: 50, resistance_ohm: 0.01, inception_ms: 100}
outages: {sources: [S3]}
silenced_relays: [R23]
