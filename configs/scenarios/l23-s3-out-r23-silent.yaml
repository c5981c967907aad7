# Pole-pole fault on L23 at 50 % with S3 out and R23 silent. What the fleet does today: R32
# trips by rule 3 at once, then bus 2's other infeeds by rule 3 as the fault current shifts
# onto them: R52 (86 ms), R42 (141 ms) and R12 last (194 ms). No relay outside them trips
# (R15 did until the load floors counted forward load only); S2 still feeds the fault
# through R23's closed breaker (README, Known limits).
name: pole-pole fault on L23 at 50 %, S3 out, R23 silent
duration_ms: 400
fault: {type: pole_pole, line: L23, position_pct: 50, resistance_ohm: 0.01, inception_ms: 100}
outages: {sources: [S3]}
silenced_relays: [R23]
expect:
  trips: {R32: 3, R52: 3, R42: 3, R12: 3}
  breakers_open: [R32, R52, R42, R12]
