# Heavy own-ship motion: roll 10 deg with an 8 s period, pitch 2 deg with 12 s; the sea-sky
# line swings through the image. lookout process measures the attitude from it (--attitude auto).
duration_s: 90
fps: 10
seed: 108
rig: {baseline_m: 8.14, height_m: 20, camera: {width_px: 720, height_px: 480, hfov_deg: 43},
      vibration_deg: 0.005, timestamp_jitter_ms: 2}
own_ship: {speed_kn: 12, roll: {amplitude_deg: 10, period_s: 8}, pitch: {amplitude_deg: 2, period_s: 12}}
environment: {sun: {elevation_deg: 30, azimuth_deg: 60}, sea_state: 5, glitter: 0.4,
              haze_visibility_km: 20, clouds: 0.4}
targets:
  - {name: crossing ferry, type: ferry, length_m: 120, start: {x_m: -500, z_m: 1700}, course_deg: 95, speed_kn: 14}
  - {name: cargo ahead, type: cargo, length_m: 170, start: {x_m: 350, z_m: 2600}, course_deg: 190, speed_kn: 12}
