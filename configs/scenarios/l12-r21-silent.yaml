# A relay that is dead when its line faults (R21 silent: crashed, or killed and not yet
# back, `ied fleet --kill`). What the grid does then is remote backup, Fig. 7's rule 3 and
# nothing more (docs/protection.md, "A dead relay"): R12 finds R21 stale and trips by rule 3
# at once; nothing opens R21's breaker, so bus 2 keeps feeding the fault until the far ends
# of its other lines trip by rule 3 one after another as the current shifts onto them: R52,
# R42, R32 (87-138 ms). On the whole fleet that is not selective: R15 and R54 trip as
# well, and R43 at 135 ms (the forward-load floors lowered its pickup with no outage from
# 311 A to 172 A).
name: pole-pole fault on L12 at 50 %, R21 silent
duration_ms: 400
fault: {type: pole_pole, line: L12, position_pct: 50, resistance_ohm: 0.01, inception_ms: 100}
silenced_relays: [R21]
expect:
  trips: {R12: 3, R52: 3, R42: 3, R32: 3, R15: 3, R54: 3, R43: 3}
  breakers_open: [R12, R52, R42, R32, R15, R54, R43]
