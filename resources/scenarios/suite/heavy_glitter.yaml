# Heavy sun glitter: the sun 8 deg above the sea straight ahead, glitter 1.0 on a sea state 4;
# three ships, one inside the glitter path. False tracks on glitter are what this measures.
duration_s: 90
fps: 10
seed: 107
rig: {baseline_m: 8.14, height_m: 20, camera: {width_px: 720, height_px: 480, hfov_deg: 43},
      vibration_deg: 0.005, timestamp_jitter_ms: 2}
own_ship: {speed_kn: 12, roll: {amplitude_deg: 1, period_s: 8}, pitch: {amplitude_deg: 0.3, period_s: 12}}
environment: {sun: {elevation_deg: 8, azimuth_deg: 3}, sea_state: 4, glitter: 1.0,
              haze_visibility_km: 15, clouds: 0.2}
targets:
  - {name: cargo in glitter, type: cargo, length_m: 150, start: {x_m: 250, z_m: 2700}, course_deg: 200, speed_kn: 8}
  - {name: ferry to port, type: ferry, length_m: 110, start: {x_m: -550, z_m: 1900}, course_deg: 120, speed_kn: 12}
  - {name: fishing to starboard, type: fishing, length_m: 24, start: {x_m: 400, z_m: 1350}, course_deg: 250, speed_kn: 6}
