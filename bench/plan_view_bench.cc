// Plan view render time (issue 6: at most 15 ms with 40 targets and 10-minute trails).
// A plain program, run under a real X server (xvfb-run): it shows a PlanView, moves 40
// targets with 60 past positions each frame by frame, and prints the time of each Render()
// (geometry rebuild, VTK's offscreen draw and reading the picture back, which waits for the
// draw to finish) and of painting that picture, as median, mean, 95th percentile and max.
#include "core/track/target.h"
#include "gui/plan_view.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include <QApplication>

namespace {

constexpr int kTargets = 40;
constexpr int kTrailPoints = 60;  // 10 minutes at one point per 10 s
constexpr int kFrames = 300;

lookout::Target MakeTarget(int id, int frame) {
  lookout::Target t;
  t.id = id;
  t.state = id % 7 == 0   ? lookout::TrackState::kLost
            : id % 5 == 0 ? lookout::TrackState::kAcquiring
                          : lookout::TrackState::kTracking;
  const double bearing = 2.0 * M_PI * id / kTargets;
  const double range_m = 300.0 + 40.0 * id + frame;
  t.xz_m = {range_m * std::sin(bearing), range_m * std::cos(bearing)};
  t.velocity_rel_mps = {-3.0 * std::cos(bearing), -6.0};
  t.course_deg = 10.0 * id;
  t.speed_kn = 5.0 + id % 10;
  t.rel_course_deg = 190.0 + id;
  t.rel_speed_kn = 12.0;
  t.tcpa_s = 300.0;
  for (int k = kTrailPoints; k > 0; --k) {
    t.trail.push_back({-10.0 * k, t.xz_m - t.velocity_rel_mps * 10.0 * k});
  }
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  lookout::gui::PlanView view;
  view.resize(560, 560);
  view.show();
  view.SetRangeNm(2.0);
  view.SetSelectedTarget(3);
  for (int i = 0; i < 20; ++i) QApplication::processEvents();  // context and first paint

  std::vector<double> ms, draw_ms, paint_ms;
  for (int frame = 0; frame < kFrames; ++frame) {
    std::vector<lookout::Target> targets;
    for (int id = 1; id <= kTargets; ++id) targets.push_back(MakeTarget(id, frame));
    const auto start = std::chrono::steady_clock::now();
    view.SetTargets(targets);
    view.Render();
    const auto drawn = std::chrono::steady_clock::now();
    ms.push_back(std::chrono::duration<double, std::milli>(drawn - start).count());
    // The same scene again: VTK's draw and the read-back alone, without the geometry rebuild.
    view.Render();
    const auto redrawn = std::chrono::steady_clock::now();
    draw_ms.push_back(std::chrono::duration<double, std::milli>(redrawn - drawn).count());
    // What the GUI thread then spends showing it: the paint into the window.
    view.repaint();
    paint_ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - redrawn)
            .count());
    QApplication::processEvents();
  }
  std::printf("plan view, %d targets x %d trail points, %dx%d px, %d renders:\n", kTargets,
              kTrailPoints, view.width(), view.height(), kFrames - 10);
  const auto print = [](const char* what, std::vector<double> v) {
    v.erase(v.begin(), v.begin() + 10);  // warm-up
    std::sort(v.begin(), v.end());
    double sum = 0.0;
    for (const double m : v) sum += m;
    std::printf("  %-30s median %6.2f ms   mean %6.2f ms   p95 %6.2f ms   max %6.2f ms\n", what,
                v[v.size() / 2], sum / v.size(), v[v.size() * 95 / 100], v.back());
  };
  print("update + render:", ms);
  print("render of an unchanged scene:", draw_ms);
  print("paint of the rendered picture:", paint_ms);
  return 0;
}
