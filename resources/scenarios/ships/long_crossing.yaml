# Long ships crossing, each in its own sector of the view: a 400 m VLCC at 2.9-2.6 km bound
# from port to starboard on the starboard bow, a 250 m container ship at 1.95-1.65 km bound
# from starboard to port on the port bow, and between them a 150 m cargo ship at 2.25-2.1 km
# (issue 20's split ship) crossing slowly to port. Roll 3 deg.
duration_s: 60
fps: 10
seed: 201
rig: {baseline_m: 8.14, height_m: 20, camera: {width_px: 720, height_px: 480, hfov_deg: 43},
      vibration_deg: 0.005, timestamp_jitter_ms: 2}
own_ship: {speed_kn: 12, roll: {amplitude_deg: 3, period_s: 9}, pitch: {amplitude_deg: 0.5, period_s: 12}}
environment: {sun: {elevation_deg: 30, azimuth_deg: 50}, sea_state: 3, glitter: 0.4,
              haze_visibility_km: 15, clouds: 0.3}
targets:
  - {name: vlcc, type: tanker, length_m: 400, start: {x_m: 400, z_m: 2900}, course_deg: 95, speed_kn: 10}
  - {name: container ship, type: cargo, length_m: 250, start: {x_m: -200, z_m: 1950}, course_deg: 280, speed_kn: 8}
  - {name: cargo 150, type: cargo, length_m: 150, start: {x_m: 60, z_m: 2250}, course_deg: 300, speed_kn: 8}
