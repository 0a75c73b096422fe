# Five ships at once, at 0.9 to 3 km, on different courses: clustering must keep them apart
# and give each its own number.
duration_s: 90
fps: 10
seed: 104
rig: {baseline_m: 8.14, height_m: 20, camera: {width_px: 720, height_px: 480, hfov_deg: 43},
      vibration_deg: 0.005, timestamp_jitter_ms: 2}
own_ship: {speed_kn: 12, roll: {amplitude_deg: 1.5, period_s: 8}, pitch: {amplitude_deg: 0.4, period_s: 12}}
environment: {sun: {elevation_deg: 30, azimuth_deg: 40}, sea_state: 3, glitter: 0.4,
              haze_visibility_km: 20, clouds: 0.35}
targets:
  - {name: crossing cargo, type: cargo, length_m: 180, start: {x_m: -750, z_m: 2500}, course_deg: 80, speed_kn: 14}
  - {name: tanker, type: tanker, length_m: 240, start: {x_m: 800, z_m: 2800}, course_deg: 200, speed_kn: 12}
  - {name: ferry, type: ferry, length_m: 120, start: {x_m: -450, z_m: 1600}, course_deg: 105, speed_kn: 11}
  - {name: fishing boat, type: fishing, length_m: 25, start: {x_m: 300, z_m: 1000}, course_deg: 300, speed_kn: 5}
  - {name: cargo ahead, type: cargo, length_m: 130, start: {x_m: 80, z_m: 2000}, course_deg: 5, speed_kn: 10}
