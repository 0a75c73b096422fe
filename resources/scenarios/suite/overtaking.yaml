# Overtaking (COLREGs rule 13), both ways: we overtake a slow tanker on our starboard bow, and
# a fast ferry overtakes us on the port side, pulling ahead from the edge of the view.
duration_s: 90
fps: 10
seed: 103
rig: {baseline_m: 8.14, height_m: 20, camera: {width_px: 720, height_px: 480, hfov_deg: 43},
      vibration_deg: 0.005, timestamp_jitter_ms: 2}
own_ship: {speed_kn: 14, roll: {amplitude_deg: 1, period_s: 8}, pitch: {amplitude_deg: 0.3, period_s: 12}}
environment: {sun: {elevation_deg: 40, azimuth_deg: 150}, sea_state: 3, glitter: 0.3,
              haze_visibility_km: 20, clouds: 0.3}
targets:
  - {name: slow tanker, type: tanker, length_m: 180, start: {x_m: 250, z_m: 1500}, course_deg: 2, speed_kn: 8}
  - {name: fast ferry, type: ferry, length_m: 110, start: {x_m: -420, z_m: 1250}, course_deg: 358, speed_kn: 24}
