# Hull markers (ch. 7.2.2): four checker boards on the forecastle and the foremast, 10-12 deg
# below the sea-sky line (clear of the rows searched for targets), spread across both views.
# Each camera's rotation to the ship is re-estimated from them every frame, so the strong
# per-frame vibration here (0.05 deg s.d. per angle) can be taken out (HullPointTracker).
duration_s: 10
fps: 10
seed: 11
rig:
  baseline_m: 8.14
  height_m: 20
  camera: {width_px: 720, height_px: 480, hfov_deg: 43}
  misalignment_deg: 0.3
  vibration_deg: 0.05
  timestamp_jitter_ms: 2
  hull_markers:
    - {name: bow_port, position_ship_m: [-12, 8, 60], size_m: 2.0}
    - {name: foremast_port, position_ship_m: [-4, 10, 55], size_m: 1.8}
    - {name: foremast_starboard, position_ship_m: [4, 10, 55], size_m: 1.8}
    - {name: bow_starboard, position_ship_m: [12, 8, 60], size_m: 2.0}
own_ship: {speed_kn: 12, roll: {amplitude_deg: 2, period_s: 8}, pitch: {amplitude_deg: 0.5, period_s: 12}}
environment: {sun: {elevation_deg: 25, azimuth_deg: 15}, sea_state: 3, glitter: 0.5,
              haze_visibility_km: 20, clouds: 0.35}
targets:
  - {name: ferry, type: ferry, length_m: 120, start: {x_m: -450, z_m: 1500}, course_deg: 90, speed_kn: 14}
  - {name: container ship, type: cargo, length_m: 180, start: {x_m: 700, z_m: 2800}, course_deg: 250, speed_kn: 16}
