coroute: 1
mission: {name: rarp-S1, family: rarp, seed: 1}
frame: planar
uav: {speed_mps: 2.0, battery_j: 30000.0, power_w: 300.0, wait_power_w: 300.0, safety_factor: 0.9}
ugv: {speed_mps: 1.0}
recharge: {fixed_s: 30.0, rate_w: .inf}
rnp_targets: false
depot: R8
agents:
  uav: {node: R8, state: docked}
  ugv: {node: R8}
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
  - {id: A0, type: aoi, x: 26.7, y: 55.9}
  - {id: A1, type: aoi, x: 110.9, y: 18.8}
  - {id: A2, type: aoi, x: 8.0, y: 60.9}
  - {id: A3, type: aoi, x: 140.9, y: 115.3}
  - {id: A4, type: aoi, x: 84.5, y: 52.5}
  - {id: A5, type: aoi, x: 104.4, y: 7.7}
  - {id: A6, type: aoi, x: 62.2, y: 105.4}
  - {id: A7, type: aoi, x: 92.8, y: 60.6}
  - {id: A8, type: aoi, x: 99.4, y: -45.2}
  - {id: A9, type: aoi, x: -57.5, y: 70.3}
roads:
  - [R0, R1]
  - [R1, R2]
  - [R2, R3]
  - [R3, R4]
  - [R2, R5]
  - [R5, R6]
  - [R2, N7]
  - [N7, R8]
