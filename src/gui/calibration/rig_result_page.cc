#include "gui/calibration/rig_result_page.h"

#include "core/geometry/error_model.h"
#include "core/geometry/rig_io.h"
#include "core/util/units.h"
#include "gui/calibration/calibration_format.h"
#include "gui/calibration/line_plot.h"
#include "gui/display_colors.h"

#include <cmath>

#include <QDir>
#include <QFileDialog>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace lookout::gui {

RigResultPage::RigResultPage(PairCalibrationState* state, QWidget* parent)
    : QWizardPage(parent), state_(state) {
  setTitle(tr("Stereo rig"));
  setSubTitle(
      tr("Both cameras in the ship frame, and what the calibration means for the range "
         "of a distant target."));
  setFinalPage(true);
  auto* layout = new QVBoxLayout(this);
  auto* name_row = new QHBoxLayout;
  name_row->addWidget(new QLabel(tr("Rig name:"), this));
  name_ = new QLineEdit(QStringLiteral("rig"), this);
  name_row->addWidget(name_, 1);
  layout->addLayout(name_row);

  auto* grid = new QGridLayout;
  cameras_ = new QLabel(this);
  cameras_->setObjectName(QStringLiteral("cameras"));
  cameras_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  cameras_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  summary_ = new QLabel(this);
  summary_->setObjectName(QStringLiteral("summary"));
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  summary_->setWordWrap(true);
  summary_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  errors_ = new QTableWidget(3, 4, this);
  errors_->setHorizontalHeaderLabels(
      {tr("Range"), tr("Calibration m"), tr("Matching m"), tr("Total m (%)")});
  errors_->verticalHeader()->setVisible(false);
  errors_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  errors_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  errors_->setMaximumHeight(errors_->horizontalHeader()->sizeHint().height() +
                            3 * errors_->verticalHeader()->defaultSectionSize() + 6);
  plot_ = new LinePlot(this);
  plot_->SetAxes(tr("NM"), tr("m"), 0.5, true);
  auto* right = new QVBoxLayout;
  right->addWidget(summary_);
  right->addWidget(errors_);
  right->addWidget(plot_, 1);
  grid->addWidget(cameras_, 0, 0);
  grid->addLayout(right, 0, 1);
  grid->setColumnStretch(0, 1);
  grid->setColumnStretch(1, 1);
  layout->addLayout(grid, 1);

  auto* buttons = new QHBoxLayout;
  save_ = new QPushButton(tr("Save rig…"), this);
  apply_ = new QPushButton(tr("Apply to the open recording"), this);
  apply_->setToolTip(
      tr("Saves the rig if needed; the main window then processes the open "
         "recording, and those opened later, with it"));
  message_ = new QLabel(this);
  message_->setObjectName(QStringLiteral("message"));
  message_->setWordWrap(true);
  buttons->addWidget(save_);
  buttons->addWidget(apply_);
  buttons->addWidget(message_, 1);
  layout->addLayout(buttons);

  connect(save_, &QPushButton::clicked, this, &RigResultPage::ChooseAndSave);
  connect(apply_, &QPushButton::clicked, this, [this] {
    if (saved_path_.isEmpty()) ChooseAndSave();
    if (!saved_path_.isEmpty()) emit ApplyRequested(saved_path_);
  });
  connect(name_, &QLineEdit::textChanged, this, [this](const QString& text) {
    if (rig_) rig_->name = text.toStdString();
    saved_path_.clear();
  });
}

