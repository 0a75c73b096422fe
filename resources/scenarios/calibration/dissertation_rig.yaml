# The dissertation's rig lying still in harbour, for simulated calibration sessions
# (`lookout sim-calibration`, issue 7): 720x480 cameras with a 43° field of view, 8.14 m apart,
# 20 m above the sea, each turned 0.3° (s.d.) off its nominal mounting, with the dissertation's
# corrective radial lens model (Eq. 2-31 to 2-36): k1 = -0.08, k2 = 0.02 put the image's edges
# about 4 px (middle of the long side) to 7 px (corners) away from a pinhole camera's.
# Four hull markers on the forecastle and foremast as in motion/vibration_hull.yaml. The sun
# stands behind the ship so that boards facing the cameras are lit.
seed: 701
rig:
  baseline_m: 8.14
  height_m: 20
  camera: {width_px: 720, height_px: 480, hfov_deg: 43, blur_px: 0.7,
           distortion_model: radial_corrective, k1: -0.08, k2: 0.02}
  misalignment_deg: 0.3
  hull_markers:
    - {name: bow_port, position_ship_m: [-12, 8, 60], size_m: 2.0}
    - {name: foremast_port, position_ship_m: [-4, 10, 55], size_m: 1.8}
    - {name: foremast_starboard, position_ship_m: [4, 10, 55], size_m: 1.8}
    - {name: bow_starboard, position_ship_m: [12, 8, 60], size_m: 2.0}
own_ship: {speed_kn: 0}
environment: {sun: {elevation_deg: 35, azimuth_deg: 160}, sea_state: 2, glitter: 0.2,
              haze_visibility_km: 20, clouds: 0.3}
