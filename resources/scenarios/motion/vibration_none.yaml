# vibration_hull.yaml without camera vibration: the reference for its range error.
duration_s: 40
fps: 10
seed: 502
rig:
  baseline_m: 8.14
  height_m: 20
  camera: {width_px: 720, height_px: 480, hfov_deg: 43}
  vibration_deg: 0
  timestamp_jitter_ms: 2
  hull_markers:
    - {name: bow_port, position_ship_m: [-12, 8, 60], size_m: 2.0}
    - {name: foremast_port, position_ship_m: [-4, 10, 55], size_m: 1.8}
    - {name: foremast_starboard, position_ship_m: [4, 10, 55], size_m: 1.8}
    - {name: bow_starboard, position_ship_m: [12, 8, 60], size_m: 2.0}
own_ship: {speed_kn: 12}
environment: {sun: {elevation_deg: 30, azimuth_deg: 40}, sea_state: 3, glitter: 0.4,
              haze_visibility_km: 20, clouds: 0.4}
targets:
  - {name: cargo 2 km ahead, type: cargo, length_m: 160, start: {x_m: 300, z_m: 2000}, course_deg: 10, speed_kn: 12}
