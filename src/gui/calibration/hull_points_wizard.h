#pragma once

#include "gui/calibration/hull_wizard_state.h"

#include <memory>

#include <QWizard>
#include <QWizardPage>

namespace Ui {
class HullSourcePage;
}

namespace lookout::gui {

class HullClickPage;
class HullTrackPage;

// First page of the hull points wizard: the rig the points are added to, the recording they
// are clicked in and tracked over, the frame to click in, and the template size.
class HullSourcePage : public QWizardPage {
  Q_OBJECT

 public:
  HullSourcePage(HullWizardState* state, QWidget* parent = nullptr);
  ~HullSourcePage() override;
  void SetRig(const QString& rig_path);
  void SetRecording(const QString& dir, int frame_index = 0);
  void SetTemplateHalfPx(int half_px);
  bool isComplete() const override;
  // Loads the rig and the frame; false with the reason shown on the page.
  bool validatePage() override;
  QString message() const;

 private:
  HullWizardState* state_;
  std::unique_ptr<Ui::HullSourcePage> ui_;  // ui/calibration/hull_source_page.ui
};

// Tools ▸ Hull points…: stable points on the own ship's hull (ch. 7.2.2) clicked in each
// camera, their ship coordinates entered, their templates checked for distinctiveness, tried
// with HullPointTracker over the recording, and saved into the rig file with their templates.
class HullPointsWizard : public QWizard {
  Q_OBJECT

 public:
  enum PageId { kSource, kClickLeft, kClickRight, kTrack };

  HullPointsWizard(const QString& recording_dir = {}, const QString& rig_path = {},
                   QWidget* parent = nullptr);

  HullSourcePage* source_page() const { return source_; }
  HullClickPage* click_page(Side side) const { return click_[static_cast<int>(side)]; }
  HullTrackPage* track_page() const { return track_; }
  const HullWizardState& state() const { return state_; }

 signals:
  void RigApplied(const QString& rig_path);

 private:
  HullWizardState state_;
  HullSourcePage* source_ = nullptr;
  std::array<HullClickPage*, 2> click_{};
  HullTrackPage* track_ = nullptr;
};

}  // namespace lookout::gui
