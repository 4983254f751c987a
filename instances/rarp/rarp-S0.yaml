coroute: 1
mission: {name: rarp-S0, family: rarp, seed: 0}
frame: planar
uav: {speed_mps: 2.0, battery_j: 30000.0, power_w: 300.0, wait_power_w: 300.0, safety_factor: 0.9}
ugv: {speed_mps: 1.0}
recharge: {fixed_s: 30.0, rate_w: .inf}
rnp_targets: false
depot: R3
agents:
  uav: {node: R3, state: docked}
  ugv: {node: R3}
nodes:
  - {id: R0, type: rnp, x: 10.0, y: 75.0}
  - {id: R1, type: rnp, x: 40.0, y: 75.0}
  - {id: R2, type: rnp, x: 70.0, y: 75.0}
  - {id: R3, type: rnp, x: 100.0, y: 75.0}
  - {id: R4, type: rnp, x: 130.0, y: 75.0}
  - {id: R5, type: rnp, x: 70.0, y: 105.0}
  - {id: R6, type: rnp, x: 70.0, y: 135.0}
  - {id: N7, type: road, x: 70.0, y: 45.0}
  - {id: R8, type: rnp, x: 70.0, y: 15.0}
  - {id: A0, type: aoi, x: 57.3, y: 124.1}
  - {id: A1, type: aoi, x: 125.6, y: 146.4}
  - {id: A2, type: aoi, x: 11.6, y: 47.6}
  - {id: A3, type: aoi, x: 137.9, y: 101.4}
  - {id: A4, type: aoi, x: 42.9, y: 58.4}
  - {id: A5, type: aoi, x: 34.5, y: 25.0}
  - {id: A6, type: aoi, x: 23.0, y: 146.1}
  - {id: A7, type: aoi, x: 63.6, y: 9.5}
  - {id: A8, type: aoi, x: -47.7, y: 43.7}
  - {id: A9, type: aoi, x: 4.2, y: 7.7}
roads:
  - [R0, R1]
  - [R1, R2]
  - [R2, R3]
  - [R3, R4]
  - [R2, R5]
  - [R5, R6]
  - [R2, N7]
  - [N7, R8]
