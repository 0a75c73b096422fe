# Measurement keys at the top level, the tracker's, motion's, the alerts' and the fusion's nested.
channel: gray
strategy: filtered_to_raw
adjust_colors: true
band_top_px: 10
band_bottom_px: -1
min_height_m: 1.5
smoothing:
  method: median
tracking:
  confirm_hits: 5
  centre_sd_share: 0.4
motion:
  enabled: true
alerts:
  cpa_nm: 0.25
  tcpa_min: 6
  clear_after_s: 3
fusion:
  gate_chi2: 9.2
