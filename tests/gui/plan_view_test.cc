// PlanView with hand-built targets in a real window: symbols where the targets are, in the
// palette's colours; click to select; wheel to change scale; id-keyed add, update, remove;
// the geometry helpers behind the symbols. Saves a 40-target screenshot per palette.

#include "gui/plan_view.h"

#include "gui/display_format.h"
#include "gui/palette.h"
#include "gui/plan_symbols.h"

#include <cmath>

#include "gui_test_support.h"
#include <QSignalSpy>
#include <QWheelEvent>

namespace lookout::gui {
namespace {

Target MakeTarget(int id, double x_m, double z_m, TrackState state = TrackState::kTracking) {
  Target t;
  t.id = id;
  t.state = state;
  t.xz_m = {x_m, z_m};
  t.course_deg = 90.0;
  t.speed_kn = 10.0;
  t.rel_course_deg = 135.0;
  t.rel_speed_kn = 14.0;
  t.velocity_rel_mps = {5.0, -5.0};
  t.tcpa_s = 120.0;
  for (int k = 6; k > 0; --k)
    t.trail.push_back({-10.0 * k, t.xz_m - t.velocity_rel_mps * 10.0 * k});
  return t;
}

// Counts pixels within `radius` of `at` that have `color` (to a few levels).
int PixelsNear(const QImage& image, const QPointF& at, int radius, const QColor& color) {
  int count = 0;
  for (int y = int(at.y()) - radius; y <= int(at.y()) + radius; ++y) {
    for (int x = int(at.x()) - radius; x <= int(at.x()) + radius; ++x) {
      if (!image.rect().contains(x, y)) continue;
      const QColor c = image.pixelColor(x, y);
      if (testing::ColorDistance(c, color) < 24) {
        ++count;
      }
    }
  }
  return count;
}

}  // namespace

class PlanViewTest : public QObject {
  Q_OBJECT

 private slots:
  void init();
  void cleanup() { view_.reset(); }
  void DrawsEachTargetWhereItIsInItsStateColour();
  void ClickSelectsTheNearestTarget();
  void WheelStepsThroughTheRangeScales();
  void AddsUpdatesAndRemovesById();
  void TargetsBeyondTheOuterRingAreNotShown();
  void NorthAndCourseUpTurnThePlanByTheHeading();
  void SymbolGeometry();
  void ScreenshotsWithFortyTargets();

