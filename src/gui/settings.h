#pragma once

// Every QSettings key of the GUI with its default, in one place (GUIDE §4). Values are stored
// under the organization and application names that main() sets ("Lookout", "lookout-gui").
namespace lookout::gui::settings {

// Folder the "Open recording" dialog starts in; default: the user's home folder.
inline constexpr const char* kLastRecordingParent = "player/last_recording_parent";
// Recently opened recordings, newest first (a string list).
inline constexpr const char* kRecentRecordings = "player/recent_recordings";
inline constexpr int kRecentRecordingsMax = 8;
// Playback rate (0.25 to 8) and loop.
inline constexpr const char* kPlaybackRate = "player/rate";
inline constexpr double kPlaybackRateDefault = 1.0;
inline constexpr const char* kPlaybackLoop = "player/loop";
inline constexpr bool kPlaybackLoopDefault = false;

// Live cameras (File ▸ Connect cameras…): the specs last connected per side, recently used
// specs (a string list, newest first) for both fields, the rig file last used (also the
// default of `--live` without --rig), and the folder new recordings go into; default:
// ~/Lookout/recordings (DefaultRecordingsParent() in gui/live_bar.h).
inline constexpr const char* kLiveLeftSpec = "live/left_spec";
inline constexpr const char* kLiveRightSpec = "live/right_spec";
inline constexpr const char* kRecentCameraSpecs = "live/recent_specs";
inline constexpr int kRecentCameraSpecsMax = 8;
inline constexpr const char* kLiveRig = "live/rig";
inline constexpr const char* kRecordingsParent = "live/recordings_parent";

// Colour palette: "day", "dusk" or "night" (gui/palette.h).
inline constexpr const char* kPalette = "view/palette";
inline constexpr const char* kPaletteDefault = "day";

// Main window geometry (QWidget::saveGeometry) and dock layout (QMainWindow::saveState);
// restored except in screenshot mode.
inline constexpr const char* kWindowGeometry = "window/geometry";
inline constexpr const char* kWindowState = "window/state";

// Video view: "both", "left" or "right", and each overlay switch.
inline constexpr const char* kVideoLayout = "video/layout";
inline constexpr const char* kVideoLayoutDefault = "both";
inline constexpr const char* kVideoLevelled = "video/levelled";  // Fig. 7-1b, off by default
inline constexpr const char* kOverlayHorizon = "video/overlay_horizon";
inline constexpr const char* kOverlaySalient = "video/overlay_salient";
inline constexpr const char* kOverlayMatches = "video/overlay_matches";
inline constexpr const char* kOverlayClusters = "video/overlay_clusters";
inline constexpr const char* kOverlayTargets = "video/overlay_targets";
// (defaults: gui/video_overlays.h OverlaySwitches)

// Plan view: range scale in NM (one of 0.25, 0.5, 1, 2, 3), vector time in minutes (1-12),
// true (over ground) or relative vectors, orientation (gui/plan_view.h PlanOrientation).
inline constexpr const char* kPlanRangeNm = "plan/range_nm";
inline constexpr double kPlanRangeNmDefault = 2.0;
inline constexpr const char* kPlanVectorMinutes = "plan/vector_minutes";
inline constexpr int kPlanVectorMinutesDefault = 6;
inline constexpr const char* kPlanTrueVectors = "plan/true_vectors";
inline constexpr bool kPlanTrueVectorsDefault = true;
inline constexpr const char* kPlanOrientation = "plan/orientation";  // head, north or course
inline constexpr const char* kPlanOrientationDefault = "head";

}  // namespace lookout::gui::settings
