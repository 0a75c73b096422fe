# Overtaking in sun glitter (sun 12 deg up, fine on the bow; glitter 0.9, sea state 4): we
# overtake a 350 m container ship to starboard at 1.1-1.25 km; a 150 m ferry overtakes us to
# port at 0.95-1.2 km; a 250 m tanker steams ahead of us at 2.6 km on our course, slower.
duration_s: 60
fps: 10
seed: 203
rig: {baseline_m: 8.14, height_m: 20, camera: {width_px: 720, height_px: 480, hfov_deg: 43},
      vibration_deg: 0.005, timestamp_jitter_ms: 2}
own_ship: {speed_kn: 14, roll: {amplitude_deg: 2, period_s: 8}, pitch: {amplitude_deg: 0.4, period_s: 12}}
environment: {sun: {elevation_deg: 12, azimuth_deg: 8}, sea_state: 4, glitter: 0.9,
              haze_visibility_km: 20, clouds: 0.2}
targets:
  - {name: container ship, type: cargo, length_m: 350, start: {x_m: 330, z_m: 1250}, course_deg: 0, speed_kn: 8}
  - {name: fast ferry, type: ferry, length_m: 150, start: {x_m: -290, z_m: 900}, course_deg: 359, speed_kn: 22}
  - {name: tanker ahead, type: tanker, length_m: 250, start: {x_m: -120, z_m: 2600}, course_deg: 2, speed_kn: 10}
