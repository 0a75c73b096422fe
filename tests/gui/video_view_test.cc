// VideoView with a hand-built frame: where the left image lies on screen, clicks on a target
// box select it, armed or Shift clicks ask for a manual target at the image pixel under the
// cursor, zoom keeps the pixel under the cursor, overlays draw in the palette's colours, a lost
// live camera's pane keeps its place with a notice.

#include "gui/video_view.h"

#include "gui/display_colors.h"
#include "gui/palette.h"

#include <cmath>

#include "gui_test_support.h"
#include <QSignalSpy>
#include <QWheelEvent>

namespace lookout::gui {
namespace {

std::shared_ptr<const DisplayFrame> MakeFrame() {
  auto frame = std::make_shared<DisplayFrame>();
  frame->index = 0;
  frame->left = QImage(400, 300, QImage::Format_RGB32);
  frame->left.fill(QColor(90, 110, 140));
  frame->right = frame->left.copy();
  auto result = std::make_shared<FrameResult>();
  Target t;
  t.id = 7;
  t.range_m = 1500.0;
  t.u_min_px = 100;
  t.u_max_px = 160;
  t.v_min_px = 140;
  t.v_max_px = 160;
  result->targets.push_back(t);
  frame->result = result;
  frame->overlay.match_left = {QPointF(300, 200)};
  return frame;
}

}  // namespace

class VideoViewTest : public QObject {
  Q_OBJECT

 private slots:
  void init();
  void cleanup() { view_.reset(); }
  void ClickOnABoxSelectsItsTarget();
  void ArmedOrShiftClickAsksForAManualTarget();
  void ZoomKeepsThePixelUnderTheCursor();
  void DrawsTheTargetBoxAndMatches();
  void LevelledViewTurnsTheSeaSkyLineLevel();
  void LostCameraKeepsItsPaneWithANotice();

