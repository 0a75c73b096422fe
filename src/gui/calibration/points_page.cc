#include "gui/calibration/points_page.h"

#include "core/calib/corner_refine.h"
#include "core/calib/point_calibration.h"
#include "gui/calibration/calibration_format.h"
#include "gui/calibration/calibration_inputs.h"
#include "gui/calibration/click_image_view.h"
#include "gui/calibration/point_table.h"
#include "gui/display_colors.h"
#include "gui/image_convert.h"

#include <cmath>

#include "ui_points_page.h"
#include <QCheckBox>
#include <QFileDialog>
#include <QPushButton>
#include <QTableWidget>
#include <opencv2/imgcodecs.hpp>

namespace lookout::gui {
namespace {

constexpr int kColumnName = 0;
constexpr int kColumnU = 4;
constexpr int kColumnV = 5;

QTableWidgetItem* Cell(const QString& text, bool editable) {
  auto* item = new QTableWidgetItem(text);
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  if (!editable) item->setFlags(item->flags() & ~Qt::ItemIsEditable);
  return item;
}

}  // namespace

PointsPage::PointsPage(PairCalibrationState* state, Side side, QWidget* parent)
    : QWizardPage(parent), state_(state), side_(side), ui_(std::make_unique<Ui::PointsPage>()) {
  ui_->setupUi(this);
  setTitle(title().arg(side == Side::kLeft ? tr("left") : tr("right")));
  ui_->image->SetPlaceholder(tr("No image"));
  SetUpPointTable(ui_->table);
  ui_->splitter->setSizes({720, 600});

  connect(ui_->image, &ClickImageView::ImageClicked, this, &PointsPage::ClickPixel);
  connect(ui_->table, &QTableWidget::cellChanged, this, &PointsPage::OnCellEdited);
  connect(ui_->table, &QTableWidget::itemSelectionChanged, this, &PointsPage::UpdateMarks);
  connect(ui_->load_survey, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Survey (name,x_m,y_m,z_m)"), {},
                                                      tr("CSV (*.csv);;All files (*)"));
    if (!path.isEmpty()) LoadSurvey(path);
  });
  connect(ui_->load_points, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Measured points (x_m,y_m,z_m,u_px,v_px)"), {}, tr("CSV (*.csv);;All files (*)"));
    if (!path.isEmpty()) LoadPoints(path);
  });
  connect(ui_->add, &QPushButton::clicked, this, &PointsPage::AddRow);
  connect(ui_->remove, &QPushButton::clicked, this, &PointsPage::RemoveSelectedRow);
  connect(ui_->clear, &QPushButton::clicked, this, &PointsPage::ClearSelectedPixel);
}

PointsPage::~PointsPage() = default;

void PointsPage::initializePage() {
  if (generation_ == state_->generation) {
    if (rows_.empty() && !state_->survey.empty()) LoadSurvey({});
    return;
  }
  generation_ = state_->generation;
  state_->camera(side_).calibration.reset();
  const PairCalibrationInputs& in = state_->inputs;
  const int s = static_cast<int>(side_);
  try {
    if (in.kind == PairCalibrationInputs::Kind::kRecording) {
      image_bgr_ = ReadRecordingFrame(in.recording_dir.toStdString(), in.landmark_frame)[s];
    } else {
      image_bgr_ = cv::imread(in.landmark_images[s].toStdString(), cv::IMREAD_COLOR);
      if (image_bgr_.empty())
        throw std::runtime_error(in.landmark_images[s].toStdString() + ": not an image");
    }
    ui_->image->SetImage(MatToQImage(image_bgr_));
    SetMessage({}, false);
  } catch (const std::exception& e) {
    image_bgr_.release();
    ui_->image->SetImage({});
    SetMessage(QString::fromStdString(e.what()), true);
  }
  // The other camera's survey, when this one has none yet: the same points, other pixels.
  std::vector<Row> rows;
  for (const SurveyedPoint& p : state_->survey) rows.push_back({p, false, false, {}});
  SetRows(std::move(rows));
}

