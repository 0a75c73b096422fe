# A modern long-baseline rig lying still in harbour, for simulated calibration sessions
# (`lookout sim-calibration`, issue 7): 1920x1080 cameras with a 20° field of view, 20 m
# apart, 20 m above the sea, each turned 0.3° (s.d.) off its nominal mounting, with a small
# lens distortion in OpenCV's model (about 2 px at the image's corners). Hull markers on the
# forecastle and foremast, placed and sized for the narrower view (both cameras see them).
# The sun stands behind the ship so that boards facing the cameras are lit.
seed: 702
rig:
  baseline_m: 20
  height_m: 20
  camera: {width_px: 1920, height_px: 1080, hfov_deg: 20, blur_px: 0.8,
           k1: -0.05, k2: 0.1, p1: 0.0002, p2: -0.0001}
  misalignment_deg: 0.3
  hull_markers:
    - {name: bow_port, position_ship_m: [-6, 12, 130], size_m: 1.2}
    - {name: foremast_port, position_ship_m: [-2, 14, 120], size_m: 1.0}
    - {name: foremast_starboard, position_ship_m: [2, 14, 120], size_m: 1.0}
    - {name: bow_starboard, position_ship_m: [6, 12, 130], size_m: 1.2}
own_ship: {speed_kn: 0}
environment: {sun: {elevation_deg: 35, azimuth_deg: 160}, sea_state: 2, glitter: 0.2,
              haze_visibility_km: 20, clouds: 0.3}
