# The solar DC microgrid of the paper (modified IEEE 14-bus), Table I and section II.A.
# This file is the single description of the grid: the SCL generator, the grid model and the
# setting derivation all read it. Nothing about the grid is hard-coded elsewhere.
name: solar-dc-microgrid-14bus
reference: "Sanati, Azzouz, Awad: An Adaptive Overcurrent Protection for Solar-based DC Microgrids Using IEC 61850"

grounding: TN-S
pole_voltage_v: 750            # +/-750 VDC everywhere but the 380 V area
cable:
  resistance_ohm_per_km: 0.018
  inductance_mh_per_km: 3.2

buses:                         # nominal pole-to-pole voltage of each bus
  B1: {nominal_v: 1500}
  B2: {nominal_v: 1500}
  B3: {nominal_v: 1500}
  B4: {nominal_v: 1500}
  B5: {nominal_v: 1500}
  B6: {nominal_v: 1500}
  B7: {nominal_v: 380}
  B8: {nominal_v: 380}
  B9: {nominal_v: 1500}
  B10: {nominal_v: 1500}
  B11: {nominal_v: 1500}
  B12: {nominal_v: 1500}
  B13: {nominal_v: 1500}
  B14: {nominal_v: 1500}

# The 20 branches of the IEEE 14-bus case. A relay sits at each end of each line:
# R<from><to> at bus <from> looking towards <to>, and R<to><from> at the other end.
lines:
  L12:   {from: B1,  to: B2,  length_km: 5}
  L15:   {from: B1,  to: B5,  length_km: 5}
  L23:   {from: B2,  to: B3,  length_km: 5}
  L24:   {from: B2,  to: B4,  length_km: 5}
  L25:   {from: B2,  to: B5,  length_km: 5}
  L34:   {from: B3,  to: B4,  length_km: 5}
  L45:   {from: B4,  to: B5,  length_km: 5}
  L47:   {from: B4,  to: B7,  length_km: 2}
  L49:   {from: B4,  to: B9,  length_km: 5}
  L56:   {from: B5,  to: B6,  length_km: 5}
  L611:  {from: B6,  to: B11, length_km: 2}
  L612:  {from: B6,  to: B12, length_km: 2}
  L613:  {from: B6,  to: B13, length_km: 2}
  L78:   {from: B7,  to: B8,  length_km: 2}
  L79:   {from: B7,  to: B9,  length_km: 2}
  L910:  {from: B9,  to: B10, length_km: 2}
  L914:  {from: B9,  to: B14, length_km: 2}
  L1011: {from: B10, to: B11, length_km: 2}
  L1213: {from: B12, to: B13, length_km: 2}
  L1314: {from: B13, to: B14, length_km: 2}

# B7 is the 380 V area's interface: the lines from the 750 V buses (L47, L79) land on a
# DC/DC stage at B7; L78 runs at 380 V.
dcdc_stages:
  DC7: {bus: B7, high_side_v: 1500, low_side_v: 380, rating_kw: 500, current_limit_pu: 2.0}

sources:
  S1: {bus: B1, kind: grid_vsc, role: slack, rating_kva: 1000, current_limit_pu: 2.0}
  S2: {bus: B2, kind: pv_boost, rating_kw: 300, current_limit_pu: 1.2}
  S3: {bus: B3, kind: pv_boost, rating_kw: 400, current_limit_pu: 1.2}
  S6: {bus: B6, kind: pv_boost, rating_kw: 500, current_limit_pu: 1.2}
  S8: {bus: B8, kind: generator_converter, rating_kva: 200, current_limit_pu: 2.0}

pv_array: {modules_per_string: 20, module_pmax_w: 200, module_vmpp_v: 29}

loads:
  LD2:  {bus: B2,  kw: 150}
  LD3:  {bus: B3,  kw: 150}
  LD4:  {bus: B4,  kw: 150}
  LD5:  {bus: B5,  kw: 150}
  LD9:  {bus: B9,  kw: 130}
  LD10: {bus: B10, kw: 130}
  LD11: {bus: B11, kw: 130}
  LD12: {bus: B12, kw: 110}
  LD13: {bus: B13, kw: 110}
  LD14: {bus: B14, kw: 110}

protection:
  coordination_ms:             # eq. (1): dt = t_TR + t_CBop + t_Arc + t_reset
    t_trip_relay: 4
    t_cb_operation: 15
    t_arc_extinction: 5
    t_relay_reset: 5
  setting_group_tolerance: 0.10  # conditions within 10% share a group
  neighbour_window_ms: 20.0      # how long rule 3 waits for neighbour pickups: the pickup
                                 # skew between relays plus the GOOSE transfer. Through
                                 # Table I's 3.2 mH/km the far end of a faulted line reaches
                                 # pickup up to ~8 ms after the near end in the model; on a
                                 # fast-rising grid 0.5-1 ms gives the paper's Table V times.
  pickup_margin: 0.5             # group pickup = margin x group lower bound (section II.A)
  dropoff_ratio: 0.95            # pickup hysteresis
  trip_seal_in_ms: 50            # a trip stays on the wire at least this long, or until the
                                 # relay sees its own breaker open (24 ms after the trip):
                                 # a current that drops on the very sample of the trip
                                 # cannot take the trip back before the breaker acts on it
  default_curve: standard inverse/IEC
  time_multiplier: 0.025

