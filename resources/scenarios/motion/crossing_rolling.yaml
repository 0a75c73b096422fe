# Fig. 7-15's case: own ship rolling 10 deg with an 8 s period and pitching 5 deg with 12 s
# while a ferry crosses at 1.5 km. Compare with crossing_still.yaml (the same scene, no roll
# or pitch): attitude from the sea-sky line should keep the track as good (issue 5's goal:
# position RMSE within 1.3x).
duration_s: 60
fps: 10
seed: 501
rig: {baseline_m: 8.14, height_m: 20, camera: {width_px: 720, height_px: 480, hfov_deg: 43},
      vibration_deg: 0.005, timestamp_jitter_ms: 2}
own_ship: {speed_kn: 12, roll: {amplitude_deg: 10, period_s: 8}, pitch: {amplitude_deg: 5, period_s: 12}}
environment: {sun: {elevation_deg: 30, azimuth_deg: 60}, sea_state: 4, glitter: 0.4,
              haze_visibility_km: 20, clouds: 0.4}
targets:
  - {name: crossing ferry, type: ferry, length_m: 120, start: {x_m: -500, z_m: 1500}, course_deg: 95, speed_kn: 14}
