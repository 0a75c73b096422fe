# crossing_rolling.yaml without own-ship roll and pitch: the reference for its track.
duration_s: 60
fps: 10
seed: 501
rig: {baseline_m: 8.14, height_m: 20, camera: {width_px: 720, height_px: 480, hfov_deg: 43},
      vibration_deg: 0.005, timestamp_jitter_ms: 2}
own_ship: {speed_kn: 12}
environment: {sun: {elevation_deg: 30, azimuth_deg: 60}, sea_state: 4, glitter: 0.4,
              haze_visibility_km: 20, clouds: 0.4}
targets:
  - {name: crossing ferry, type: ferry, length_m: 120, start: {x_m: -500, z_m: 1500}, course_deg: 95, speed_kn: 14}
