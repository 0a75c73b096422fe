# Two AIS ships 200 m apart on near bearings (issue 18's AIS association figure): a ferry at
# 1.4 km and a cargo ship 200 m beyond it, 2 deg further to starboard, both coming towards us
# on parallel courses, the ferry at 8 kn and the cargo ship at 6 kn, so they stay close in range
# and bearing for the whole run (200 to 230 m apart; bow on, each spans about a degree of the
# picture: the tracker sees two ships; broadside they would overlap and merge into one target,
# and at one speed the tracker merges them as "moving as one" after some 20 s); a fishing boat
# without AIS between us and them. Own ship at 10 kn, a gentle turn in the middle. Each
# camera target must be associated with its own ship's AIS and never with the other's
# (tests/core/eval/ais_goals_test.cc).
duration_s: 30
fps: 10
seed: 1818
utc_start: 2024-09-12T10:00:00Z
rig: {baseline_m: 8.14, height_m: 20, camera: {width_px: 720, height_px: 480, hfov_deg: 43},
      vibration_deg: 0.005, timestamp_jitter_ms: 2}
own_ship:
  speed_kn: 10
  lat_deg: 54.45
  lon_deg: 10.35
  heading_deg: 20
  roll: {amplitude_deg: 1.5, period_s: 8}
  pitch: {amplitude_deg: 0.4, period_s: 12}
  manoeuvres:
    - {start_s: 12, end_s: 17, turn_rate_deg_s: 1}
environment: {sun: {elevation_deg: 30, azimuth_deg: -40}, sea_state: 3, glitter: 0.3,
              haze_visibility_km: 20, clouds: 0.3}
targets:
  - {name: ferry, type: ferry, length_m: 110, start: {x_m: 240, z_m: 1380}, course_deg: 185,
     speed_kn: 8, ais: {mmsi: 211555010, name: KIELER FOERDE, callsign: DKFA2, interval_s: 6}}
  - {name: cargo, type: cargo, length_m: 160, start: {x_m: 330, z_m: 1570}, course_deg: 185,
     speed_kn: 6, ais: {mmsi: 636019876, name: BALTIC TRADER, callsign: D5XY9, interval_s: 6}}
  - {name: fishing boat, type: fishing, length_m: 20, start: {x_m: -120, z_m: 650}, course_deg: 150,
     speed_kn: 6}
