# Class B AIS (issue 18): pleasure craft whose AIS reports every 30 s (ITU-R M.1371 class B
# "SO" at under 14 kn: type 18 positions, type 24 parts A and B for name and dimensions), so
# between reports their AIS positions are dead-reckoned for up to half a minute. A motor yacht
# crossing at 750-900 m and a motor cruiser ahead at 0.9-1.2 km carry class B; a fishing boat
# without AIS 150 m beyond the motor yacht is on the same bearing about 37 s in, where a loose
# gate would give it the yacht's AIS. A class A ferry farther out keeps the usual 10 s. Each camera target must be
# associated with its own station and never with another (tests/core/eval/ais_goals_test.cc).
duration_s: 50
fps: 10
seed: 1819
utc_start: 2024-07-20T14:30:00Z
rig: {baseline_m: 8.14, height_m: 20, camera: {width_px: 720, height_px: 480, hfov_deg: 43},
      vibration_deg: 0.005, timestamp_jitter_ms: 2}
own_ship:
  speed_kn: 8
  lat_deg: 54.52
  lon_deg: 10.28
  heading_deg: 300
  roll: {amplitude_deg: 1.0, period_s: 8}
  pitch: {amplitude_deg: 0.3, period_s: 11}
environment: {sun: {elevation_deg: 40, azimuth_deg: 30}, sea_state: 2, glitter: 0.2,
              haze_visibility_km: 25, clouds: 0.2}
targets:
  - {name: motor yacht, type: speedboat, length_m: 18, start: {x_m: -260, z_m: 900},
     course_deg: 80, speed_kn: 9,
     ais: {mmsi: 211700123, name: SEESCHWALBE, callsign: DJSS7, class: B, interval_s: 30}}
  - {name: motor cruiser, type: speedboat, length_m: 14, start: {x_m: 120, z_m: 1200},
     course_deg: 200, speed_kn: 5,
     ais: {mmsi: 219300456, name: HAVFRUE, callsign: OZHF4, class: B, interval_s: 30}}
  - {name: fishing boat, type: fishing, length_m: 16, start: {x_m: -60, z_m: 1050},
     course_deg: 300, speed_kn: 3}
  - {name: ferry, type: ferry, length_m: 120, start: {x_m: 700, z_m: 2100}, course_deg: 250,
     speed_kn: 14, ais: {mmsi: 211555077, name: FEHMARN LINK, callsign: DFLK2}}
