format_version: 1
camera:
  width_px: 720
  height_px: 480
  alpha_u: 913.91324243915074
  alpha_v: 913.91324243915074
  beta: 0
  u0: 359.5
  v0: 239.5
  distortion: {model: none, k1: 0, k2: 0, p1: 0, p2: 0, k3: 0}
  position_ship_m: [-4.0700000000000003, 20, 0]
  phi_deg: [-0, 0, 0]
calibration: {method: board, has_pose: true, rms_px: 0.21, observations: 15, sigma_phi_deg: [0.01, 0.02, 0.01], sigma_position_m: [0.02, 0.02, 0.03], sigma_center_bearing_deg: 0.01}
