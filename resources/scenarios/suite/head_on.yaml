# Head-on (COLREGs rule 14): a cargo ship on a nearly reciprocal course, slightly to port,
# closing at 28 kn from 2.9 km to 1.6 km; both should alter to starboard.
duration_s: 90
fps: 10
seed: 102
rig: {baseline_m: 8.14, height_m: 20, camera: {width_px: 720, height_px: 480, hfov_deg: 43},
      vibration_deg: 0.005, timestamp_jitter_ms: 2}
own_ship: {speed_kn: 12, roll: {amplitude_deg: 1, period_s: 8}, pitch: {amplitude_deg: 0.3, period_s: 12}}
environment: {sun: {elevation_deg: 35, azimuth_deg: 120}, sea_state: 3, glitter: 0.3,
              haze_visibility_km: 20, clouds: 0.4}
targets:
  - {name: oncoming cargo, type: cargo, length_m: 150, start: {x_m: -120, z_m: 2900}, course_deg: 178, speed_kn: 16}
