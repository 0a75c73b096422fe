# Crossing, own ship gives way (COLREGs rule 15; dissertation Fig. 6-1): a container ship on our
# starboard bow, bound from starboard to port; its bearing stays nearly steady (17.9 to 15.5
# deg), a collision course (true CPA about 20 m in 4.5 min): we must keep out of its way.
duration_s: 90
fps: 10
seed: 101
rig: {baseline_m: 8.14, height_m: 20, camera: {width_px: 720, height_px: 480, hfov_deg: 43},
      vibration_deg: 0.005, timestamp_jitter_ms: 2}
own_ship: {speed_kn: 14, roll: {amplitude_deg: 1, period_s: 8}, pitch: {amplitude_deg: 0.3, period_s: 12}}
environment: {sun: {elevation_deg: 30, azimuth_deg: -60}, sea_state: 3, glitter: 0.3,
              haze_visibility_km: 20, clouds: 0.3}
targets:
  - {name: crossing cargo, type: cargo, length_m: 160, start: {x_m: 800, z_m: 2700}, course_deg: 225, speed_kn: 8}
