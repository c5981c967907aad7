# The paper's Fig. 12 case (Table V, L23 row): R23 fails. What the fleet does today:
# R32 clears its end by rule 3 at once (its opposite adjacent is silent). Bus 2's other
# infeeds are cleared by rule 3 as remote backup, one after another as the fault current
# shifts onto them: R43 (it sees R32 picked up and R23 silent), R52, R42 and last R12, about
# 160 ms after inception, against the paper's 0.66-1.01 ms. S2 keeps feeding the fault
# through R23's closed breaker: a breaker-failure scheme at bus 2 would be needed (README,
# Known limits).
name: pole-pole fault on L23 at 50 %, R23 silent
duration_ms: 400
fault: {type: pole_pole, line: L23, position_pct: 50, resistance_ohm: 0.01, inception_ms: 100}
silenced_relays: [R23]
expect:
  trips: {R32: 3, R43: 3, R52: 3, R42: 3, R12: 3}
  breakers_open: [R32, R43, R52, R42, R12]