bool PointsPage::LoadSurvey(const QString& path) {
  try {
    if (!path.isEmpty()) state_->survey = lookout::LoadSurvey(path.toStdString());
  } catch (const std::exception& e) {
    SetMessage(QString::fromStdString(e.what()), true);
    return false;
  }
  std::vector<Row> rows;
  for (SurveyedPoint p : state_->survey) {
    p.pixel.setZero();
    rows.push_back({p, false, false, {}});
  }
  SetRows(std::move(rows));
  SetMessage(tr("%1 points to click.").arg(rows_.size()), false);
  return true;
}

bool PointsPage::LoadPoints(const QString& path) {
  std::vector<SurveyedPoint> points;
  try {
    points = LoadSurveyedPoints(path.toStdString());
  } catch (const std::exception& e) {
    SetMessage(QString::fromStdString(e.what()), true);
    return false;
  }
  std::vector<Row> rows;
  for (const SurveyedPoint& p : points) rows.push_back({p, true, false, {}});
  if (state_->survey.empty()) {
    for (SurveyedPoint p : points) state_->survey.push_back({p.name, p.position_m, {}});
  }
  SetRows(std::move(rows));
  return true;
}

void PointsPage::SetRows(std::vector<Row> rows) {
  rows_ = std::move(rows);
  FillTable();
  SelectNextUnplaced(-1);
  Recalibrate();
}

void PointsPage::FillTable() {
  const DisplayColors& colors = ColorsFor(CurrentPalette());
  filling_ = true;
  const int selected = ui_->table->currentRow();
  ui_->table->setRowCount(static_cast<int>(rows_.size()));
  for (int r = 0; r < static_cast<int>(rows_.size()); ++r) {
    const Row& row = rows_[r];
    auto* name = new QTableWidgetItem(QString::fromStdString(row.point.name));
    ui_->table->setItem(r, kColumnName, name);
    for (int a = 0; a < 3; ++a)
      ui_->table->setItem(r, 1 + a, Cell(QString::number(row.point.position_m[a], 'f', 3), true));
    ui_->table->setItem(
        r, kColumnU,
        Cell(row.placed ? QString::number(row.point.pixel.x(), 'f', 2) : QString(), true));
    ui_->table->setItem(
        r, kColumnV,
        Cell(row.placed ? QString::number(row.point.pixel.y(), 'f', 2) : QString(), true));
    QString residual;
    QColor color = palette().color(QPalette::Text);
    if (row.residual) {
      residual = QString::number(row.residual->error_px, 'f', 2);
      if (row.residual->outlier) {
        residual += tr(" outlier");
        color = colors.target_lost;
      } else {
        color = colors.target;
      }
    } else if (row.placed && !row.refined && ui_->refine->isChecked()) {
      residual = tr("not refined");
      color = colors.target_acquiring;
    }
    QTableWidgetItem* res = Cell(residual, false);
    res->setForeground(color);
    ui_->table->setItem(r, kColumnResidual, res);
  }
  if (selected >= 0 && selected < ui_->table->rowCount()) ui_->table->selectRow(selected);
  filling_ = false;
}

void PointsPage::OnCellEdited(int r, int column) {
  if (filling_ || r < 0 || r >= static_cast<int>(rows_.size())) return;
  Row& row = rows_[r];
  const QString text = ui_->table->item(r, column)->text().trimmed();
  if (column == kColumnName) {
    row.point.name = text.toStdString();
    return;
  }
  bool ok = false;
  const double value = text.toDouble(&ok);
  if (column == kColumnU || column == kColumnV) {
    if (text.isEmpty()) {
      row.placed = false;
    } else if (ok) {
      row.point.pixel[column - kColumnU] = value;
      row.placed = !ui_->table->item(r, column == kColumnU ? kColumnV : kColumnU)->text().isEmpty();
      row.refined = true;  // typed: taken as measured
    }
  } else if (ok) {
    row.point.position_m[column - 1] = value;
  }
  if (!ok && !text.isEmpty()) SetMessage(tr("'%1' is not a number.").arg(text), true);
  Recalibrate();
}

