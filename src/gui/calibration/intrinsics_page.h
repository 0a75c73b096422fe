#pragma once

#include "gui/calibration/calibration_inputs.h"
#include "gui/calibration/pair_calibration_state.h"

#include <atomic>
#include <memory>
#include <optional>

#include <QFutureWatcher>
#include <QString>
#include <QTimer>
#include <QWizardPage>

class QListWidget;

namespace Ui {
class IntrinsicsPage;
}

namespace lookout::gui {

class ClickImageView;

// One camera's intrinsics from its board images: detection and CalibrateBoard run on a worker
// (QtConcurrent), the page shows progress, each view with its corners and RMS (rejected views
// marked), the coverage of the image by corners, and K, distortion and RMS. Unticking a view
// and "Calibrate again" leaves it out.
class IntrinsicsPage : public QWizardPage {
  Q_OBJECT

 public:
  IntrinsicsPage(PairCalibrationState* state, Side side, QWidget* parent = nullptr);
  ~IntrinsicsPage() override;

  void initializePage() override;
  bool isComplete() const override;

  // A worker is running, or its result is not yet shown.
  bool busy() const { return busy_; }
  const std::optional<BoardCalibration>& calibration() const { return state_->camera(side_).board; }
  QListWidget* view_list() const;
  ClickImageView* image_view() const;
  // Shows view `index` with its corners.
  void SelectView(int index);
  // Calibrates again without the unticked views.
  void Recalibrate();

  // What a worker hands back.
  struct Job {
    LabelledImages images;
    std::vector<BoardView> views;
    std::optional<BoardCalibration> calibration;
    cv::Size image_size;
    QString error;  // loading failed, or too few views to calibrate
  };
  struct Progress {
    std::atomic<int> done{0};
    std::atomic<int> total{0};
    std::atomic<bool> cancel{false};
  };

 private:
  void Start(bool detect);
  void OnFinished();
  void ShowProgress();
  void ShowResults();

  PairCalibrationState* state_;
  const Side side_;
  int generation_ = -1;  // of the inputs the shown results belong to
  LabelledImages images_;
  std::vector<BoardView> views_;  // detections (before any calibration)
  cv::Size image_size_;
  std::shared_ptr<Progress> progress_;
  QFutureWatcher<Job> watcher_;
  bool busy_ = false;
  QTimer poll_;
  std::unique_ptr<Ui::IntrinsicsPage> ui_;  // ui/calibration/intrinsics_page.ui
};

}  // namespace lookout::gui