 private:
  QImage Rendered() {
    view_->Render();
    return view_->grab().toImage();
  }
  std::unique_ptr<PlanView> view_;
};

void PlanViewTest::init() {
  ApplyPalette(Palette::kDay);
  view_ = std::make_unique<PlanView>();
  view_->resize(500, 500);
  view_->show();
  QVERIFY(QTest::qWaitForWindowExposed(view_.get()));
  view_->SetRangeNm(1.0);
}

void PlanViewTest::DrawsEachTargetWhereItIsInItsStateColour() {
  view_->SetTargets({MakeTarget(1, 0.0, 1000.0),
                     MakeTarget(2, -900.0, -400.0, TrackState::kAcquiring),
                     MakeTarget(3, 800.0, 300.0, TrackState::kLost)});
  const QImage image = Rendered();
  const DisplayColors& colors = ColorsFor(Palette::kDay);
  QVERIFY(PixelsNear(image, view_->PlanToWidget({0.0, 1000.0}), 9, colors.target) > 10);
  QVERIFY(PixelsNear(image, view_->PlanToWidget({-900.0, -400.0}), 9, colors.target_acquiring) > 6);
  QVERIFY(PixelsNear(image, view_->PlanToWidget({800.0, 300.0}), 9, colors.target_lost) > 10);
  // Background in a corner, own ship in the middle.
  QVERIFY(PixelsNear(image, QPointF(15, image.height() - 15), 3, colors.plan_background) > 40);
  QVERIFY(PixelsNear(image, QPointF(image.width() / 2.0, image.height() / 2.0), 10,
                     colors.own_ship) > 5);

  // Night: the same scene in the night colours, on black.
  ApplyPalette(Palette::kNight);
  QApplication::processEvents();
  const QImage night = Rendered();
  night.save(QDir(testing::OutputDir()).filePath(QStringLiteral("plan_view_states_night.png")));
  const DisplayColors& dark = ColorsFor(Palette::kNight);
  QVERIFY(PixelsNear(night, view_->PlanToWidget({0.0, 1000.0}), 9, dark.target) > 10);
  QVERIFY(PixelsNear(night, QPointF(15, night.height() - 15), 3, dark.plan_background) > 40);
  ApplyPalette(Palette::kDay);
}

void PlanViewTest::ClickSelectsTheNearestTarget() {
  view_->SetTargets({MakeTarget(4, 300.0, 600.0), MakeTarget(9, -500.0, -200.0)});
  view_->Render();
  QSignalSpy clicked(view_.get(), &PlanView::TargetClicked);
  QTest::mouseClick(view_.get(), Qt::LeftButton, {},
                    (view_->PlanToWidget({300.0, 600.0}) + QPointF(4, -3)).toPoint());
  QTest::mouseClick(view_.get(), Qt::LeftButton, {},
                    view_->PlanToWidget({-500.0, -200.0}).toPoint());
  QTest::mouseClick(view_.get(), Qt::LeftButton, {}, QPoint(5, 5));
  QCOMPARE(clicked.count(), 3);
  QCOMPARE(clicked[0][0].toInt(), 4);
  QCOMPARE(clicked[1][0].toInt(), 9);
  QCOMPARE(clicked[2][0].toInt(), 0);
}

void PlanViewTest::WheelStepsThroughTheRangeScales() {
  QSignalSpy changed(view_.get(), &PlanView::RangeChanged);
  const QPointF centre(view_->width() / 2.0, view_->height() / 2.0);
  const auto wheel = [&](int delta) {
    QWheelEvent event(centre, QPointF(view_->mapToGlobal(centre.toPoint())), QPoint(),
                      QPoint(0, delta), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(view_.get(), &event);
  };
  wheel(120);  // away: in
  QCOMPARE(view_->range_nm(), 0.5);
  wheel(120);
  wheel(120);  // already at the smallest
  QCOMPARE(view_->range_nm(), 0.25);
  wheel(-480);
  QCOMPARE(view_->range_nm(), 3.0);
  QCOMPARE(changed.count(), 3);
  // The picture scales with the range: 1000 m take three times the pixels at 1 NM as at 3 NM.
  const double px_per_km_3 =
      (view_->PlanToWidget({0.0, 0.0}).y() - view_->PlanToWidget({0.0, 1000.0}).y());
  view_->SetRangeNm(1.0);
  const double px_per_km_1 =
      (view_->PlanToWidget({0.0, 0.0}).y() - view_->PlanToWidget({0.0, 1000.0}).y());
  QVERIFY(std::fabs(px_per_km_1 / px_per_km_3 - 3.0) < 1e-9);
}

void PlanViewTest::AddsUpdatesAndRemovesById() {
  view_->AddOrUpdateTarget(5, MakeTarget(5, 100.0, 100.0));
  view_->AddOrUpdateTarget(6, MakeTarget(6, 600.0, -700.0));
  view_->AddOrUpdateTarget(5, MakeTarget(5, -700.0, 900.0));  // moved, same number
  QCOMPARE(view_->target_count(), size_t{2});
  QImage image = Rendered();
  const QColor target = ColorsFor(Palette::kDay).target;
  QVERIFY(PixelsNear(image, view_->PlanToWidget({-700.0, 900.0}), 9, target) > 10);
  QCOMPARE(PixelsNear(image, view_->PlanToWidget({100.0, 100.0}), 5, target), 0);
  view_->RemoveTarget(6);
  view_->RemoveTarget(77);  // unknown: nothing happens
  QCOMPARE(view_->target_count(), size_t{1});
  image = Rendered();
  QCOMPARE(PixelsNear(image, view_->PlanToWidget({600.0, -700.0}), 5, target), 0);
  view_->SetTargets({});
  QCOMPARE(view_->target_count(), size_t{0});
}

void PlanViewTest::TargetsBeyondTheOuterRingAreNotShown() {
  view_->SetRangeNm(0.5);
  view_->SetTargets({MakeTarget(8, 0.0, 1500.0)});  // 0.81 NM ahead
  QCOMPARE(view_->TargetAt(view_->PlanToWidget({0.0, 1500.0})), 0);
  view_->SetRangeNm(1.0);
  QCOMPARE(view_->TargetAt(view_->PlanToWidget({0.0, 1500.0})), 8);
}

void PlanViewTest::NorthAndCourseUpTurnThePlanByTheHeading() {
  const QPointF centre(view_->width() / 2.0, view_->height() / 2.0);
  const double px_per_km =
      view_->PlanToWidget({0.0, 0.0}).y() - view_->PlanToWidget({0.0, 1000.0}).y();
  const QColor target = ColorsFor(Palette::kDay).target;
  view_->SetTargets({MakeTarget(1, 0.0, 1000.0)});  // dead ahead, 1 km
  // North-up without a heading: drawn head-up, and the caption says why.
  view_->SetOrientation(PlanOrientation::kNorthUp);
  QCOMPARE(view_->shown_orientation(), PlanOrientation::kHeadUp);
  QVERIFY(std::fabs(view_->PlanToWidget({0.0, 1000.0}).y() - (centre.y() - px_per_km)) < 1e-6);
  // Heading 090: what lies ahead lies east, to the right of own ship.
  view_->SetOwnShip(90.0, 95.0);
  QCOMPARE(view_->shown_orientation(), PlanOrientation::kNorthUp);
  const QPointF east = view_->PlanToWidget({0.0, 1000.0});
  QVERIFY(std::fabs(east.x() - (centre.x() + px_per_km)) < 1e-6);
  QVERIFY(std::fabs(east.y() - centre.y()) < 1e-6);
  QImage image = Rendered();
  image.save(QDir(testing::OutputDir()).filePath(QStringLiteral("plan_view_north_up.png")));
  QVERIFY(PixelsNear(image, east, 9, target) > 10);
  QCOMPARE(PixelsNear(image, centre - QPointF(0.0, px_per_km), 5, target), 0);
  QCOMPARE(view_->TargetAt(east), 1);
  // Course-up on COG 120 (heading 090): relative bearing 030 is up. A 5 deg change of course
  // keeps the picture still; 15 deg takes the new course.
  view_->SetOrientation(PlanOrientation::kCourseUp);
  view_->SetOwnShip(90.0, 120.0);
  QCOMPARE(view_->shown_orientation(), PlanOrientation::kCourseUp);
  QVERIFY(std::fabs(view_->up_bearing_deg() - 30.0) < 1e-9);
  view_->SetOwnShip(90.0, 125.0);
  QVERIFY(std::fabs(view_->up_bearing_deg() - 30.0) < 1e-9);
  view_->SetOwnShip(90.0, 135.0);
  QVERIFY(std::fabs(view_->up_bearing_deg() - 45.0) < 1e-9);
  // Heading lost: back to head-up until it returns.
  view_->SetOwnShip(std::nullopt, 135.0);
  QCOMPARE(view_->shown_orientation(), PlanOrientation::kHeadUp);
  QCOMPARE(view_->up_bearing_deg(), 0.0);
  image = Rendered();
  QVERIFY(PixelsNear(image, centre - QPointF(0.0, px_per_km), 9, target) > 10);
}

void PlanViewTest::SymbolGeometry() {
  // Clipping to the display disc.
  const auto inside = ClipToDisc({0.0, 0.0}, {20.0, 0.0}, 10.0);
  QVERIFY(inside.has_value());
  QVERIFY((inside->back() - Eigen::Vector2d(10.0, 0.0)).norm() < 1e-9);
  QVERIFY(!ClipToDisc({20.0, 20.0}, {30.0, 20.0}, 10.0).has_value());
  const auto through = ClipToDisc({-20.0, 0.0}, {20.0, 0.0}, 10.0);
  QVERIFY(through && (through->front() - Eigen::Vector2d(-10.0, 0.0)).norm() < 1e-9);
  // Vectors: 10 kn on course 090 for 6 min end 1 NM to starboard.
  Target t = MakeTarget(1, 0.0, 0.0);
  const auto tip = VectorTip(t, 360.0, true);
  QVERIFY(tip && (*tip - Eigen::Vector2d(kMetresPerNauticalMile, 0.0)).norm() < 1e-6);
  t.course_deg = std::nan("");
  QVERIFY(!VectorTip(t, 360.0, true).has_value());
  QVERIFY(VectorTip(t, 360.0, false).has_value());  // relative still known
  // CPA: position plus relative velocity times TCPA; none once passed.
  t.xz_m = {-600.0, 600.0};
  const auto cpa = CpaPoint(t);
  QVERIFY(cpa && (*cpa - Eigen::Vector2d(0.0, 0.0)).norm() < 1e-9);
  t.tcpa_s = -5.0;
  QVERIFY(!CpaPoint(t).has_value());
  // Stroke numbers: two digits, side by side.
  const std::vector<Polyline> twelve = StrokeNumber(12, {0.0, 0.0}, 10.0);
  QCOMPARE(twelve.size(), size_t{3});  // "1" has two strokes, "2" one
  for (const Polyline& line : twelve) {
    for (const Eigen::Vector2d& p : line) QVERIFY(p.y() >= -1e-9 && p.y() <= 10.0 + 1e-9);
  }
}

void PlanViewTest::ScreenshotsWithFortyTargets() {
  view_->resize(640, 640);
  std::vector<Target> targets;
  for (int id = 1; id <= 40; ++id) {
    const double bearing = 2.0 * M_PI * id / 40.0;
    const double range = 500.0 + 80.0 * id;
    const TrackState state = id % 7 == 0   ? TrackState::kLost
                             : id % 5 == 0 ? TrackState::kAcquiring
                                           : TrackState::kTracking;
    Target t = MakeTarget(id, range * std::sin(bearing), range * std::cos(bearing), state);
    t.course_deg = 9.0 * id;
    targets.push_back(t);
  }
  view_->SetRangeNm(3.0);
  view_->SetTargets(targets);
  view_->SetSelectedTarget(12);
  for (const Palette palette : {Palette::kDay, Palette::kDusk, Palette::kNight}) {
    ApplyPalette(palette);
    QApplication::processEvents();
    const QImage image = Rendered();
    QVERIFY(
        image.save(QDir(testing::OutputDir())
                       .filePath(QStringLiteral("plan_view_40_%1.png").arg(PaletteName(palette)))));
  }
  ApplyPalette(Palette::kDay);
}

}  // namespace lookout::gui

int main(int argc, char** argv) {
  return lookout::gui::testing::RunGuiTest<lookout::gui::PlanViewTest>(argc, argv);
}
#include "plan_view_test.moc"
