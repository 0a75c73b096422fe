# A small fast boat: an 11 m speedboat at 30 kn crosses our bow at a shallow angle from port,
# pulling away from 0.6 to 1.5 km. Few pixels, fast bearing change.
duration_s: 90
fps: 10
seed: 105
rig: {baseline_m: 8.14, height_m: 20, camera: {width_px: 720, height_px: 480, hfov_deg: 43},
      vibration_deg: 0.005, timestamp_jitter_ms: 2}
own_ship: {speed_kn: 12, roll: {amplitude_deg: 1, period_s: 8}, pitch: {amplitude_deg: 0.3, period_s: 12}}
environment: {sun: {elevation_deg: 35, azimuth_deg: -120}, sea_state: 2, glitter: 0.3,
              haze_visibility_km: 20, clouds: 0.3}
targets:
  - {name: speedboat, type: speedboat, length_m: 11, start: {x_m: -200, z_m: 600}, course_deg: 18, speed_kn: 30}