void RigResultPage::initializePage() {
  rig_.reset();
  report_.reset();
  saved_path_.clear();
  message_->clear();
  const auto& left = state_->camera(Side::kLeft).calibration;
  const auto& right = state_->camera(Side::kRight).calibration;
  if (!left || !right) {
    message_->setText(tr("Both cameras need their surveyed points first."));
    save_->setEnabled(false);
    apply_->setEnabled(false);
    return;
  }
  try {
    rig_ = ComposeRig(*left, *right, name_->text().toStdString());
    report_ = ReportRig(*left, *right);
  } catch (const std::exception& e) {
    rig_.reset();
    message_->setText(QString::fromStdString(e.what()));
  }
  save_->setEnabled(rig_.has_value());
  apply_->setEnabled(rig_.has_value());
  if (!rig_ || !report_) return;

  cameras_->setText(
      tr("<b>Left camera</b><br>%1<br>%2<br><br><b>Right camera</b><br>%3<br>%4")
          .arg(IntrinsicsHtml(rig_->left.intrinsics, rig_->left.distortion), PoseHtml(*left),
               IntrinsicsHtml(rig_->right.intrinsics, rig_->right.distortion), PoseHtml(*right)));
  const RigCalibrationReport& r = *report_;
  summary_->setText(tr("<b>Baseline %1 m</b>, height %2 m above the waterline<br>"
                       "right from left: φx %3°, φy %4°, φz %5°<br>"
                       "relative yaw ± %6° = ± %7 px of disparity (focal %8 px)<br>"
                       "range error 1-σ, matching ± %9 px:")
                        .arg(r.baseline_m, 0, 'f', 3)
                        .arg(rig_->HeightM(), 0, 'f', 2)
                        .arg(r.relative_phi_deg.x(), 0, 'f', 4)
                        .arg(r.relative_phi_deg.y(), 0, 'f', 4)
                        .arg(r.relative_phi_deg.z(), 0, 'f', 4)
                        .arg(r.sigma_relative_yaw_deg, 0, 'f', 4)
                        .arg(r.sigma_disparity_px, 0, 'f', 3)
                        .arg(r.focal_px, 0, 'f', 1)
                        .arg(r.matching_error_px, 0, 'f', 2));
  const double ranges_nm[] = {0.5, 1.0, 2.0};
  for (int i = 0; i < 3; ++i) {
    const auto at = RangeErrorAt(r, ranges_nm[i] * kNauticalMileM);
    const QStringList cells = {
        tr("%1 NM").arg(ranges_nm[i]), QString::number(at.calibration_m, 'f', 1),
        QString::number(at.matching_m, 'f', 1),
        tr("%1 (%2 %)").arg(at.total_m, 0, 'f', 1).arg(100.0 * at.total_m / at.range_m, 0, 'f', 1)};
    for (int c = 0; c < 4; ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      errors_->setItem(i, c, item);
    }
  }
  const DisplayColors& colors = ColorsFor(CurrentPalette());
  std::vector<LinePlot::Series> series = {{tr("calibration"), colors.cpa, {}, Qt::DashLine},
                                          {tr("matching"), colors.salient_falling, {}, Qt::DotLine},
                                          {tr("total"), colors.target, {}, Qt::SolidLine}};
  for (int i = 0; i <= 40; ++i) {
    const double nm = 2.0 * i / 40.0;
    const auto at = RangeErrorAt(r, nm * kNauticalMileM);
    series[0].points.emplace_back(nm, at.calibration_m);
    series[1].points.emplace_back(nm, at.matching_m);
    series[2].points.emplace_back(nm, at.total_m);
  }
  plot_->SetSeries(std::move(series));
}

void RigResultPage::ChooseAndSave() {
  const QString path =
      QFileDialog::getSaveFileName(this, tr("Save the rig calibration"),
                                   QDir::home().filePath(QStringLiteral("calibration.yaml")),
                                   tr("Rig files (*.yaml);;All files (*)"));
  if (!path.isEmpty()) SaveTo(path);
}

bool RigResultPage::SaveTo(const QString& path) {
  if (!rig_) return false;
  try {
    SaveRig(*rig_, path.toStdString());
  } catch (const std::exception& e) {
    message_->setText(QString::fromStdString(e.what()));
    return false;
  }
  saved_path_ = path;
  message_->setText(tr("Saved to %1").arg(QDir::toNativeSeparators(path)));
  return true;
}

QString RigResultPage::message() const { return message_->text(); }

}  // namespace lookout::gui
