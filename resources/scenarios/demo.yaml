# Bundled demo: a 30 s watch on the dissertation's rig (720x480, 43 deg, 8.14 m baseline).
# A ferry crosses from port to starboard, a container ship comes the other way, a fishing
# boat heads towards us; gentle roll and some sun glitter ahead. Own ship steams north-east
# out of Kiel Bight; the ferry and the container ship send AIS, the fishing boat and the buoy
# do not (the small craft AIS misses is what the cameras are for); a tanker on the starboard
# beam, outside the cameras' view, is known by its AIS alone: she converges to pass 0.17 NM off
# in about 3 min, so her AIS raises a CPA alarm the cameras could not.
duration_s: 30
fps: 10
seed: 7
rig: {baseline_m: 8.14, height_m: 20, camera: {width_px: 720, height_px: 480, hfov_deg: 43},
      vibration_deg: 0.005, timestamp_jitter_ms: 2}
own_ship: {speed_kn: 12, lat_deg: 54.52, lon_deg: 10.42, heading_deg: 40,
           roll: {amplitude_deg: 2, period_s: 8}, pitch: {amplitude_deg: 0.5, period_s: 12}}
environment: {sun: {elevation_deg: 25, azimuth_deg: 15}, sea_state: 3, glitter: 0.5,
              haze_visibility_km: 20, clouds: 0.35}
targets:
  - {name: ferry, type: ferry, length_m: 120, start: {x_m: -450, z_m: 1500}, course_deg: 90, speed_kn: 14,
     ais: {mmsi: 211876540, name: BALTIC STAR, callsign: DBST3}}
  - {name: container ship, type: cargo, length_m: 180, start: {x_m: 700, z_m: 2800}, course_deg: 250, speed_kn: 16,
     ais: {mmsi: 636012345, name: NORDIC TRADER, callsign: D5AB7}}
  - {name: fishing boat, type: fishing, length_m: 22, start: {x_m: 150, z_m: 600}, course_deg: 200, speed_kn: 7}
  - {name: buoy, type: buoy, length_m: 2, start: {x_m: -60, z_m: 500}}
  - {name: tanker to starboard, type: tanker, length_m: 150, start: {x_m: 1300, z_m: 200}, course_deg: 300, speed_kn: 14,
     ais: {mmsi: 219004567, name: SKAGEN SPIRIT, callsign: OZSK2}}
