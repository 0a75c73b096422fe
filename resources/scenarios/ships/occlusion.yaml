# Occlusion: a 160 m cargo ship at 2.6 km passes behind a 200 m ro-ro passenger ferry (40 m
# high) crossing the other way at 1.1 km and is hidden for about 8 s; a fishing boat ahead.
duration_s: 60
fps: 10
seed: 204
rig: {baseline_m: 8.14, height_m: 20, camera: {width_px: 720, height_px: 480, hfov_deg: 43},
      vibration_deg: 0.005, timestamp_jitter_ms: 2}
own_ship: {speed_kn: 10, roll: {amplitude_deg: 1.5, period_s: 8}, pitch: {amplitude_deg: 0.4, period_s: 12}}
environment: {sun: {elevation_deg: 35, azimuth_deg: 120}, sea_state: 3, glitter: 0.4,
              haze_visibility_km: 15, clouds: 0.3}
targets:
  - {name: ro-pax ferry, type: ferry, length_m: 200, height_m: 40, start: {x_m: -170, z_m: 1200}, course_deg: 90, speed_kn: 12}
  - {name: far cargo, type: cargo, length_m: 180, start: {x_m: 240, z_m: 2700}, course_deg: 270, speed_kn: 10}
  - {name: fishing boat, type: fishing, length_m: 25, start: {x_m: 200, z_m: 900}, course_deg: 330, speed_kn: 6}
