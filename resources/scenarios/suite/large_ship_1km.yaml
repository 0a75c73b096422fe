# A 300 m tanker broadside at about 1 km (16 deg of the view): one ship, many clusters; bow and
# stern edges of opposite polarity must still make one target (ch. 6.4). Own ship slow.
duration_s: 90
fps: 10
seed: 106
rig: {baseline_m: 8.14, height_m: 20, camera: {width_px: 720, height_px: 480, hfov_deg: 43},
      vibration_deg: 0.005, timestamp_jitter_ms: 2}
own_ship: {speed_kn: 4, roll: {amplitude_deg: 1, period_s: 8}, pitch: {amplitude_deg: 0.3, period_s: 12}}
environment: {sun: {elevation_deg: 30, azimuth_deg: 150}, sea_state: 3, glitter: 0.3,
              haze_visibility_km: 20, clouds: 0.3}
targets:
  - {name: vlcc, type: tanker, length_m: 300, start: {x_m: 150, z_m: 1150}, course_deg: 270, speed_kn: 6}
