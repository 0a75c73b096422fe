# Dense traffic, 25 targets at 0.5-3.3 km: ships crossing each other's bearing at different
# ranges; a 200 m container ship overtaking a 140 m cargo ship 0.1 NM (185 m) beyond it at
# 1.9-2.1 km, the two on one bearing throughout; ships coming in over and going out past the
# 3 km scoring limit; fishing boats, a speedboat and two buoys. Roll 2.5 deg, glitter 0.6,
# haze (visibility 10 km).
duration_s: 60
fps: 10
seed: 205
rig: {baseline_m: 8.14, height_m: 20, camera: {width_px: 720, height_px: 480, hfov_deg: 43},
      vibration_deg: 0.005, timestamp_jitter_ms: 2}
own_ship: {speed_kn: 12, roll: {amplitude_deg: 2.5, period_s: 8}, pitch: {amplitude_deg: 0.5, period_s: 12}}
environment: {sun: {elevation_deg: 20, azimuth_deg: 30}, sea_state: 3, glitter: 0.6,
              haze_visibility_km: 10, clouds: 0.4}
targets:
  - {name: overtaken cargo, type: cargo, length_m: 140, start: {x_m: -205, z_m: 2084}, course_deg: 90, speed_kn: 9}
  - {name: overtaking box, type: cargo, length_m: 200, start: {x_m: -298, z_m: 2269}, course_deg: 90, speed_kn: 15}
  - {name: near ferry, type: ferry, length_m: 110, start: {x_m: 272, z_m: 1181}, course_deg: 270, speed_kn: 12}
  - {name: far tanker, type: tanker, length_m: 280, start: {x_m: -504, z_m: 2863}, course_deg: 90, speed_kn: 10}
  - {name: mid cargo, type: cargo, length_m: 180, start: {x_m: 669, z_m: 2383}, course_deg: 250, speed_kn: 11}
  - {name: coaster, type: cargo, length_m: 90, start: {x_m: -510, z_m: 1669}, course_deg: 100, speed_kn: 10}
  - {name: ro-ro, type: ferry, length_m: 170, start: {x_m: 427, z_m: 1835}, course_deg: 280, speed_kn: 13}
  - {name: slow tanker, type: tanker, length_m: 230, start: {x_m: 781, z_m: 2331}, course_deg: 0, speed_kn: 8}
  - {name: head-on cargo, type: cargo, length_m: 150, start: {x_m: -621, z_m: 2895}, course_deg: 180, speed_kn: 12}
  - {name: bulk carrier, type: tanker, length_m: 260, start: {x_m: 608, z_m: 2251}, course_deg: 190, speed_kn: 10}
  - {name: fishing 1, type: fishing, length_m: 22, start: {x_m: -193, z_m: 923}, course_deg: 40, speed_kn: 4}
  - {name: fishing 2, type: fishing, length_m: 28, start: {x_m: -216, z_m: 1313}, course_deg: 300, speed_kn: 5}
  - {name: fishing 3, type: fishing, length_m: 25, start: {x_m: 41, z_m: 1123}, course_deg: 150, speed_kn: 3}
  - {name: fishing 4, type: fishing, length_m: 30, start: {x_m: 409, z_m: 1508}, course_deg: 220, speed_kn: 6}
  - {name: speedboat, type: speedboat, length_m: 12, start: {x_m: -266, z_m: 946}, course_deg: 60, speed_kn: 18}
  - {name: buoy 1, type: buoy, length_m: 4, start: {x_m: -176, z_m: 863}}
  - {name: buoy 2, type: buoy, length_m: 4, start: {x_m: 295, z_m: 1245}}
  - {name: inbound far, type: cargo, length_m: 160, start: {x_m: 373, z_m: 3297}, course_deg: 185, speed_kn: 10}
  - {name: outbound far, type: ferry, length_m: 140, start: {x_m: -892, z_m: 2720}, course_deg: 5, speed_kn: 22}
  - {name: limit crosser, type: tanker, length_m: 200, start: {x_m: -650, z_m: 3114}, course_deg: 95, speed_kn: 12}
  - {name: ferry 2, type: ferry, length_m: 130, start: {x_m: 84, z_m: 1339}, course_deg: 60, speed_kn: 10}
  - {name: cargo 6, type: cargo, length_m: 120, start: {x_m: 965, z_m: 2913}, course_deg: 270, speed_kn: 9}
  - {name: tanker 3, type: tanker, length_m: 180, start: {x_m: -449, z_m: 2174}, course_deg: 170, speed_kn: 9}
  - {name: container 3, type: cargo, length_m: 300, start: {x_m: 159, z_m: 2666}, course_deg: 275, speed_kn: 14}
  - {name: tug, type: fishing, length_m: 30, start: {x_m: 540, z_m: 1822}, course_deg: 200, speed_kn: 8}
