#pragma once

#include "gui/calibration/hull_wizard_state.h"

#include <memory>

#include <QWizardPage>

class QTableWidget;

namespace Ui {
class HullClickPage;
}

namespace lookout::gui {

class ClickImageView;

// One camera's hull points: click each in the frame (magnifier, RefineCorner), type its ship
// coordinates, and see whether its template is distinctive (CheckTemplateDistinctiveness). At
// least two points per camera fix its rotation (Eq. 7-1, 7-2).
class HullClickPage : public QWizardPage {
  Q_OBJECT

 public:
  static constexpr int kMinPoints = 2;

  HullClickPage(HullWizardState* state, Side side, QWidget* parent = nullptr);
  ~HullClickPage() override;
  void initializePage() override;
  bool isComplete() const override;

  // A new point with its ship coordinates; it becomes the one to click next.
  void AddPoint(const QString& name, const Eigen::Vector3d& position_ship_m);
  // A survey CSV (name,x_m,y_m,z_m): its points are added (names already present updated).
  bool LoadSurvey(const QString& path);
  bool SelectPoint(const QString& name);
  // A click at an image pixel, as the mouse gives it.
  void ClickPixel(const QPointF& image_px);
  QString message() const;
  QTableWidget* table() const;
  ClickImageView* image_view() const;

 private:
  void FillTable();
  void OnCellEdited(int row, int column);
  void UpdateMarks();
  void ShowTemplate();
  void SetMessage(const QString& text, bool error);

  HullWizardState* state_;
  const Side side_;
  int generation_ = -1;
  bool filling_ = false;
  std::unique_ptr<Ui::HullClickPage> ui_;  // ui/calibration/hull_click_page.ui
};

}  // namespace lookout::gui
