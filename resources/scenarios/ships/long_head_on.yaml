# Long ships head-on in haze (visibility 6 km): a 300 m tanker on a nearly reciprocal course
# fine on the starboard bow, its length along the line of sight; a 200 m cargo ship head-on on
# the port bow; a 100 m cargo ship coming in over the 3 km scoring limit after half a minute.
duration_s: 60
fps: 10
seed: 202
rig: {baseline_m: 8.14, height_m: 20, camera: {width_px: 720, height_px: 480, hfov_deg: 43},
      vibration_deg: 0.005, timestamp_jitter_ms: 2}
own_ship: {speed_kn: 14, roll: {amplitude_deg: 1.5, period_s: 8}, pitch: {amplitude_deg: 0.4, period_s: 12}}
environment: {sun: {elevation_deg: 25, azimuth_deg: -70}, sea_state: 3, glitter: 0.3,
              haze_visibility_km: 6, clouds: 0.6}
targets:
  - {name: tanker, type: tanker, length_m: 300, start: {x_m: 300, z_m: 2950}, course_deg: 183, speed_kn: 14}
  - {name: cargo to port, type: cargo, length_m: 200, start: {x_m: -480, z_m: 2400}, course_deg: 176, speed_kn: 13}
  - {name: late cargo, type: cargo, length_m: 100, start: {x_m: -60, z_m: 3400}, course_deg: 181, speed_kn: 12}
