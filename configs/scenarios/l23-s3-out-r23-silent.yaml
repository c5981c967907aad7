# Pole-pole fault on L23 at 50 % with S3 out and R23 silent. What the fleet does today: R32
# trips by rule 3 at once, R12 backs R23 up by rule 3 (57 ms), then R52 and R42 by rule 3;
# R15 also trips by rule 3 on the current that S1 then pushes through it (not selective:
# README, Known limits).
name: pole-pole fault on L23 at 50 %, S3 out, R23 silent
duration_ms: 400
fault: {type: pole_pole, line: L23, position_pct: 50, resistance_ohm: 0.01, inception_ms: 100}
outages: {sources: [S3]}
silenced_relays: [R23]
expect:
  trips: {R32: 3, R12: 3, R52: 3, R42: 3, R15: 3}
  breakers_open: [R32, R12, R52, R42, R15]
