#pragma once

#include "core/geometry/rig.h"
#include "gui/live_session.h"

#include <array>
#include <memory>

#include <QDialog>
#include <QString>
#include <QTimer>
#include <opencv2/core.hpp>

class QComboBox;
class QLabel;
class QPushButton;

namespace Ui {
class ConnectCamerasDialog;
}

namespace lookout::gui {

class CameraProbe;
class ProbePairing;

// File ▸ Connect cameras… (issue 8): each camera's source spec (an editable list of the ones
// used recently), the rig file they are calibrated by, and a Test per camera. A test opens the
// camera off the GUI thread (CameraProbe) and shows a preview, the image size and the measured
// frame rate, or why it does not open; with both streaming, the offset between them. Image
// sizes that differ from the rig's are named and keep Connect disabled.
class ConnectCamerasDialog : public QDialog {
  Q_OBJECT

 public:
  explicit ConnectCamerasDialog(QWidget* parent = nullptr);
  ~ConnectCamerasDialog() override;  // running tests are closed off the GUI thread

  void SetConnection(const LiveConnection& connection);
  LiveConnection connection() const;

  // A Test button's work: (re)starts the test of that camera's spec (tests call it directly).
  void Test(Side side);
  // What the dialog shows now (tests read them): a camera's test, the offset, the message.
  QString test_text(Side side) const;
  QString offset_text() const;
  QString message() const;
  bool can_connect() const;

 signals:
  // Connect was pressed; the dialog closes.
  void ConnectRequested(const lookout::gui::LiveConnection& connection);

 private:
  struct Camera {
    QComboBox* spec = nullptr;
    QPushButton* test = nullptr;
    QLabel* preview = nullptr;
    QLabel* info = nullptr;
    std::unique_ptr<CameraProbe> probe;
    cv::Size image_size;  // from the running test, empty before its first image
  };

  // Takes one camera's widgets from the form: its recent specs, preview size, Test and edits.
  void SetUpCamera(Side side, QComboBox* spec, QPushButton* test, QLabel* preview, QLabel* info);
  void StopTest(Side side);
  // The timer: each test's state into its labels, the offset, the size checks.
  void Poll();
  void LoadRigSize();
  void UpdateChecks();
  void ChooseRig();
  void OnConnect();

  std::unique_ptr<Ui::ConnectCamerasDialog> ui_;  // ui/connect_cameras_dialog.ui
  std::array<Camera, 2> cameras_;
  std::shared_ptr<ProbePairing> pairing_;
  QPushButton* connect_ = nullptr;  // added to the form's button box
  cv::Size rig_size_;               // empty: no rig loaded
  QString rig_error_;
  QTimer poll_;
};

}  // namespace lookout::gui