# How the emulated fleet keeps its protection outcome independent of the host's load
# (docs/pacing.md). The simulator sends sample n only once every relay has processed sample
# n - lead, where lead = max(1, max_lead_ms x samples/s / 1000). At 1000 samples/s that is
# 1, lockstep: each neighbour's GOOSE and each trip is seen at the same sample whatever the
# scheduler does. At 4800/s it is 4 samples (0.83 ms), which lets the relays batch frames
# (real-time factor 0.47 against 0.25 at lead 1 on this 2-vCPU VM). A relay takes a
# neighbour's status lead samples after the sample it was made on, and the grid counts a
# trip's clearing from lead - 1 samples after its sample (ied/relay/inbox.py), so their
# instants do not move with the load at any lead.
# status_wait_ms: how long a sample waits for a status a relay has sent and the grid has not
# heard yet. On a healthy network every status comes, but a busy host may run the kernel's
# delivery of it tens of milliseconds late; giving up after 5 ms (the old value) let a trip
# reach the grid a sample late beside busy loops now and then, and its breaker opened a
# sample later. `ied fleet --impair` waits the impairment's delay and jitter plus 20 ms
# instead: a status lost there is not coming, and the fleet goes on without it.
emulation:
  max_lead_ms: 1.0
  status_wait_ms: 200.0

# Addresses for the generated SCD (IEC 61850-8-1 / 9-2 multicast ranges).
communication:
  subnetwork: PROCESS_BUS
  goose:
    mac_base: "01-0C-CD-01-00-00"  # + index
    appid_base: 0x1000             # + index
    vlan_id: 0x00A
    vlan_priority: 4
    min_time_ms: 2
    max_time_ms: 1000
    conf_rev: 1
  grid_condition:
    ied: GRID
    mac: "01-0C-CD-01-01-00"
    appid: 0x0100
  sampled_values:
    mac_base: "01-0C-CD-04-00-00"  # + bus number
    appid_base: 0x4000             # + bus number
    vlan_id: 0x014
    vlan_priority: 4
    smp_rate: 1000                 # the rate the fleet, compose and the main job run: what
                                   # 40 relay processes hold on 2 cores. The SCD states it;
                                   # `--rate 4800` (the neighbourhood runs) is announced in
                                   # every ASDU's smpRate, which relays follow.
    conf_rev: 1

# How the grid model (ied/grid, docs/grid.md) represents what Table I leaves open.
# Capacitances are given as stored energy per rating (ms): C per pole half = S * H / V_half^2.
model:
  steps_per_second: 24000        # 41.7 us step, <= 50 us; 5 steps per 4800/s SV sample
  control_steps: 5               # converter control law every 5 steps (4.8 kHz, its own
                                 # sample time); the network is integrated at every step
  stray_capacitance_uf: 1.0      # every pole node to ground (busbar, fault point)
  leakage_resistance_ohm: 1.0e6  # every pole node to ground (insulation)
  min_fault_resistance_ohm: 0.001  # a "bolted" 0 ohm fault is modelled with this
  min_segment_km: 0.001          # a fault at 0 % / 100 % keeps 1 m of line to the breaker
  load_dc_link_energy_ms: 1.0    # input capacitor of each load's converter
  surge_clamp_pu: 1.6            # surge arrester level of every DC link (pole voltage)
  converters:                    # by source `kind`, plus `dcdc` for the DC/DC stage
    grid_vsc:                    # S1: PI on its DC link, current-limited; rides through
      control: voltage
      dc_link_energy_ms: 4.0
      bandwidth_hz: 50
      damping: 0.8
      uv_block_pu: null
    pv_boost:                    # MPP power, current-limited, blocks on DC undervoltage
      control: power
      dc_link_energy_ms: 2.0
      power_pu: 1.0              # irradiance: MPP power / rating
      uv_block_pu: 0.5
      uv_restore_pu: 0.8
      restart_ms: 100
      restart_ramp_ms: 100
      ov_curtail_pu: [1.10, 1.20]
    generator_converter:         # S8: dispatched power, current-limited, blocks likewise
      control: power
      dc_link_energy_ms: 4.0
      power_pu: 1.0
      uv_block_pu: 0.5
      uv_restore_pu: 0.8
      restart_ms: 100
      restart_ramp_ms: 100
      ov_curtail_pu: [1.10, 1.20]
    dcdc:                        # holds its low side; the high side carries the same power
      control: voltage
      dc_link_energy_ms: 2.0
      bandwidth_hz: 50
      damping: 0.8
      uv_block_pu: 0.5
      uv_restore_pu: 0.8
      restart_ms: 100
      restart_ramp_ms: 100