void PointsPage::ClickPixel(const QPointF& image_px) {
  if (image_bgr_.empty()) return;
  int r = ui_->table->currentRow();
  if (r < 0 || r >= static_cast<int>(rows_.size())) {
    SetMessage(rows_.empty() ? tr("Load a survey or add a point first.")
                             : tr("Select the point in the table first."),
               true);
    return;
  }
  Row& row = rows_[r];
  const Eigen::Vector2d click(image_px.x(), image_px.y());
  row.point.pixel = click;
  row.refined = false;
  if (ui_->refine->isChecked()) {
    if (const std::optional<Eigen::Vector2d> corner = RefineCorner(image_bgr_, click)) {
      row.point.pixel = *corner;
      row.refined = true;
    }
  }
  row.placed = true;
  click_warning_ = row.refined || !ui_->refine->isChecked()
                       ? QString()
                       : tr("No corner near the click on %1: the click itself is used.")
                             .arg(QString::fromStdString(row.point.name));
  SelectNextUnplaced(r);
  Recalibrate();
}

void PointsPage::SelectNextUnplaced(int after) {
  const int n = static_cast<int>(rows_.size());
  for (int k = 1; k <= n; ++k) {
    const int r = (after + k + n) % n;
    if (!rows_[r].placed) {
      ui_->table->selectRow(r);
      return;
    }
  }
}

bool PointsPage::SelectPoint(const QString& name) {
  for (int r = 0; r < static_cast<int>(rows_.size()); ++r) {
    if (QString::fromStdString(rows_[r].point.name) == name) {
      ui_->table->selectRow(r);
      return true;
    }
  }
  return false;
}

std::vector<SurveyedPoint> PointsPage::PlacedPoints() const {
  std::vector<SurveyedPoint> points;
  for (const Row& row : rows_) {
    if (row.placed) points.push_back(row.point);
  }
  return points;
}

void PointsPage::Recalibrate() {
  std::optional<CameraCalibration>& calibration = state_->camera(side_).calibration;
  calibration.reset();
  for (Row& row : rows_) row.residual.reset();
  const std::vector<SurveyedPoint> points = PlacedPoints();
  const std::optional<BoardCalibration>& board = state_->camera(side_).board;
  const bool with_k = state_->inputs.use_board && board.has_value();
  const int needed = with_k ? kMinPointsWithK : kMinPointsWithoutK;
  QString text;
  if (static_cast<int>(points.size()) < needed) {
    text = tr("%1 of %2 points clicked; %3 needed to calibrate (%4).")
               .arg(points.size())
               .arg(rows_.size())
               .arg(needed)
               .arg(with_k ? tr("pose with the board's K") : tr("DLT, K from the points"));
  } else if (!image_bgr_.empty()) {
    try {
      if (with_k) {
        if (board->intrinsics.width_px != image_bgr_.cols ||
            board->intrinsics.height_px != image_bgr_.rows) {
          throw std::runtime_error(
              tr("The points image is %1×%2 px but the board images were %3×%4 px.")
                  .arg(image_bgr_.cols)
                  .arg(image_bgr_.rows)
                  .arg(board->intrinsics.width_px)
                  .arg(board->intrinsics.height_px)
                  .toStdString());
        }
        calibration = CalibratePoseFromPoints(points, board->intrinsics, board->distortion);
      } else {
        PointCalibrationOptions options;
        options.width_px = image_bgr_.cols;
        options.height_px = image_bgr_.rows;
        calibration = CalibrateCameraFromPoints(points, options);
      }
    } catch (const std::exception& e) {
      text = QString::fromStdString(e.what());
    }
  }
  if (calibration) {
    // Residuals of every placed point through the camera found, in the table's order.
    const std::vector<PointResidual> residuals =
        Reproject(calibration->camera, points, PoseOptions{}.outlier_px);
    size_t k = 0;
    for (Row& row : rows_) {
      if (row.placed && k < residuals.size()) row.residual = residuals[k++];
    }
    ui_->result->setText(
        tr("<b>%1 camera</b><br>%2<br>%3")
            .arg(side_ == Side::kLeft ? tr("Left") : tr("Right"),
                 IntrinsicsHtml(calibration->camera.intrinsics, calibration->camera.distortion),
                 PoseHtml(*calibration)));
  } else {
    ui_->result->clear();
  }
  if (calibration) text = tr("Calibrated from %1 points.").arg(points.size());
  const bool error = !calibration && static_cast<int>(points.size()) >= needed;
  SetMessage(click_warning_.isEmpty() ? text : click_warning_ + QLatin1Char(' ') + text,
             error || !click_warning_.isEmpty());
  FillTable();
  UpdateMarks();
  emit completeChanged();
}

