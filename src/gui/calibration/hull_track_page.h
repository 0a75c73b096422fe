#pragma once

#include "gui/calibration/hull_wizard_state.h"

#include <atomic>
#include <memory>
#include <vector>

#include <QFutureWatcher>
#include <QTimer>
#include <QWizardPage>

class QTableWidget;

namespace Ui {
class HullTrackPage;
}

namespace lookout::gui {

class LinePlot;

// Last page of the hull points wizard: the points tried with HullPointTracker over the
// recording on a worker thread, each camera's recovered rotation φ per frame in a table (and
// its spread), then the rig saved with the hull points and their templates beside it.
class HullTrackPage : public QWizardPage {
  Q_OBJECT

 public:
  static constexpr int kMaxFrames = 600;

  explicit HullTrackPage(HullWizardState* state, QWidget* parent = nullptr);
  ~HullTrackPage() override;
  void initializePage() override;
  void cleanupPage() override;

  // A worker is running, or its result is not yet shown.
  bool busy() const { return busy_; }
  // Per frame, index by Side; empty until tracked.
  const std::vector<std::array<CameraRotation, 2>>& rotations() const { return rotations_; }
  bool SaveTo(const QString& rig_path);
  QString saved_path() const { return saved_path_; }
  QString message() const;
  QTableWidget* table() const;
  LinePlot* plot() const;

  struct Job {
    std::vector<std::array<CameraRotation, 2>> rotations;
    QString error;
  };
  struct Progress {
    std::atomic<int> done{0};
    std::atomic<int> total{0};
    std::atomic<bool> cancel{false};
  };

 signals:
  void ApplyRequested(const QString& rig_path);

 private:
  void Stop();
  void OnFinished();
  void ShowSummary();

  HullWizardState* state_;
  std::vector<std::array<CameraRotation, 2>> rotations_;
  std::shared_ptr<Progress> progress_;
  QFutureWatcher<Job> watcher_;
  bool busy_ = false;
  QTimer poll_;
  QString saved_path_;
  // ui/calibration/hull_track_page.ui; its plot: φ minus the calibrated φ over frames.
  std::unique_ptr<Ui::HullTrackPage> ui_;
};

}  // namespace lookout::gui