 private:
  std::unique_ptr<VideoView> view_;
};

// Fig. 7-1b: with the view levelled, both ends of a tilted sea-sky line land on one screen row,
// the image's middle; a click there still reaches the image pixel under it.
void VideoViewTest::LevelledViewTurnsTheSeaSkyLineLevel() {
  auto frame = std::make_shared<DisplayFrame>(*MakeFrame());
  frame->overlay.horizon[0] = QLineF(0.0, 170.0, 399.0, 120.0);  // about 7 deg counter-clockwise
  view_->SetFrame(frame);
  const QPointF tilted_a = *view_->LeftImageToWidget({0.0, 170.0});
  const QPointF tilted_b = *view_->LeftImageToWidget({399.0, 120.0});
  QVERIFY(std::abs(tilted_a.y() - tilted_b.y()) > 20.0);
  const QPointF middle_row = *view_->LeftImageToWidget({199.5, 150.0});  // unlevelled
  view_->SetLevelled(true);
  const QPointF a = *view_->LeftImageToWidget({0.0, 170.0});
  const QPointF b = *view_->LeftImageToWidget({399.0, 120.0});
  QVERIFY2(std::abs(a.y() - b.y()) < 1e-6,
           qPrintable(QStringLiteral("%1 vs %2").arg(a.y()).arg(b.y())));
  const QPointF on_line = *view_->LeftImageToWidget(frame->overlay.horizon[0]->pointAt(0.5));
  QVERIFY(std::abs(on_line.y() - middle_row.y()) < 1e-6);
  QSignalSpy acquire(view_.get(), &VideoView::AcquireRequested);
  view_->SetAcquireArmed(true);
  QTest::mouseClick(view_.get(), Qt::LeftButton, {},
                    view_->LeftImageToWidget({300, 200})->toPoint());
  QCOMPARE(acquire.count(), 1);
  const QPointF picked = acquire[0][0].toPointF();
  QVERIFY(std::abs(picked.x() - 300) < 1.5 && std::abs(picked.y() - 200) < 1.5);
}

// Live, with the right camera lost (issue 8): the left image is where it was with both, the
// right pane is drawn in the lost colour with its note and takes no clicks.
void VideoViewTest::LostCameraKeepsItsPaneWithANotice() {
  const QPointF with_both = *view_->LeftImageToWidget({200, 150});
  auto frame = std::make_shared<DisplayFrame>(*MakeFrame());
  frame->right = QImage();
  view_->SetFrame(frame);
  view_->SetLostNote(false, QStringLiteral("since 12:00:00 — no such device"));
  const QPointF alone = *view_->LeftImageToWidget({200, 150});
  QVERIFY(std::hypot(alone.x() - with_both.x(), alone.y() - with_both.y()) < 1e-6);
  const QImage shot = view_->grab().toImage();
  const QColor lost = ColorsFor(Palette::kDay).target_lost;
  int lost_pixels[2] = {0, 0};  // by half of the view
  for (int y = 0; y < shot.height(); ++y) {
    for (int x = 0; x < shot.width(); ++x) {
      if (testing::ColorDistance(shot.pixelColor(x, y), lost) < 60)
        ++lost_pixels[x * 2 / shot.width()];
    }
  }
  QVERIFY2(lost_pixels[1] > 500 && lost_pixels[0] == 0,
           qPrintable(QStringLiteral("%1 / %2").arg(lost_pixels[0]).arg(lost_pixels[1])));
  QSignalSpy clicked(view_.get(), &VideoView::TargetClicked);
  QTest::mouseClick(view_.get(), Qt::LeftButton, {},
                    QPoint(view_->width() * 3 / 4, view_->height() / 2));
  QCOMPARE(clicked.count(), 0);
  shot.save(QDir(testing::OutputDir()).filePath(QStringLiteral("video_view_right_lost.png")));
}

void VideoViewTest::init() {
  ApplyPalette(Palette::kDay);
  view_ = std::make_unique<VideoView>();
  view_->resize(900, 400);
  view_->show();
  QVERIFY(QTest::qWaitForWindowExposed(view_.get()));
  view_->SetFrame(MakeFrame());
}

void VideoViewTest::ClickOnABoxSelectsItsTarget() {
  QSignalSpy clicked(view_.get(), &VideoView::TargetClicked);
  QSignalSpy acquire(view_.get(), &VideoView::AcquireRequested);
  QTest::mouseClick(view_.get(), Qt::LeftButton, {},
                    view_->LeftImageToWidget({130, 150})->toPoint());
  QTest::mouseClick(view_.get(), Qt::LeftButton, {},
                    view_->LeftImageToWidget({300, 50})->toPoint());
  QCOMPARE(clicked.count(), 2);
  QCOMPARE(clicked[0][0].toInt(), 7);
  QCOMPARE(clicked[1][0].toInt(), 0);
  QCOMPARE(acquire.count(), 0);
}

void VideoViewTest::ArmedOrShiftClickAsksForAManualTarget() {
  QSignalSpy acquire(view_.get(), &VideoView::AcquireRequested);
  view_->SetAcquireArmed(true);
  QTest::mouseClick(view_.get(), Qt::LeftButton, {},
                    view_->LeftImageToWidget({250, 120})->toPoint());
  view_->SetAcquireArmed(false);
  QTest::mouseClick(view_.get(), Qt::LeftButton, Qt::ShiftModifier,
                    view_->LeftImageToWidget({50, 250})->toPoint());
  QCOMPARE(acquire.count(), 2);
  // Within a screen pixel's worth of image pixels (the image is drawn at about 1.1x).
  const QPointF first = acquire[0][0].toPointF();
  QVERIFY2(std::hypot(first.x() - 250, first.y() - 120) < 1.5,
           qPrintable(QStringLiteral("%1,%2").arg(first.x()).arg(first.y())));
  const QPointF second = acquire[1][0].toPointF();
  QVERIFY(std::hypot(second.x() - 50, second.y() - 250) < 1.5);
}

void VideoViewTest::ZoomKeepsThePixelUnderTheCursor() {
  const QPointF cursor = *view_->LeftImageToWidget({200, 150});
  QWheelEvent event(cursor, QPointF(view_->mapToGlobal(cursor.toPoint())), QPoint(), QPoint(0, 360),
                    Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(view_.get(), &event);
  QVERIFY(view_->zoom() > 1.9);
  const QPointF after = *view_->LeftImageToWidget({200, 150});
  QVERIFY(std::hypot(after.x() - cursor.x(), after.y() - cursor.y()) < 1.0);
  view_->ResetZoom();
  QCOMPARE(view_->zoom(), 1.0);
}

void VideoViewTest::DrawsTheTargetBoxAndMatches() {
  const QImage shot = view_->grab().toImage();
  const DisplayColors& colors = ColorsFor(Palette::kDay);
  const auto has_color_near = [&shot](const QPointF& at, const QColor& color) {
    for (int dy = -4; dy <= 4; ++dy) {
      for (int dx = -4; dx <= 4; ++dx) {
        const QColor c = shot.pixelColor(int(at.x()) + dx, int(at.y()) + dy);
        if (testing::ColorDistance(c, color) < 40) {
          return true;
        }
      }
    }
    return false;
  };
  // The box's left edge, 3 px outside the target's pixels, and the match marker.
  QVERIFY(
      has_color_near(*view_->LeftImageToWidget({99.5, 150}) - QPointF(3, 0), colors.target_box));
  QVERIFY(has_color_near(*view_->LeftImageToWidget({300, 200}) + QPointF(2.5, 0), colors.match));
  shot.save(QDir(testing::OutputDir()).filePath(QStringLiteral("video_view.png")));
}

}  // namespace lookout::gui

int main(int argc, char** argv) {
  return lookout::gui::testing::RunGuiTest<lookout::gui::VideoViewTest>(argc, argv);
}
#include "video_view_test.moc"