void PointsPage::UpdateMarks() {
  const DisplayColors& colors = ColorsFor(CurrentPalette());
  const std::optional<CameraCalibration>& calibration = state_->camera(side_).calibration;
  const std::optional<Camera> camera =
      calibration ? std::optional<Camera>(calibration->camera.InShip()) : std::nullopt;
  const int selected = ui_->table->currentRow();
  std::vector<ClickImageView::Mark> marks;
  for (int r = 0; r < static_cast<int>(rows_.size()); ++r) {
    const Row& row = rows_[r];
    ClickImageView::Mark mark;
    mark.label = QString::fromStdString(row.point.name);
    if (row.placed) {
      mark.image_px = QPointF(row.point.pixel.x(), row.point.pixel.y());
      mark.color = !row.residual           ? colors.horizon
                   : row.residual->outlier ? colors.target_lost
                                           : colors.target_box;
      if (row.residual) {
        mark.label += QStringLiteral(" %1 px").arg(row.residual->error_px, 0, 'f', 2);
        mark.line_to = QPointF(row.residual->reprojected_px.x(), row.residual->reprojected_px.y());
      }
    } else if (camera) {
      // Where the calibration so far expects it: a hint for the click.
      const std::optional<Eigen::Vector2d> px = camera->Project(row.point.position_m);
      if (!px) continue;
      mark.image_px = QPointF(px->x(), px->y());
      mark.color = colors.trail;
      mark.shape = ClickImageView::Mark::Shape::kCircle;
      mark.label += tr(" (expected)");
    } else {
      continue;
    }
    marks.push_back(mark);
    if (r == selected) {
      ClickImageView::Mark ring = mark;
      ring.shape = ClickImageView::Mark::Shape::kSquare;
      ring.color = colors.selected;
      ring.label.clear();
      ring.line_to.reset();
      marks.push_back(ring);
    }
  }
  ui_->image->SetMarks(std::move(marks));
}

void PointsPage::AddRow() {
  Row row;
  row.point.name = QStringLiteral("P%1").arg(rows_.size() + 1).toStdString();
  rows_.push_back(row);
  FillTable();
  ui_->table->selectRow(static_cast<int>(rows_.size()) - 1);
}

void PointsPage::RemoveSelectedRow() {
  const int r = ui_->table->currentRow();
  if (r < 0 || r >= static_cast<int>(rows_.size())) return;
  rows_.erase(rows_.begin() + r);
  FillTable();
  Recalibrate();
}

void PointsPage::ClearSelectedPixel() {
  const int r = ui_->table->currentRow();
  if (r < 0 || r >= static_cast<int>(rows_.size())) return;
  rows_[r].placed = false;
  Recalibrate();
}

void PointsPage::SetMessage(const QString& text, bool error) {
  ShowPageMessage(ui_->message, text, error);
}

QString PointsPage::message() const { return ui_->message->text(); }

QTableWidget* PointsPage::table() const { return ui_->table; }

ClickImageView* PointsPage::image_view() const { return ui_->image; }

bool PointsPage::isComplete() const { return state_->camera(side_).calibration.has_value(); }

}  // namespace lookout::gui
